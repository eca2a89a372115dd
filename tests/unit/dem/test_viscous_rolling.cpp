// The viscous rolling law (viscous_rolling.hpp): its torque and dissipation, the spin it slows
// against the analytic exponential, alone and in the engine, and its name in a scenario file.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/dem/scenario/scenario_general.hpp"
#include "auger/units.hpp"
#include "validation/dem_test_util.hpp"

using namespace auger::dem;
using namespace auger::dem::contact;

namespace {

ContactState state(const Vec3& w, double dt = 1e-5) {
  ContactState s;
  s.overlap = 1e-6;
  s.n = {0, 0, 1};
  s.w_rel = w;
  s.R_star = 3e-3;
  s.m_star = 1.9e-4;
  s.dt = dt;
  return s;
}

constexpr double kFn = 1.86e-3, kKn = 1200.0;  // a 3 mm cement sphere resting on a plane

RollingResult torque_of(const ViscousRolling& law, const ContactState& s, double fn) {
  Vec3 no_history;
  return law.evaluate(s, NormalLoad{fn, kKn}, no_history);
}

}  // namespace

TEST_CASE("viscous: M = -mu_r R*^2 F_n w_rel, in proportion to the spin, twist included, none when pulled") {
  const ViscousRolling law{2.0};  // s/m
  const double c = 2.0 * 3e-3 * 3e-3 * kFn;  // N m s
  const RollingResult r = torque_of(law, state({0, 5.0, 0}), kFn);
  CHECK(r.torque.y == doctest::Approx(-c * 5.0));
  CHECK(r.torque.x == 0.0);
  CHECK(r.dissipated_J == doctest::Approx(c * 25.0 * 1e-5));
  CHECK(r.elastic_J == 0.0);
  // Twice the spin, twice the torque (CDT's would not change).
  CHECK(torque_of(law, state({0, 10.0, 0}), kFn).torque.y == doctest::Approx(2.0 * r.torque.y));
  // Twisting (spin along the normal) is resisted like rolling, as by `cdt`.
  CHECK(torque_of(law, state({0, 0, 5.0}), kFn).torque.z == doctest::Approx(-c * 5.0));
  // Along the spin whatever its direction; the dissipation is the torque's power.
  const Vec3 w{3.0, -4.0, 12.0};
  const RollingResult any = torque_of(law, state(w), kFn);
  CHECK(norm(cross(any.torque, w)) < 1e-12 * norm(any.torque) * norm(w));
  CHECK(any.dissipated_J == doctest::Approx(-dot(any.torque, w) * 1e-5));
  // A pulling (negative) normal force, a zero coefficient or no spin: no torque.
  CHECK(norm(torque_of(law, state({0, 5.0, 0}), -kFn).torque) == 0.0);
  CHECK(norm(torque_of(ViscousRolling{0.0}, state({0, 5.0, 0}), kFn).torque) == 0.0);
  CHECK(norm(torque_of(law, state({0, 0, 0}), kFn).torque) == 0.0);
}

TEST_CASE("viscous: a spin slowed by the law alone decays as exp(-mu_r R*^2 F_n t / I), the lost energy dissipated") {
  // I dw/dt = -c w, stepped as the engine's integrator does (explicit: w += M dt / I).
  const ViscousRolling law{5.0};
  const double R = 3e-3, m = 1.9e-4, I = 0.4 * m * R * R, dt = 1e-5, w0 = 50.0;
  const double rate = 5.0 * R * R * kFn / I;  // 1/s
  Vec3 w{0, 0, w0};
  double dissipated = 0.0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    const RollingResult r = torque_of(law, state(w, dt), kFn);
    dissipated += r.dissipated_J;
    w += r.torque * (dt / I);
  }
  const double t = steps * dt;
  MESSAGE("rate " << rate << " 1/s, w(" << t << " s) = " << w.z << " rad/s against " << w0 * std::exp(-rate * t));
  CHECK(rate * t > 1.0);  // decayed past 1/e
  CHECK(w.z == doctest::Approx(w0 * std::exp(-rate * t)).epsilon(rate * dt * rate * t));
  const double lost = 0.5 * I * (w0 * w0 - w.z * w.z);
  CHECK(dissipated == doctest::Approx(lost).epsilon(rate * dt));
}

TEST_CASE("viscous in the engine: a sphere resting on a plane and spinning on it, slows as exp(-2.5 mu_r g t)") {
  // Resting: F_n = m g; the spin along the normal moves the contact point nowhere (no tangential
  // force), so only the rolling law acts: I dw/dt = -mu_r R^2 m g w with I = 2/5 m R^2 (a wall
  // contact: R* = R), a rate of 2.5 mu_r g whatever the size.
  const double mu_v = 0.5, g = 9.81, R = 3e-3, w0 = 40.0;
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.add({"w", 7800, 1e7, 0.25});
  PairProperties pp;
  pp.restitution = 0.5;
  pp.friction = 0.5;
  pp.rolling_friction = mu_v;
  pp.rolling_model = "viscous";
  t.set_pair(0, 1, pp);
  t.set_pair(0, 0, pp);
  REQUIRE(std::holds_alternative<ViscousRolling>(t.pair(0, 1).rolling));
  CHECK(!needs_full_loop(t.pair(0, 1).rolling));  // the default contact loop runs it
  // The Hertz overlap that carries the weight: m g = 4/3 E* sqrt(R) d^{3/2}.
  const double m = 1675 * 4.0 / 3.0 * auger::kPi * R * R * R;
  const double d = std::pow(3.0 * m * g / (4.0 * t.pair(0, 1).E_star * std::sqrt(R)), 2.0 / 3.0);
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, -g};
  cfg.threads = 1;
  System sys(std::move(t), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_particle({0, 0, R - d}, {0, 0, 0}, R, 0, {0, 0, w0});
  sys.initialize();
  const double rate = 2.5 * mu_v * g;
  sys.step(static_cast<std::uint64_t>(std::ceil(0.1 / sys.dt_s())));
  const double tt = sys.time_s();
  const Particles& p = sys.particles();
  MESSAGE("dt " << sys.dt_s() << " s, w(" << tt << " s) = " << p.w[0].z << " rad/s against "
                << w0 * std::exp(-rate * tt) << "; rest height error " << p.x[0].z - (R - d) << " m");
  CHECK(rate * tt > 1.0);
  CHECK(p.w[0].z == doctest::Approx(w0 * std::exp(-rate * tt)).epsilon(1e-3));
  CHECK(std::abs(p.w[0].x) + std::abs(p.w[0].y) < 1e-9 * w0);
  CHECK(std::abs(p.x[0].z - (R - d)) < 1e-3 * d);  // it stayed at rest
}

TEST_CASE("viscous: chosen by name in a scenario file's [[pair]]; an unknown law's message lists it") {
  const std::string text = R"([case]
kind = "general"
[[material]]
name = "glass"
density_kg_m3 = 2500
shear_modulus_Pa = 1.0e7
[[pair]]
a = "glass"
b = "glass"
restitution = 0.3
friction = 0.5
rolling_friction = 0.8
rolling_model = "viscous"
)";
  const std::string path = auger::dem::testing::write_scratch("dem_viscous_pair.toml", text);
  const GeneralScenario sc = load_general_scenario(path);
  std::remove(path.c_str());
  const PairCoefficients& c = sc.materials.pair(0, 0);
  REQUIRE(std::holds_alternative<ViscousRolling>(c.rolling));
  CHECK(std::get<ViscousRolling>(c.rolling).mu_r == 0.8);
  CHECK(sc.materials.properties(0, 0).rolling_model == "viscous");
  MaterialTable t;
  t.add({"m", 1675, 1e7, 0.25});
  PairProperties p;
  p.rolling_model = "viscose";
  CHECK_THROWS_WITH_AS(t.set_pair(0, 0, p), doctest::Contains("known: cdt, cdt_elastic, epsd, viscous"),
                       std::invalid_argument);
  // Its row's checks: what it reads (rolling_friction >= 0), and a property it does not read.
  p.rolling_model = "viscous";
  p.rolling_friction = -1.0;
  CHECK_THROWS_WITH_AS(t.set_pair(0, 0, p), doctest::Contains("rolling_friction must be >= 0"), std::invalid_argument);
  p.rolling_friction = 1.0;
  p.rolling_damping = 0.3;
  CHECK_THROWS_WITH_AS(t.set_pair(0, 0, p), doctest::Contains("rolling_damping"), std::invalid_argument);
}
