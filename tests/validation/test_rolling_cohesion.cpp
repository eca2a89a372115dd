// EPSD rolling resistance and SJKR cohesion in the engine: a rolling sphere stops, a small
// rolling displacement springs back, the energy ledger closes, cohesion deepens the resting
// overlap and holds a sphere up to the analytic pull-off force.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

namespace {

constexpr double kR = 0.003;
using auger::kPi;
constexpr double kG = 9.81;
const double kMass = 1675.0 * 4.0 / 3.0 * kPi * kR * kR * kR;

// Particles (REF-160 cement) and a wall; the pair properties are given.
MaterialTable materials(const PairProperties& pp, const PairProperties& pw) {
  MaterialTable t;
  t.add({"cement", 1675.0, 1.0e7, 0.25});
  t.add({"steel", 7800.0, 1.0e7, 0.25});
  t.set_pair(0, 0, pp);
  t.set_pair(0, 1, pw);
  return t;
}

PairProperties epsd(double mu, double mur, double damping) {
  PairProperties p{0.5, mu, mur};
  p.rolling_model = "epsd";
  p.rolling_damping = damping;
  return p;
}

PairProperties sjkr(double k) {
  PairProperties p{0.5, 0.5, 0.0};
  p.cohesion_model = "sjkr";
  p.cohesion_energy_density_J_m3 = k;
  return p;
}

// K of the sphere-plane Hertz force F = K d^1.5.
double hertz_K(const System& sys) { return 4.0 / 3.0 * sys.materials().pair(0, 1).E_star * std::sqrt(kR); }

// A sphere on the floor z = 0, pre-compressed to its static Hertz overlap.
void resting_sphere(System& sys, const Vec3& v, const Vec3& w) {
  const double d_eq = std::pow(kMass * kG / hertz_K(sys), 2.0 / 3.0);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, kR - d_eq}, v, kR, 0, w);
}

}  // namespace

TEST_CASE("EPSD: a rolling sphere stops where the rolling torque says, and a spinning one comes to rest") {
  const double mur = 0.1, v0 = 0.05;
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  {
    System sys(materials(epsd(0.5, mur, 0.0), epsd(0.5, mur, 0.0)), cfg);
    resting_sphere(sys, {v0, 0, 0}, {0, v0 / kR, 0});
    double stop = -1.0;
    for (int s = 0; s < 100000 && stop < 0.0; ++s) {
      sys.step();
      if (sys.particles().v[0].x <= 0.0) stop = sys.particles().x[0].x;
    }
    // Beyond the elastic spring-up (theta_cap R, microns) it rolls against mu_r R F_n (as CDT).
    CHECK(stop == doctest::Approx(7.0 * v0 * v0 / (10.0 * mur * kG)).epsilon(0.02));
    sys.step(20000);  // 0.2 s more: it stays where it stopped (no CDT-like creep)
    CHECK(std::abs(sys.particles().x[0].x - stop) < 2e-5);
  }
  {
    System sys(materials(epsd(0.5, mur, 0.3), epsd(0.5, mur, 0.3)), cfg);
    resting_sphere(sys, {}, {0, 20.0, 0});
    sys.step(50000);
    CHECK(norm(sys.particles().w[0]) < 1e-3);
    CHECK(norm(sys.particles().v[0]) < 1e-5);
  }
}

TEST_CASE("EPSD: a small rolling displacement springs back, a large one rolls on") {
  const double mur = 0.1;
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  // Elastic period: k_r = 2.25 k_n mu_r^2 R^2 against I + m R^2 = 7/5 m R^2 about the contact.
  const double d_eq = std::pow(kMass * kG / (4.0 / 3.0 * materials({}, {}).pair(0, 1).E_star * std::sqrt(kR)), 2.0 / 3.0);
  const double kn = kMass * kG / d_eq;
  const double kr = 2.25 * kn * mur * mur * kR * kR;
  const double omega = std::sqrt(kr / (1.4 * kMass * kR * kR));
  const double x_cap = mur * kR * kMass * kG / kr * kR;  // rolling displacement at full mobilisation
  const double v_small = 0.5 * x_cap * omega;           // would reach half the cap
  {
    System sys(materials(epsd(0.5, mur, 0.0), epsd(0.5, mur, 0.0)), cfg);
    resting_sphere(sys, {v_small, 0, 0}, {0, v_small / kR, 0});
    double x_max = 0.0, v_min = 0.0;
    for (int s = 0; s < 5000; ++s) {
      sys.step();
      x_max = std::max(x_max, sys.particles().x[0].x);
      v_min = std::min(v_min, sys.particles().v[0].x);
    }
    MESSAGE("EPSD spring-back: x_max " << x_max << " m, theory v0 / omega_r = " << v_small / omega << " m");
    CHECK(x_max == doctest::Approx(v_small / omega).epsilon(0.1));
    CHECK(v_min < -0.8 * v_small);  // it comes back at nearly the speed it left
  }
  {
    System sys(materials(epsd(0.5, mur, 0.5), epsd(0.5, mur, 0.5)), cfg);
    resting_sphere(sys, {v_small, 0, 0}, {0, v_small / kR, 0});
    double x_max = 0.0;
    for (int s = 0; s < 30000; ++s) {
      sys.step();
      x_max = std::max(x_max, sys.particles().x[0].x);
    }
    CHECK(std::abs(sys.particles().x[0].x) < 0.05 * x_max);  // damped, back where it started
  }
  {
    System sys(materials(epsd(0.5, mur, 0.5), epsd(0.5, mur, 0.5)), cfg);
    resting_sphere(sys, {4.0 * v_small / 0.5, 0, 0}, {0, 4.0 * v_small / 0.5 / kR, 0});
    sys.step(30000);
    CHECK(sys.particles().x[0].x > 5.0 * x_cap);  // beyond the cap: a permanent roll
  }
}

namespace {

struct Ledger {
  double error_J = 0.0;  // largest |E(t) - E(0)|, E = kinetic + potential + elastic + dissipated
  double dissipated_J = 0.0;
  double ke0_J = 0.0;
  double ke_J = 0.0;
};

// A single sphere rolling on the floor at 0.05 m/s until it stops.
Ledger rolling_ledger(const PairProperties& pw) {
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  cfg.track_energy = true;
  System sys(materials(pw, pw), cfg);
  resting_sphere(sys, {0.05, 0, 0}, {0, 0.05 / kR, 0});
  sys.initialize();
  auto total = [&] { return sys.kinetic_energy_J() + sys.potential_energy_J() + sys.energy().elastic_J + sys.energy().dissipated_J; };
  Ledger l;
  const double e0 = total();
  l.ke0_J = sys.kinetic_energy_J();
  for (int s = 0; s < 40; ++s) {
    sys.step(500);
    l.error_J = std::max(l.error_J, std::abs(total() - e0));
  }
  l.dissipated_J = sys.energy().dissipated_J;
  l.ke_J = sys.kinetic_energy_J();
  return l;
}

// 27 spheres thrown about in a box under gravity for 0.3 s.
Ledger box_ledger(const PairProperties& pp, const PairProperties& pw, double dt_s = 1e-5) {
  SystemConfig cfg;
  cfg.dt_s = dt_s;
  cfg.track_energy = true;
  System sys(materials(pp, pw), cfg);
  const double h = 0.03;
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_plane({{0, 0, 0}, {1, 0, 0}, 1, "x0"});
  sys.add_plane({{h, 0, 0}, {-1, 0, 0}, 1, "x1"});
  sys.add_plane({{0, 0, 0}, {0, 1, 0}, 1, "y0"});
  sys.add_plane({{0, h, 0}, {0, -1, 0}, 1, "y1"});
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        sys.add_particle({0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005 + 0.01 * k}, {0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)},
                         kR * (0.9 + 0.2 * (u(rng) + 0.5)), 0, {50 * u(rng), 50 * u(rng), 50 * u(rng)});
  sys.initialize();
  auto total = [&] { return sys.kinetic_energy_J() + sys.potential_energy_J() + sys.energy().elastic_J + sys.energy().dissipated_J; };
  Ledger l;
  const double e0 = total();
  l.ke0_J = sys.kinetic_energy_J();
  const auto per_block = static_cast<std::uint64_t>(std::llround(500 * 1e-5 / dt_s));
  for (int s = 0; s < 60; ++s) {
    sys.step(per_block);
    l.error_J = std::max(l.error_J, std::abs(total() - e0));
  }
  l.dissipated_J = sys.energy().dissipated_J;
  l.ke_J = sys.kinetic_energy_J();
  return l;
}

}  // namespace

TEST_CASE("EPSD and SJKR: the energy ledger closes as well as with the default laws") {
  {
    // A rolling sphere: its kinetic energy all goes into the rolling dissipation.
    const Ledger cdt = rolling_ledger({0.5, 0.5, 0.1});
    const Ledger l = rolling_ledger(epsd(0.5, 0.1, 0.0));
    MESSAGE("rolling sphere: ledger error " << l.error_J / l.ke0_J << " of the kinetic energy (CDT "
                                            << cdt.error_J / cdt.ke0_J << ")");
    CHECK(l.ke_J < 1e-3 * l.ke0_J);
    CHECK(l.dissipated_J == doctest::Approx(l.ke0_J).epsilon(2e-3));  // all but the 1e-3 left
    CHECK(l.error_J < 1e-6 * l.ke0_J);                                   // seen: 1.4e-8
    CHECK(cdt.error_J < 2e-3 * cdt.ke0_J);                               // seen: 9e-4
  }
  {
    // A box of spheres: friction, EPSD with damping, cohesion, five walls.
    const Ledger cdt = box_ledger({0.5, 0.4, 0.1}, {0.5, 0.5, 0.05});
    PairProperties pp = epsd(0.4, 0.1, 0.3);
    pp.cohesion_model = "sjkr";
    pp.cohesion_energy_density_J_m3 = 1e5;
    const Ledger l = box_ledger(pp, epsd(0.5, 0.05, 0.3));
    MESSAGE("box: ledger error " << l.error_J / l.dissipated_J << " of the dissipated energy with EPSD + SJKR (CDT "
                                 << cdt.error_J / cdt.dissipated_J << ")");
    CHECK(l.error_J < 0.03 * l.dissipated_J);  // seen 1.8 % (4.6 % without the stiffness term)
    CHECK(l.error_J < 1.5 * cdt.error_J);
  }
  {
    // Without sliding friction the box's ledger closes as the step falls, as an integration error
    // does (first order: seen 1.2 % at 1e-5 s, 0.3 % at 2.5e-6 s), with CDT rolling and EPSD.
    for (const bool epsd_rolling : {false, true}) {
      const PairProperties pp = epsd_rolling ? epsd(0.0, 0.1, 0.3) : PairProperties{0.5, 0.0, 0.1};
      const PairProperties pw = epsd_rolling ? epsd(0.0, 0.05, 0.3) : PairProperties{0.5, 0.0, 0.05};
      const Ledger coarse = box_ledger(pp, pw, 1e-5), fine = box_ledger(pp, pw, 2.5e-6);
      MESSAGE("box without sliding friction (" << std::string(epsd_rolling ? "EPSD" : "CDT") << "): ledger error "
                                               << coarse.error_J / coarse.dissipated_J << " at dt 1e-5 s, "
                                               << fine.error_J / fine.dissipated_J << " at 2.5e-6 s");
      CHECK(coarse.error_J < 0.02 * coarse.dissipated_J);
      CHECK(fine.error_J < 0.005 * fine.dissipated_J);
      CHECK(fine.error_J < 0.4 * coarse.error_J);
    }
  }
}

// With sliding friction too the box's ledger closes as the step falls (seen 1.4 % at 1e-5 s,
// 0.34 % at 2.5e-6 s). It did not while the tangential spring's stiffness change was left out of
// the ledger (hertz_mindlin.hpp): 4.1 %, 3.0 % and 2.8 % at 1e-5, 2.5e-6 and 1.25e-6 s.
TEST_CASE("the energy ledger with sliding friction closes as the step falls") {
  const Ledger coarse = box_ledger({0.5, 0.4, 0.1}, {0.5, 0.5, 0.05}, 1e-5);
  const Ledger fine = box_ledger({0.5, 0.4, 0.1}, {0.5, 0.5, 0.05}, 2.5e-6);
  MESSAGE("box with sliding friction: ledger error " << coarse.error_J / coarse.dissipated_J << " at dt 1e-5 s, "
                                                     << fine.error_J / fine.dissipated_J << " at 2.5e-6 s");
  CHECK(coarse.error_J < 0.02 * coarse.dissipated_J);
  CHECK(fine.error_J < 0.005 * fine.dissipated_J);
  CHECK(fine.error_J < 0.4 * coarse.error_J);
}

TEST_CASE("SJKR: a sphere resting on a plane sinks to the analytic overlap K d^1.5 = m g + k 2 pi R d") {
  const double k = 1e5;
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  System plain(materials({0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}), cfg);
  System sticky(materials(sjkr(k), sjkr(k)), cfg);
  resting_sphere(plain, {}, {});
  resting_sphere(sticky, {}, {});
  plain.step(20000);
  sticky.step(20000);
  const double K = hertz_K(sticky), c = 2.0 * kPi * k * kR;
  // Bisection on K d^1.5 - c d - m g = 0 above d = (c / K)^2, where the Hertz force passes c d.
  double lo = std::pow(c / K, 2.0), hi = 1e-3 * kR + 100.0 * lo, d = lo;
  for (int it = 0; it < 200; ++it) {
    d = 0.5 * (lo + hi);
    (K * std::pow(d, 1.5) - c * d - kMass * kG > 0.0 ? hi : lo) = d;
  }
  const double d_plain = kR - plain.particles().x[0].z, d_sticky = kR - sticky.particles().x[0].z;
  MESSAGE("resting overlap: " << d_plain << " m without cohesion, " << d_sticky << " m with (analytic " << d << " m)");
  CHECK(d_sticky == doctest::Approx(d).epsilon(0.005));
  CHECK(d_sticky > 2.0 * d_plain);
}

TEST_CASE("SJKR: a sphere hangs under a ceiling below the pull-off force and falls above it; a pair sticks") {
  const double k = 1e5;
  const MaterialTable mt = materials(sjkr(k), sjkr(k));
  const double K = 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(kR), c = 2.0 * kPi * k * kR;
  // Net attraction c d - K d^1.5 peaks at d* = (2c / 3K)^2 with F_po = c d* / 3.
  const double d_star = std::pow(2.0 * c / (3.0 * K), 2.0), f_po = c * d_star / 3.0;
  const double d0 = std::pow(c / K, 2.0);  // unloaded equilibrium
  auto hang = [&](const MaterialTable& m, double load) {
    SystemConfig cfg;
    cfg.dt_s = 1e-5;
    cfg.gravity_m_s2 = {0, 0, -load / kMass};
    System sys(m, cfg);
    sys.add_plane({{0, 0, 0}, {0, 0, -1}, 1, "ceiling"});
    sys.add_particle({0, 0, -(kR - d0)}, {}, kR, 0);
    sys.step(20000);
    return -sys.particles().x[0].z - kR;  // gap below the ceiling (< 0: touching)
  };
  CHECK(hang(mt, 0.9 * f_po) < 0.0);
  CHECK(hang(mt, 1.1 * f_po) > kR);
  CHECK(hang(materials({0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}), 0.5 * f_po) > kR);
  // Zero gravity: two touching spheres at rest stick with SJKR and part without it.
  for (bool cohesive : {true, false}) {
    SystemConfig cfg;
    cfg.dt_s = 1e-5;
    cfg.gravity_m_s2 = {0, 0, 0};
    System sys(cohesive ? materials(sjkr(k), sjkr(k)) : materials({0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}), cfg);
    const double ov = 2e-6;
    sys.add_particle({-kR + 0.5 * ov, 0, 0}, {}, kR, 0);
    sys.add_particle({kR - 0.5 * ov, 0, 0}, {}, kR, 0);
    sys.step(20000);
    const double gap = std::abs(sys.particles().x[1].x - sys.particles().x[0].x) - 2 * kR;
    CAPTURE(cohesive);
    if (cohesive) CHECK(gap < 0.0);
    else CHECK(gap > 1e-4);
  }
}
