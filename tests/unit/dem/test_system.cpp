// The engine as a whole (system.hpp): momentum kept and contacts alike across the periodic
// boundary, determinism per thread count, setup errors, and unstable runs stopped with a message.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/dem/core/system.hpp"

using namespace auger::dem;

namespace {

MaterialTable mats(double e = 0.5, double mu = 0.3, double mur = 0.05) {
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.add({"w", 7800, 1e7, 0.25});
  t.set_pair(0, 0, {e, mu, mur});
  t.set_pair(0, 1, {e, mu, mur});
  return t;
}

// A dense random gas of spheres in a box periodic along x, walls elsewhere if `walls`.
void fill(System& sys, int n, unsigned seed, bool walls) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (walls) {
    sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
    sys.add_cylinder({{0, 0.02, 0.02}, {1, 0, 0}, 0.05, true, 1, "tube"});
  }
  int k = 0;
  for (int i = 0; k < n; ++i) {
    const Vec3 x{0.001 + 0.0067 * (i % 9), 0.002 + 0.0067 * ((i / 9) % 6), 0.004 + 0.0067 * (i / 54)};
    sys.add_particle(x, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, 0.0025 + 0.0008 * u(rng), 0,
                     {10 * u(rng), 10 * u(rng), 0});
    ++k;
  }
}

}  // namespace

TEST_CASE("pair forces conserve momentum (Newton's third law), across the periodic boundary too") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.periodic = {0, 0.0, 0.06};
  cfg.threads = 1;
  System sys(mats(), cfg);
  fill(sys, 200, 1, false);
  sys.initialize();
  const Vec3 p0{sys.momentum(0), sys.momentum(1), sys.momentum(2)};
  sys.step(2000);
  CHECK(sys.contact_count() > 0);
  CHECK(sys.rebuilds() > 1);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(sys.momentum(k) - p0[k]) < 1e-12);
  for (const Vec3& x : sys.particles().x) {
    CHECK(x.x >= -0.01);
    CHECK(x.x < 0.07);
  }
}

TEST_CASE("a contact across the periodic boundary acts like one inside") {
  auto run = [](double x_left) {
    SystemConfig cfg;
    cfg.gravity_m_s2 = {0, 0, 0};
    cfg.periodic = {0, 0.0, 0.05};
    cfg.dt_s = 1e-6;
    System sys(mats(), cfg);
    sys.add_particle({x_left, 0, 0}, {0.3, 0, 0}, 0.003, 0);
    sys.add_particle({std::fmod(x_left + 0.0061, 0.05), 0, 0}, {-0.3, 0, 0}, 0.003, 0);
    sys.step(2000);
    const auto& p = sys.particles();
    return p.id[0] == 0 ? p.v[0].x : p.v[1].x;
  };
  const double inside = run(0.02);
  const double across = run(0.0469);
  CHECK(inside < 0.0);  // bounced
  CHECK(across == doctest::Approx(inside).epsilon(1e-9));
}

TEST_CASE("results are deterministic for a given thread count, and agree particle by particle across counts") {
  struct State {
    Vec3 x, v, w;
  };
  auto run = [](int threads) {
    SystemConfig cfg;
    cfg.periodic = {0, 0.0, 0.06};
    cfg.threads = threads;
    System sys(mats(), cfg);
    fill(sys, 300, 2, true);
    sys.step(500);
    const auto& p = sys.particles();
    std::vector<State> by_id(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) by_id.at(p.id[i]) = {p.x[i], p.v[i], p.w[i]};
    return by_id;
  };
  auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  auto dist = [](const Vec3& a, const Vec3& b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); };
  const std::vector<State> a = run(1), b = run(1), c = run(2), d = run(2);
  REQUIRE(a.size() == 300);
  REQUIRE(c.size() == 300);
  std::size_t a_is_b = 0, c_is_d = 0;
  double dx = 0, dv = 0, dw = 0, vmax = 0, wmax = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (same(a[i].x, b[i].x) && same(a[i].v, b[i].v) && same(a[i].w, b[i].w)) ++a_is_b;
    if (same(c[i].x, d[i].x) && same(c[i].v, d[i].v) && same(c[i].w, d[i].w)) ++c_is_d;
    dx = std::max(dx, dist(a[i].x, c[i].x));
    dv = std::max(dv, dist(a[i].v, c[i].v));
    dw = std::max(dw, dist(a[i].w, c[i].w));
    vmax = std::max(vmax, dist(a[i].v, {0, 0, 0}));
    wmax = std::max(wmax, dist(a[i].w, {0, 0, 0}));
  }
  MESSAGE("1 vs 2 threads, largest difference of one particle: position " << dx << " m, velocity " << dv
          << " m/s (largest speed " << vmax << "), spin " << dw << " rad/s (largest " << wmax << ")");
  CHECK(a_is_b == a.size());  // bit-equal, particle by particle, for one count
  CHECK(c_is_d == c.size());
  // Same physics on another count, not bit-equal (sums in another order): every particle within
  // rounding grown over 500 steps (seen: 1e-16 m, 2e-13 of the largest speed and spin).
  CHECK(dx < 1e-12);
  CHECK(dv < 1e-9 * vmax);
  CHECK(dw < 1e-9 * wmax);
}

TEST_CASE("setup errors are reported") {
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.add({"w", 7800, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.3, 0.0});
  SystemConfig cfg;
  System sys(t, cfg);
  sys.add_particle({0, 0, 0}, {}, 0.003, 0);
  sys.add_plane({{0, 0, -1}, {0, 0, 1}, 1, "floor"});
  try {
    sys.initialize();
    FAIL("no error for the missing pair");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("'p' / 'w'") != std::string::npos);
  }
  CHECK_THROWS_AS(System(t, SystemConfig{{0, 0, 0}, 0, 0.2, 0.5, 0, {3, 0, 1}, false, 0, 0.3}), std::invalid_argument);
  System s2(mats(), cfg);
  CHECK_THROWS_AS(s2.add_particle({0, 0, 0}, {}, -1.0, 0), std::invalid_argument);
  CHECK_THROWS_AS(s2.initialize(), std::runtime_error);  // no particles
}

TEST_CASE("a run that goes unstable stops with an error") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.rayleigh_fraction = 0.45;  // allowed, but far too coarse for a 20 m/s impact
  System sys(mats(), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, 0.0031}, {0, 0, -20.0}, 0.003, 0);
  CHECK_THROWS_WITH_AS(sys.step(200), doctest::Contains("of a sphere on wall 'floor'"), std::runtime_error);
  // Two spheres: the message names the pair.
  System pair(mats(), cfg);
  pair.add_particle({0, 0, 0}, {10.0, 0, 0}, 0.003, 0);
  pair.add_particle({0.0061, 0, 0}, {-10.0, 0, 0}, 0.003, 0);
  CHECK_THROWS_WITH_AS(pair.step(200), doctest::Contains("between two spheres"), std::runtime_error);
}

TEST_CASE("a far-flung sphere in a periodic system leaves the contacts across the period as they were") {
  // Two spheres colliding across the period, with and without a stray 50 m away: the stray
  // makes the contact grid coarse, but the period keeps its 3 cells and the bounce is the same.
  auto run = [](bool stray) {
    SystemConfig cfg;
    cfg.gravity_m_s2 = {0, 0, 0};
    cfg.periodic = {0, 0.0, 0.05};
    cfg.dt_s = 1e-6;
    System sys(mats(), cfg);
    sys.add_particle({0.0469, 0, 0}, {0.3, 0, 0}, 0.003, 0);
    sys.add_particle({std::fmod(0.0469 + 0.0061, 0.05), 0, 0}, {-0.3, 0, 0}, 0.003, 0);
    if (stray) sys.add_particle({0.01, 0, -50.0}, {0, 0, -1}, 0.003, 0);
    sys.step(2000);
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] == 0) return p.v[i].x;
    return 0.0;
  };
  const double clean = run(false);
  CHECK(clean < 0.0);  // bounced
  CHECK(run(true) == doctest::Approx(clean).epsilon(1e-12));
}
