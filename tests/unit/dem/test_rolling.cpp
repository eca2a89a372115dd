// The rolling-resistance laws (rolling.hpp) on their own: CDT, its LIGGGHTS form and EPSD.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "auger/dem/contact/rolling.hpp"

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
  s.I_star = 1.4 * 1.9e-4 * 9e-6;
  s.dt = dt;
  return s;
}

constexpr double kFn = 1.86e-3, kKn = 1200.0;  // a 3 mm cement sphere resting on a plane

// A law without history on the normal force fn (elastic: k_n d = fn).
template <class Law>
RollingResult roll(const Law& law, const ContactState& s, double fn) {
  Vec3 no_history;
  return law.evaluate(s, NormalLoad{fn, fn / s.overlap}, no_history);
}

}  // namespace

TEST_CASE("CDT: constant torque against the rolling direction") {
  const RollingResult r = roll(CdtRolling{0.1}, state({0, 5.0, 0}), kFn);
  CHECK(r.torque.y == doctest::Approx(-0.1 * 3e-3 * kFn));
  CHECK(r.torque.x == 0.0);
  CHECK(r.dissipated_J == doctest::Approx(0.1 * 3e-3 * kFn * 5.0 * 1e-5));
}

TEST_CASE("CDT in LIGGGHTS's form: the elastic normal force, and no resistance to twisting") {
  // Rolling only: the same torque as CDT on the same force.
  const RollingResult rolling = roll(CdtElasticRolling{0.1}, state({0, 5.0, 0}), kFn);
  CHECK(rolling.torque.y == doctest::Approx(-0.1 * 3e-3 * kFn));
  CHECK(rolling.dissipated_J == doctest::Approx(0.1 * 3e-3 * kFn * 5.0 * 1e-5));
  // Twisting only (spin along the normal): none; CDT resists it.
  CHECK(norm(roll(CdtElasticRolling{0.1}, state({0, 0, 5.0}), kFn).torque) == 0.0);
  CHECK(norm(roll(CdtRolling{0.1}, state({0, 0, 5.0}), kFn).torque) == doctest::Approx(0.1 * 3e-3 * kFn));
  // Both: the full torque along the spin with its normal part taken out (LIGGGHTS
  // rolling_model_cdt.h, torsionTorque off): magnitude mu_r R F cos(angle to the plane).
  const RollingResult both = roll(CdtElasticRolling{0.1}, state({0, 3.0, 4.0}), kFn);
  CHECK(both.torque.y == doctest::Approx(-0.1 * 3e-3 * kFn * 0.6));
  CHECK(both.torque.z == 0.0);
  CHECK(both.dissipated_J == doctest::Approx(0.1 * 3e-3 * kFn * 0.6 * 3.0 * 1e-5));
  // The elastic force is what the caller passes: a pulling (negative) force gives none.
  CHECK(norm(roll(CdtElasticRolling{0.1}, state({0, 5.0, 0}), -kFn).torque) == 0.0);
}

TEST_CASE("EPSD: below the cap the spring is elastic; above it the contact rolls and keeps a plastic rotation") {
  const EpsdRolling law{0.1, 0.0};
  const double kr = 2.25 * kKn * 0.01 * 9e-6;
  const double cap = 0.1 * 3e-3 * kFn;
  const double theta_cap = cap / kr;
  const double w = 1.0, dt = 1e-5;
  const int steps_to_cap = static_cast<int>(theta_cap / (w * dt));
  // Elastic: turn to half the cap and back; the torque is -k_r theta on the way and returns to 0.
  Vec3 h{};
  double diss = 0.0;
  RollingResult r;
  for (int k = 0; k < steps_to_cap / 2; ++k) {
    r = law.evaluate(state({0, w, 0}, dt), NormalLoad{kFn, kKn}, h);
    diss += r.dissipated_J;
  }
  const double theta = (steps_to_cap / 2) * w * dt;
  CHECK(r.torque.y == doctest::Approx(-kr * theta).epsilon(1e-9));
  CHECK(r.elastic_J == doctest::Approx(0.5 * kr * theta * theta).epsilon(1e-9));
  for (int k = 0; k < steps_to_cap / 2; ++k) r = law.evaluate(state({0, -w, 0}, dt), NormalLoad{kFn, kKn}, h);
  CHECK(std::abs(r.torque.y) < 1e-12 * cap);
  CHECK(diss == 0.0);
  // Plastic: turn to twice the cap, the torque stays at the cap; the torque is zero again after
  // turning back by theta_cap only: the rest, theta_cap, is a permanent rotation.
  h = Vec3{};
  for (int k = 0; k < 2 * steps_to_cap; ++k) r = law.evaluate(state({0, w, 0}, dt), NormalLoad{kFn, kKn}, h);
  CHECK(r.torque.y == doctest::Approx(-cap).epsilon(1e-12));
  CHECK(r.dissipated_J > 0.0);
  for (int k = 0; k < steps_to_cap; ++k) r = law.evaluate(state({0, -w, 0}, dt), NormalLoad{kFn, kKn}, h);
  CHECK(std::abs(r.torque.y) < 0.01 * cap);
}

TEST_CASE("EPSD: twist gives no rolling torque, and an unloaded contact drops its spring") {
  const EpsdRolling law{0.1, 0.5};
  Vec3 h{};
  RollingResult r = law.evaluate(state({0, 0, 50.0}), NormalLoad{kFn, kKn}, h);
  CHECK(norm(r.torque) == 0.0);
  r = law.evaluate(state({0, 20.0, 0}), NormalLoad{kFn, kKn}, h);
  CHECK(norm(h) > 0.0);
  const double stored = r.elastic_J;
  r = law.evaluate(state({0, 20.0, 0}), NormalLoad{-1e-4, kKn}, h);  // tensile normal force: no cap
  CHECK(norm(h) == 0.0);
  CHECK(r.dissipated_J == doctest::Approx(stored));
}

TEST_CASE("EPSD: the torque never exceeds mu_r R* F_n, damping included, and the history turns with the contact") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const EpsdRolling law{0.1, 1.0};
  Vec3 h{};
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    ContactState s = state({200 * u(rng), 200 * u(rng), 200 * u(rng)});
    Vec3 n{0.1 * u(rng), 0.1 * u(rng), 1.0};
    s.n = n * (1.0 / norm(n));
    const double fn = kFn * (1.0 + 0.5 * u(rng));
    const RollingResult r = law.evaluate(s, NormalLoad{fn, kKn}, h);
    worst = std::max(worst, norm(r.torque) / (0.1 * 3e-3 * fn));
    CHECK(std::abs(dot(h, s.n)) < 1e-12 * (norm(h) + 1e-30));
  }
  CHECK(worst <= 1.0 + 1e-12);
  CHECK(worst > 0.99);  // the cap is reached
}
