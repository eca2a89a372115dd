// The effect forms against the catalogue's formulas (DESIGN.md), worked by hand.
#include <cmath>
#include <cstring>
#include <doctest/doctest.h>
#include <initializer_list>
#include <string>

#include "auger/estimator/effect_text.hpp"
#include "auger/estimator/effects.hpp"

using namespace auger;

namespace {

// Base model for the tests: Q_m = 0.1 n t/h, P_m = 0.005 n kW.
bool linear_base(const void*, double n_rpm, double* Q, double* P) {
  *Q = 0.1 * n_rpm;
  *P = 0.005 * n_rpm;
  return true;
}

struct Out {
  double Q, P;
};

Out run(const EffectSet& set, double n, double hopper = 0, double hours = 0, double t = 0) {
  const BaseModel base{nullptr, &linear_base};
  EffectInputs in;
  in.n_rpm = n;
  in.hopper_level = hopper;
  in.hours = hours;
  in.t_s = t;
  Out o{};
  REQUIRE(apply_effects(set, base, in, 0.1 * n, 0.005 * n, &o.Q, &o.P));
  return o;
}

EffectSet one(EffectKind kind, std::initializer_list<double> params) {
  Effect e;
  e.kind = kind;
  std::size_t i = 0;
  for (double p : params) e.params[i++] = p;
  EffectSet s;
  REQUIRE(s.add(e) == Status::kOk);
  return s;
}

}  // namespace

TEST_CASE("each catalogue form, at n = 50 rpm where Q_m = 5 t/h and P_m = 0.25 kW") {
  SUBCASE("drive_losses: P = P_m/eta + P0 + k n") {
    const Out o = run(one(EffectKind::kDriveLosses, {0.8, 0.05, 0.001}), 50);
    CHECK(o.P == doctest::Approx(0.25 / 0.8 + 0.05 + 0.05));
    CHECK(o.Q == doctest::Approx(5.0));
  }
  SUBCASE("fill_level scales both") {
    const Out o = run(one(EffectKind::kFillLevel, {3.6}), 50);
    CHECK(o.Q == doctest::Approx(18.0));
    CHECK(o.P == doctest::Approx(0.9));
  }
  SUBCASE("inlet_limit above n_c: Q = Q_m(n_c) + beta (Q_m - Q_m(n_c)), P scaled with Q") {
    const Out o = run(one(EffectKind::kInletLimit, {40, 0.3}), 50);
    CHECK(o.Q == doctest::Approx(4.0 + 0.3 * 1.0));
    CHECK(o.P == doctest::Approx(0.25 * 4.3 / 5.0));
    const Out below = run(one(EffectKind::kInletLimit, {60, 0.3}), 50);
    CHECK(below.Q == doctest::Approx(5.0));
  }
  SUBCASE("flight_wear: Q = Q_m (1 - w hours/1000)") {
    const Out o = run(one(EffectKind::kFlightWear, {0.02}), 50, 0, 5000);
    CHECK(o.Q == doctest::Approx(5.0 * 0.9));
    CHECK(o.P == doctest::Approx(0.25));
  }
  SUBCASE("flight_wear from h0 on, and a curve that is not a line") {
    CHECK(run(one(EffectKind::kFlightWear, {0.02, 3000}), 50, 0, 5000).Q == doctest::Approx(5.0 * 0.96));
    CHECK(run(one(EffectKind::kFlightWear, {0.02, 1000, 1.0}), 50, 0, 5000).Q == doctest::Approx(5.0 * (1.0 - 0.02 * 16.0)));
  }
  SUBCASE("feed_head: Q and P raised by the head, the level 1 without a level sensor") {
    const EffectSet s = one(EffectKind::kFeedHead, {0.2, 0.5});
    const Out o = run(s, 50, 0.5);
    CHECK(o.Q == doctest::Approx(5.0 * 1.1));
    CHECK(o.P == doctest::Approx(0.25 * 1.25));
    // bend: the level to the power 1 + bend (0.25^0.5 = 0.5).
    const Out bent = run(one(EffectKind::kFeedHead, {0.2, 0.5, -0.5}), 50, 0.25);
    CHECK(bent.Q == doctest::Approx(5.0 * 1.1));
    CHECK(bent.P == doctest::Approx(0.25 * 1.25));
    EffectInputs in;
    in.n_rpm = 50;
    in.has_hopper_level = false;
    double Q = 0, P = 0;
    REQUIRE(apply_effects(s, BaseModel{nullptr, nullptr}, in, 5.0, 0.25, &Q, &P));
    CHECK(Q == doctest::Approx(6.0));
    CHECK(P == doctest::Approx(0.375));
  }
  SUBCASE("aeration: both scaled by 1 - a n") {
    const Out o = run(one(EffectKind::kAeration, {0.002}), 50);
    CHECK(o.Q == doctest::Approx(4.5));
    CHECK(o.P == doctest::Approx(0.225));
  }
  SUBCASE("scale_gain: Q = g Q_m + b") {
    const Out o = run(one(EffectKind::kScaleGain, {1.1, -0.2}), 50);
    CHECK(o.Q == doctest::Approx(5.3));
  }
  SUBCASE("hopper_shear: P = P_m + c level") {
    const Out o = run(one(EffectKind::kHopperShear, {0.1}), 50, 0.6);
    CHECK(o.P == doctest::Approx(0.31));
  }
  SUBCASE("hopper_shear with bend: P = P_m + c level^(1 + bend)") {
    const Out o = run(one(EffectKind::kHopperShear, {0.1, 1.0}), 50, 0.6);
    CHECK(o.P == doctest::Approx(0.25 + 0.1 * 0.36));
  }
  SUBCASE("material_change: P = m P_m from t0 on") {
    const EffectSet s = one(EffectKind::kMaterialChange, {100, 1.4});
    CHECK(run(s, 50, 0, 0, 99).P == doctest::Approx(0.25));
    CHECK(run(s, 50, 0, 0, 100).P == doctest::Approx(0.35));
  }
  SUBCASE("scale_lag leaves the static prediction alone") {
    const Out o = run(one(EffectKind::kScaleLag, {5, 2}), 50);
    CHECK(o.Q == doctest::Approx(5.0));
  }
}

TEST_CASE("effects apply in catalogue order whatever order they were added in") {
  EffectSet s;
  Effect drive;
  drive.kind = EffectKind::kDriveLosses;
  drive.params[0] = 0.5;
  Effect fill;
  fill.kind = EffectKind::kFillLevel;
  fill.params[0] = 2.0;
  REQUIRE(s.add(drive) == Status::kOk);
  REQUIRE(s.add(fill) == Status::kOk);
  CHECK(s.items[0].kind == EffectKind::kFillLevel);
  // fill first (0.25 -> 0.5), then the drive (0.5 / 0.5 = 1.0).
  CHECK(run(s, 50).P == doctest::Approx(1.0));
  fill.params[0] = 3.0;  // the same kind again replaces it
  REQUIRE(s.add(fill) == Status::kOk);
  CHECK(s.count == 2);
  CHECK(run(s, 50).P == doctest::Approx(1.5));
}

TEST_CASE("effect lines read and write back") {
  Effect e;
  const char* line = "inlet_limit n_c_rpm=52 beta=0.3";
  REQUIRE(parse_effect(line, std::strlen(line), &e) == Status::kOk);
  CHECK(e.kind == EffectKind::kInletLimit);
  CHECK(e.params[0] == 52.0);
  CHECK(e.params[1] == doctest::Approx(0.3));
  char text[128];
  REQUIRE(format_effect(e, text, sizeof text));
  Effect back;
  REQUIRE(parse_effect(text, std::strlen(text), &back) == Status::kOk);
  CHECK(back.params[1] == doctest::Approx(0.3).epsilon(1e-15));
  // feed_head's, flight_wear's and hopper_shear's optional h0 and bend: written only when not neutral.
  const char* lines[] = {"feed_head h_q=0.15 h_p=0.4", "feed_head h_q=0.15 h_p=0.4 bend=-0.3", "flight_wear w_per_kh=0.05", "flight_wear w_per_kh=0.05 h0=1300",
                         "flight_wear w_per_kh=0.05 h0=1300 bend=-0.5", "hopper_shear c_kW=0.1",
                         "hopper_shear c_kW=0.1 bend=0.6"};
  for (const char* l : lines) {
    CAPTURE(l);
    Effect x;
    REQUIRE(parse_effect(l, std::strlen(l), &x) == Status::kOk);
    REQUIRE(format_effect(x, text, sizeof text));
    Effect y;
    REQUIRE(parse_effect(text, std::strlen(text), &y) == Status::kOk);
    for (std::size_t i = 0; i < kMaxEffectParams; ++i) CHECK(y.params[i] == x.params[i]);
    CHECK(std::string(text).find("bend") == (std::string(l).find("bend") == std::string::npos ? std::string::npos : std::string(text).find("bend")));
  }
  CHECK(parse_effect("feed_head h_q=-1.5 h_p=0.2", 26, &e) == Status::kBadEffect);
  const char* bad_bend = "feed_head h_q=0.1 h_p=0.2 bend=-1";
  CHECK(parse_effect(bad_bend, std::strlen(bad_bend), &e) == Status::kBadEffect);
  const char* bad_shear = "hopper_shear c_kW=0.1 bend=-1.2";
  CHECK(parse_effect(bad_shear, std::strlen(bad_shear), &e) == Status::kBadEffect);
  const char* bad[] = {"inlet_limit n_c_rpm=52", "nosuch f=1", "fill_level f=x", "fill_level g=1",
                       "fill_level f=1e"};
  for (const char* b : bad) CHECK(parse_effect(b, std::strlen(b), &e) == Status::kBadEffect);
}

TEST_CASE("LagFilter: dead time tau, then a first-order rise with time constant T") {
  LagFilter f;
  f.reset(2.0, 4.0, 0.0);
  double y = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;  // a step from 0 to 10 t/h at t = 0
    y = f.step(t, 10.0);
    if (t < 1.95) CHECK(y == doctest::Approx(0.0));
    if (std::fabs(t - 6.0) < 1e-9) CHECK(y == doctest::Approx(10.0 * (1.0 - std::exp(-1.0))).epsilon(0.02));
  }
  CHECK(y == doctest::Approx(10.0 * (1.0 - std::exp(-18.0 / 4.0))).epsilon(0.02));
}

TEST_CASE("effects whose parameters cannot be are refused when read") {
  auto reads = [](const char* text) {
    Effect e;
    return parse_effect(text, std::strlen(text), &e) == Status::kOk;
  };
  CHECK_FALSE(reads("fill_level f=-3"));
  CHECK_FALSE(reads("fill_level f=0"));
  CHECK_FALSE(reads("fill_level f=1e999"));
  CHECK_FALSE(reads("scale_gain g=-1 b_tph=0"));
  CHECK_FALSE(reads("material_change t0_s=10 m=0"));
  CHECK_FALSE(reads("drive_losses eta=-0.8 P0_kW=0 k_kW_per_rpm=0"));
  CHECK_FALSE(reads("inlet_limit n_c_rpm=-5 beta=0.3"));
  CHECK_FALSE(reads("inlet_limit n_c_rpm=50 beta=-0.3"));
  CHECK_FALSE(reads("scale_lag tau_s=2 T_s=-1"));
  CHECK(reads("fill_level f=0.8"));
  CHECK(reads("drive_losses eta=0.85 P0_kW=-0.01 k_kW_per_rpm=0"));
  Effect ok;
  ok.kind = EffectKind::kFillLevel;
  ok.params[0] = -1.0;
  CHECK(std::string(effect_problem(ok)).find("f must be > 0") == 0);
  ok.params[0] = 1.0;
  CHECK(effect_problem(ok) == nullptr);
}
