// The Hertz-Mindlin contact law on one contact (contact/hertz_mindlin.hpp): the normal force
// against its elastic energy, the damping, the capped tangential spring and the rolling torque.
#include <doctest/doctest.h>

#include <cmath>

#include "auger/dem/contact/hertz_mindlin.hpp"

using namespace auger::dem;
using contact::ContactState;
using contact::hertz_mindlin;

namespace {

PairCoefficients coeffs(double e, double mu, double mur) {
  MaterialTable t;
  t.add({"m", 1675, 1e7, 0.25});
  t.set_pair(0, 0, {e, mu, mur});
  return t.pair(0, 0);
}

ContactState state(double overlap) {
  ContactState s;
  s.overlap = overlap;
  s.n = {0, 0, 1};
  s.R_star = 1.5e-3;
  s.m_star = 1e-4;
  s.dt = 1e-6;
  return s;
}

}  // namespace

TEST_CASE("normal force is minus the derivative of the elastic energy") {
  const PairCoefficients c = coeffs(1.0, 0.0, 0.0);
  for (double d : {1e-6, 1e-5, 1e-4}) {
    Vec3 sh{};
    const double h = d * 1e-4;
    const double up = hertz_mindlin(state(d + h), c, sh).elastic_J;
    const double dn = hertz_mindlin(state(d - h), c, sh).elastic_J;
    const double fn = hertz_mindlin(state(d), c, sh).fn;
    CHECK(fn == doctest::Approx((up - dn) / (2 * h)).epsilon(1e-6));
    // Hertz: F = 4/3 E* sqrt(R*) d^1.5, pointing away from the other body
    CHECK(fn == doctest::Approx(4.0 / 3.0 * c.E_star * std::sqrt(1.5e-3) * std::pow(d, 1.5)));
    CHECK(hertz_mindlin(state(d), c, sh).force.z == doctest::Approx(-fn));
  }
}

TEST_CASE("normal damping opposes the approach and follows 2 sqrt(5/6) beta sqrt(S_n m*)") {
  const PairCoefficients c = coeffs(0.5, 0.0, 0.0);
  ContactState s = state(1e-5);
  Vec3 sh{};
  const double f0 = hertz_mindlin(s, c, sh).fn;
  s.v_rel = {0, 0, 0.1};  // approaching
  const double f1 = hertz_mindlin(s, c, sh).fn;
  const double Sn = 2 * c.E_star * std::sqrt(1.5e-3 * 1e-5);
  CHECK(f1 - f0 == doctest::Approx(2 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(Sn * 1e-4) * 0.1));
}

TEST_CASE("tangential force: spring, Coulomb cap, history in the tangent plane") {
  const PairCoefficients c = coeffs(0.5, 0.3, 0.0);
  ContactState s = state(1e-5);
  s.v_rel = {0.01, 0, 0};
  Vec3 sh{};
  contact::ContactResult r{};
  for (int k = 0; k < 10; ++k) r = hertz_mindlin(s, c, sh);
  CHECK(sh.x == doctest::Approx(1e-7));  // 10 steps of 0.01 m/s x 1e-6 s
  CHECK(r.tangential.x < 0.0);           // opposes the slip
  // Many steps more: the force is capped at mu F_n and the history stops growing.
  for (int k = 0; k < 100000; ++k) r = hertz_mindlin(s, c, sh);
  CHECK(norm(r.tangential) == doctest::Approx(0.3 * r.fn));
  const double sh_len = norm(sh);
  r = hertz_mindlin(s, c, sh);
  CHECK(norm(sh) == doctest::Approx(sh_len));
  // Turning the normal keeps the history's length and lays it into the new tangent plane.
  const double a = 0.2;
  s.n = {std::sin(a), 0, std::cos(a)};
  s.v_rel = {};
  Vec3 h = sh;
  hertz_mindlin(s, c, h);
  CHECK(std::abs(dot(h, s.n)) < 1e-15);
  CHECK(norm(h) == doctest::Approx(norm(sh)).epsilon(1e-3));
}

TEST_CASE("rolling resistance: a constant torque mu_r R* F_n against the relative rotation") {
  const PairCoefficients c = coeffs(0.5, 0.3, 0.1);
  ContactState s = state(1e-5);
  s.w_rel = {0, 3.0, 0};
  Vec3 sh{};
  const auto r = hertz_mindlin(s, c, sh);
  CHECK(r.rolling_torque.y == doctest::Approx(-0.1 * 1.5e-3 * r.fn));
  CHECK(r.rolling_torque.x == 0.0);
  s.w_rel = {0, 300.0, 0};
  CHECK(hertz_mindlin(s, c, sh).rolling_torque.y == doctest::Approx(r.rolling_torque.y));
}
