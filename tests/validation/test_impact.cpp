// Normal and oblique impact, sliding, rolling resistance and energy conservation against theory.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"
#include "dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::cement_materials;

namespace {

constexpr double kR = 0.003;
using auger::kPi;

struct ImpactResult {
  double e = 0.0;
  double duration_s = 0.0;
};

// A sphere hits a plane at normal speed v; restitution from the rebound speed, duration from
// the interpolated times the overlap starts and ends.
ImpactResult plane_impact(double e, double v, double dt) {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.dt_s = dt;
  System sys(cement_materials(e, 0.0, 0.0, 0.0, 0.0), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, kR + 0.5 * v * dt}, {0, 0, -v}, kR, 0);
  double t_in = -1.0, t_out = -1.0;
  double z_prev = sys.particles().x[0].z;
  for (int s = 0; s < 200000 && t_out < 0.0; ++s) {
    sys.step();
    const double z = sys.particles().x[0].z;
    if (t_in < 0.0 && z < kR) t_in = sys.time_s() - dt * (kR - z) / (z_prev - z);
    if (t_in >= 0.0 && z >= kR) t_out = sys.time_s() - dt * (z - kR) / (z - z_prev);
    z_prev = z;
  }
  REQUIRE(t_out > 0.0);
  return {sys.particles().v[0].z / v, t_out - t_in};
}

}  // namespace

TEST_CASE("normal impact on a plane recovers the restitution within 2 %") {
  for (double e : {0.3, 0.5, 0.9}) {
    for (double v : {0.1, 1.0}) {
      const ImpactResult r = plane_impact(e, v, 1e-6);
      CAPTURE(e);
      CAPTURE(v);
      CHECK(std::abs(r.e - e) / e < 0.02);
    }
  }
}

TEST_CASE("sphere-sphere impact recovers the restitution within 2 %") {
  for (double e : {0.3, 0.5, 0.9}) {
    SystemConfig cfg;
    cfg.gravity_m_s2 = {0, 0, 0};
    cfg.dt_s = 1e-6;
    System sys(cement_materials(e, 0.0, 0.0, 0.0, 0.0), cfg);
    const double v = 0.5;
    sys.add_particle({-kR - 1e-6, 0, 0}, {v, 0, 0}, kR, 0);
    sys.add_particle({kR + 1e-6, 0, 0}, {-v, 0, 0}, kR, 0);
    sys.step(3000);
    const auto& p = sys.particles();
    const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
    const double rel = p.v[b].x - p.v[a].x;
    CAPTURE(e);
    CHECK(std::abs(rel / (2 * v) - e) / e < 0.02);
    // momentum is conserved exactly by the pair force
    CHECK(std::abs(p.v[a].x + p.v[b].x) < 1e-12);
  }
}

TEST_CASE("Hertz contact duration within 2 % of theory") {
  // t_c = 2.9432 d_max / v with d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (Johnson 1985, 11.2)
  const MaterialTable mt = cement_materials(1.0, 0, 0, 0, 0);
  const double E_star = mt.pair(0, 1).E_star;
  const double m = 1675.0 * 4.0 / 3.0 * kPi * kR * kR * kR;
  for (double v : {0.05, 0.5, 2.0}) {
    const ImpactResult r = plane_impact(1.0, v, 2e-7);
    const double dmax = std::pow(15.0 * m * v * v / (16.0 * E_star * std::sqrt(kR)), 0.4);
    const double tc = 2.9432 * dmax / v;
    CAPTURE(v);
    CHECK(std::abs(r.duration_s - tc) / tc < 0.02);
    CHECK(std::abs(r.e - 1.0) < 0.005);
  }
}

TEST_CASE("the timestep is rejected when unstable") {
  SystemConfig cfg;
  cfg.dt_s = 1e-3;  // far above the Rayleigh time of 1.33e-4 s
  System sys(cement_materials(0.5, 0.3, 0, 0.3, 0), cfg);
  sys.add_particle({0, 0, 0}, {}, kR, 0);
  CHECK_THROWS_AS(sys.initialize(), std::runtime_error);
  SystemConfig ok;
  ok.rayleigh_fraction = 0.2;
  System s2(cement_materials(0.5, 0.3, 0, 0.3, 0), ok);
  s2.add_particle({0, 0, 0}, {}, kR, 0);
  s2.initialize();
  CHECK(s2.dt_s() == doctest::Approx(2.66e-5).epsilon(0.002));  // REF-160 README
}

namespace {

// A sphere resting on a plane (pre-compressed to its static overlap) with an initial state.
System* resting_sphere(System& sys, const Vec3& v, const Vec3& w) {
  const MaterialTable& mt = sys.materials();
  const double K = 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(kR);
  const double m = 1675.0 * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double d_eq = std::pow(m * 9.81 / K, 2.0 / 3.0);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, kR - d_eq}, v, kR, 0, w);
  return &sys;
}

}  // namespace

TEST_CASE("sliding sphere: friction limit, then rolling at 5/7 of the start speed") {
  const double mu = 0.3, v0 = 0.5;
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  System sys(cement_materials(0.5, mu, 0.0, mu, 0.0), cfg);
  resting_sphere(sys, {v0, 0, 0}, {});
  // While it slides, |F_t| / F_n = mu on the wall.
  sys.step(100);
  const WallLoad& ld = sys.wall_load(0);
  CHECK(std::abs(ld.force_N.x) / -ld.force_N.z == doctest::Approx(mu).epsilon(0.01));
  // Slip ends at t = 2 v0 / (7 mu g); after it rolls at 5/7 v0.
  const double t_roll = 2.0 * v0 / (7.0 * mu * 9.81);
  double t_stick = -1.0;
  while (sys.time_s() < 2.0 * t_roll) {
    sys.step();
    const auto& p = sys.particles();
    const double slip = p.v[0].x - p.w[0].y * kR;
    if (t_stick < 0.0 && slip < 1e-3 * v0) t_stick = sys.time_s();
  }
  CHECK(t_stick == doctest::Approx(t_roll).epsilon(0.02));
  CHECK(sys.particles().v[0].x == doctest::Approx(5.0 / 7.0 * v0).epsilon(0.005));
}

TEST_CASE("oblique impact in gross sliding: tangential rebound and spin as theory says") {
  // Maw, Barber & Fawcett (1976): when v_t / v_n > 7/2 mu (1 + e) the sphere slides throughout:
  // v_t' = v_t - mu (1 + e) v_n and w' R = 5/2 (v_t - v_t').
  const double mu = 0.2, e = 0.9, vn = 0.5, vt = 2.0;
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.dt_s = 1e-6;
  System sys(cement_materials(e, mu, 0.0, mu, 0.0), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, kR + 1e-7}, {vt, 0, -vn}, kR, 0);
  sys.step(3000);
  const auto& p = sys.particles();
  const double vt_after = vt - mu * (1.0 + e) * vn;
  CHECK(p.v[0].z == doctest::Approx(e * vn).epsilon(0.02));
  CHECK(p.v[0].x == doctest::Approx(vt_after).epsilon(0.01));
  CHECK(p.w[0].y * kR == doctest::Approx(2.5 * (vt - p.v[0].x)).epsilon(0.01));
}

TEST_CASE("rolling resistance (CDT) stops a rolling sphere where the model says") {
  // I dw/dt = -mu_r R m g - R F_t, m dv/dt = F_t, v = w R: a = -5/7 mu_r g, s = 7 v0^2 / (10 mu_r g).
  const double mur = 0.1, v0 = 0.2;
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  System sys(cement_materials(0.5, 0.5, mur, 0.5, mur), cfg);
  resting_sphere(sys, {v0, 0, 0}, {0, v0 / kR, 0});
  const double x0 = sys.particles().x[0].x;
  double stop = -1.0;
  for (int s = 0; s < 200000 && stop < 0.0; ++s) {
    sys.step();
    if (sys.particles().v[0].x <= 0.0) stop = sys.particles().x[0].x - x0;
  }
  const double theory = 7.0 * v0 * v0 / (10.0 * mur * 9.81);
  CHECK(stop == doctest::Approx(theory).epsilon(0.02));
}

TEST_CASE("energy is conserved within 0.1 % over 1e5 steps without damping and friction") {
  SystemConfig cfg;
  cfg.rayleigh_fraction = 0.1;
  cfg.track_energy = true;
  System sys(cement_materials(1.0, 0.0, 0.0, 0.0, 0.0), cfg);
  const double h = 0.03;
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_plane({{0, 0, h}, {0, 0, -1}, 1, "lid"});
  sys.add_plane({{0, 0, 0}, {1, 0, 0}, 1, "x0"});
  sys.add_plane({{h, 0, 0}, {-1, 0, 0}, 1, "x1"});
  sys.add_plane({{0, 0, 0}, {0, 1, 0}, 1, "y0"});
  sys.add_plane({{0, h, 0}, {0, -1, 0}, 1, "y1"});
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        sys.add_particle({0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005 + 0.01 * k}, {u(rng), u(rng), u(rng)},
                         kR * (0.8 + 0.4 * (u(rng) + 0.5)), 0);
  sys.initialize();
  auto total = [&] { return sys.kinetic_energy_J() + sys.potential_energy_J() + sys.energy().elastic_J; };
  const double e0 = total();
  const double ke0 = sys.kinetic_energy_J();
  double worst = 0.0;
  for (int s = 0; s < 100; ++s) {
    sys.step(1000);
    worst = std::max(worst, std::abs(total() - e0));
  }
  CHECK(sys.rebuilds() > 1);
  CHECK(sys.energy().dissipated_J == doctest::Approx(0.0));
  CHECK(worst / ke0 < 1e-3);
  MESSAGE("energy drift over 1e5 steps: " << worst / ke0 << " of the kinetic energy");
}
