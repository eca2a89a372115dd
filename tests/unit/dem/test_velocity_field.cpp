// The cross-section velocity field (the paper's Fig. 7) against fields worked out by hand: the
// binning, the slice and its periodic wrap, the means over samples, and mass conservation (the
// flux through a slice covering the whole period equals the momentum flow sum m v_x / L).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "auger/dem/core/particles.hpp"
#include "auger/dem/measure/velocity_field.hpp"

using namespace auger::dem;

namespace {

void add(Particles& p, Vec3 x, Vec3 v, double mass = 1.0) {
  p.x.push_back(x);
  p.v.push_back(v);
  p.mass.push_back(mass);
}

}  // namespace

TEST_CASE("velocity field: each bin averages v_x of the particles whose centre is in it and in the slice") {
  // Slice x in [0.1, 0.2), y and z in [-1, 1) on 2 x 4 bins (0.5 m in z).
  VelocityField f(0.1, 0.2, -1.0, 1.0, -1.0, 1.0, 2, 4);
  Particles p;
  add(p, {0.15, -0.5, -0.9}, {1.0, 5, 5});  // bin (0, 0)
  add(p, {0.11, -0.1, -0.6}, {3.0, 0, 0});  // bin (0, 0)
  add(p, {0.19, 0.5, 0.9}, {-2.0, 0, 0});   // bin (1, 3)
  add(p, {0.25, 0.5, 0.9}, {9.0, 0, 0});    // beyond the slice
  add(p, {0.10, 0.5, 0.0}, {4.0, 0, 0});    // x_lo belongs to the slice: bin (1, 2)
  add(p, {0.20, 0.5, 0.0}, {9.0, 0, 0});    // x_hi does not
  add(p, {0.15, 1.0, 0.0}, {9.0, 0, 0});    // y_hi is outside the grid
  f.sample(p);
  CHECK(f.samples() == 1);
  CHECK(f.mean_vx_m_s(0, 0) == doctest::Approx(2.0));
  CHECK(f.occupancy(0, 0) == doctest::Approx(2.0));
  CHECK(f.mean_vx_m_s(1, 3) == doctest::Approx(-2.0));
  CHECK(f.mean_vx_m_s(1, 2) == doctest::Approx(4.0));
  CHECK(f.mean_vx_m_s(0, 1) == 0.0);  // nobody came
  CHECK(f.occupancy(0, 1) == 0.0);
  double visits = 0.0;
  for (std::size_t j = 0; j < f.ny(); ++j)
    for (std::size_t k = 0; k < f.nz(); ++k) visits += f.occupancy(j, k);
  CHECK(visits == doctest::Approx(4.0));
  CHECK(f.y_centre_m(0) == doctest::Approx(-0.5));
  CHECK(f.z_centre_m(3) == doctest::Approx(0.75));
  // A second sample with the first particle alone, faster: the mean is over particle visits,
  // the occupancy over samples.
  Particles q;
  add(q, {0.15, -0.5, -0.9}, {5.0, 0, 0});
  f.sample(q);
  CHECK(f.mean_vx_m_s(0, 0) == doctest::Approx((1.0 + 3.0 + 5.0) / 3.0));
  CHECK(f.occupancy(0, 0) == doctest::Approx(1.5));
  CHECK(f.occupancy(1, 3) == doctest::Approx(0.5));
}

TEST_CASE("velocity field: with a period the slice takes the particles' periodic images") {
  VelocityField f(0.0, 0.1, 0.0, 1.0, 0.0, 1.0, 1, 1, 0.5);
  Particles p;
  add(p, {0.55, 0.5, 0.5}, {1.0, 0, 0});   // 0.05 after the wrap
  add(p, {-0.45, 0.5, 0.5}, {3.0, 0, 0});  // 0.05 after the wrap
  add(p, {0.45, 0.5, 0.5}, {9.0, 0, 0});   // not in the slice
  f.sample(p);
  CHECK(f.occupancy(0, 0) == doctest::Approx(2.0));
  CHECK(f.mean_vx_m_s(0, 0) == doctest::Approx(2.0));
}

TEST_CASE("velocity field: a slice over the whole period carries the momentum flow sum m v_x / L") {
  // Random spheres in a periodic tube section (x in [-L, 2L): images), one mass: the flux of the
  // field, sum over bins of occupancy x mean v_x x m / L, equals the mean of sum m v_x / L.
  const double L = 0.225, R = 0.085, m = 2e-4;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-L, 2 * L), ur(-R, R), uv(-0.1, 0.4);
  VelocityField f(0.0, L, -R, R, -R, R, 24, 24, L);
  double flow = 0.0;
  const int samples = 5;
  for (int s = 0; s < samples; ++s) {
    Particles p;
    double momentum = 0.0;
    while (p.size() < 2000) {
      const Vec3 x{ux(rng), ur(rng), ur(rng)};
      if (x.y * x.y + x.z * x.z >= R * R) continue;
      add(p, x, {uv(rng), uv(rng), uv(rng)}, m);
      momentum += m * p.v.back().x;
    }
    f.sample(p);
    flow += momentum / L / samples;
  }
  double flux = 0.0;
  for (std::size_t j = 0; j < f.ny(); ++j)
    for (std::size_t k = 0; k < f.nz(); ++k) flux += f.occupancy(j, k) * f.mean_vx_m_s(j, k) * m / L;
  CHECK(flux == doctest::Approx(flow).epsilon(1e-12));
}

TEST_CASE("velocity field: the sums set back give the same field; empty ranges are refused") {
  VelocityField a(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 2, 2), b(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 2, 2);
  Particles p;
  add(p, {0.5, 0.2, 0.7}, {2.0, 0, 0});
  a.sample(p);
  a.sample(p);
  b.set_sums(a.vx_sum(), a.visits(), a.samples());
  CHECK(b.samples() == 2);
  CHECK(b.mean_vx_m_s(0, 1) == a.mean_vx_m_s(0, 1));
  CHECK(b.occupancy(0, 1) == a.occupancy(0, 1));
  VelocityField c(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 3, 2);
  CHECK_THROWS_AS(c.set_sums(a.vx_sum(), a.visits(), 2), std::invalid_argument);
  CHECK_THROWS_AS(VelocityField(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 2, 2), std::invalid_argument);
  CHECK_THROWS_AS(VelocityField(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0, 2), std::invalid_argument);
}
