// The residual monitor (residual_monitor.hpp) against closed forms: the first-order response
// r0 (1 - exp(-t/T)) to a residual step and its decay, the alarm hold_s after the first step
// out of band for a residual that leaves the band at a known time, the reset in band, and the
// meanings of no residual yet, a non-finite residual, dt <= 0 and T = 0.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include "auger/estimator/residual_monitor.hpp"

using namespace auger;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// The firmware keeps both in its 1 KB state, created by zeroing raw storage.
static_assert(std::is_trivially_copyable<ResidualSmoother>::value &&
                  std::is_trivially_destructible<ResidualSmoother>::value &&
                  std::is_standard_layout<ResidualSmoother>::value,
              "plain data");
static_assert(std::is_trivially_copyable<BandTimer>::value && std::is_trivially_destructible<BandTimer>::value &&
                  std::is_standard_layout<BandTimer>::value,
              "plain data");
static_assert(sizeof(ResidualSmoother) == sizeof(double) && sizeof(BandTimer) == sizeof(std::uint64_t),
              "no room for more in the firmware's state");

}  // namespace

TEST_CASE("a residual step reads r0 (1 - exp(-t/T)) at every step, whatever the step lengths") {
  const double r0 = 3.0, T = 2.0;
  const double steps[] = {0.01, 0.037, 0.2, 0.5, 1.3, 0.001, 0.25, 2.0, 0.07, 0.6};
  ResidualSmoother s;
  double t = 0.0;
  for (int round = 0; round < 3; ++round) {
    for (double dt : steps) {
      s.step(r0, dt, T);
      t += dt;
      INFO("t = " << t);
      CHECK(s.value == doctest::Approx(r0 * (1.0 - std::exp(-t / T))).epsilon(1e-13));
    }
  }
  // Then the residual is gone: the smoothed one decays as exp(-(t - t1)/T).
  const double t1 = t, v1 = s.value;
  for (double dt : steps) {
    s.step(0.0, dt, T);
    t += dt;
    CHECK(s.value == doctest::Approx(v1 * std::exp(-(t - t1) / T)).epsilon(1e-12));
  }
  // One weight for several residuals is the same as each computing its own.
  ResidualSmoother a, b;
  a.step(r0, 0.3, T);
  b.step(r0, smoothing_weight(0.3, T));
  CHECK(a.value == b.value);
}

TEST_CASE("before the first residual there is no value; the first continues from 0") {
  ResidualSmoother s;
  CHECK_FALSE(s.has_value());
  CHECK(std::isnan(s.value));
  CHECK(s.value_or_zero() == 0.0);
  s.step(kNaN, 0.1, 1.0);  // a missing reading is no first residual
  CHECK_FALSE(s.has_value());

  s.step(5.0, 0.1, 1.0);
  CHECK(s.has_value());
  CHECK(s.value == doctest::Approx(5.0 * (1.0 - std::exp(-0.1))).epsilon(1e-15));

  // The first residual in a step without time (the logger's first sample): 0, a value now.
  ResidualSmoother first;
  first.step(5.0, 0.0, 1.0);
  CHECK(first.has_value());
  CHECK(first.value == 0.0);

  // Zeroed storage (the firmware's init) gives the same values as a reset smoother.
  ResidualSmoother zeroed, fresh;
  std::memset(static_cast<void*>(&zeroed), 0, sizeof zeroed);  // as the firmware creates it
  for (int k = 0; k < 10; ++k) {
    zeroed.step(2.0 + k, 0.05, 0.5);
    fresh.step(2.0 + k, 0.05, 0.5);
    CHECK(zeroed.value == fresh.value);
  }
  fresh.reset();
  CHECK_FALSE(fresh.has_value());
}

TEST_CASE("a non-finite residual leaves the smoother as it was, time included") {
  const double T = 1.5;
  ResidualSmoother s;
  s.step(4.0, 0.2, T);
  const double v = s.value;
  for (double bad : {kNaN, kInf, -kInf}) {
    s.step(bad, 1.0, T);
    CHECK(s.value == v);
  }
  // The next finite residual is smoothed over its own step only, not over the missing ones.
  s.step(-2.0, 0.1, T);
  CHECK(s.value == doctest::Approx(v + (1.0 - std::exp(-0.1 / T)) * (-2.0 - v)).epsilon(1e-15));
}

TEST_CASE("dt <= 0 or not finite: no time passes") {
  CHECK(smoothing_weight(0.0, 2.0) == 0.0);
  CHECK(smoothing_weight(-1.0, 2.0) == 0.0);
  CHECK(smoothing_weight(kNaN, 2.0) == 0.0);
  CHECK(smoothing_weight(kInf, 2.0) == 0.0);
  ResidualSmoother s;
  s.step(1.0, 0.5, 2.0);
  const double v = s.value;
  for (double dt : {0.0, -0.5, kNaN, kInf}) {
    s.step(10.0, dt, 2.0);
    CHECK(s.value == v);
  }

  BandTimer timer;
  CHECK(timer.step(true, 0.5, 1.0) == BandState::kOutOfBand);
  CHECK(timer.step(true, 0.25, 1.0) == BandState::kOutOfBand);
  for (double dt : {0.0, -3.0, kNaN, kInf}) {
    CHECK(timer.step(true, dt, 1.0) == BandState::kOutOfBand);
    CHECK(timer.out_s() == 0.25);
  }
}

TEST_CASE("T = 0: no smoothing, the value is the latest finite residual") {
  for (double T : {0.0, -1.0, kNaN}) {
    CHECK(smoothing_weight(0.1, T) == 1.0);
    CHECK(smoothing_weight(0.0, T) == 1.0);
    ResidualSmoother s;
    const double residuals[] = {0.1, 0.3, -7.25, 1e-300, 42.0};
    for (double r : residuals) {
      s.step(r, 0.01, T);
      CHECK(s.value == r);  // exactly, not 0.1 + (0.3 - 0.1)
      s.step(r + 1.0, 0.0, T);
      CHECK(s.value == r + 1.0);
    }
    s.step(kNaN, 0.01, T);
    CHECK(s.value == 43.0);
  }
}

TEST_CASE("the band: |r_s| above a positive band; no band and no value are in band") {
  CHECK(outside_band(1.5, 1.0));
  CHECK(outside_band(-1.5, 1.0));
  CHECK_FALSE(outside_band(1.0, 1.0));  // on the edge: in band
  CHECK_FALSE(outside_band(0.5, 1.0));
  CHECK_FALSE(outside_band(1e9, 0.0));  // band 0: not checked
  CHECK_FALSE(outside_band(1e9, -1.0));
  CHECK_FALSE(outside_band(kNaN, 1.0));  // no residual yet
  CHECK(outside_band(kInf, 1.0));
}

TEST_CASE("the alarm fires hold_s after the first step out of band, for a known crossing") {
  // 60 (1 - exp(-t/2)) leaves the band of 30 at t = 2 ln 2 = 1.386 s: the first step out of band
  // at 10 ms steps is step 139 (1.39 s), and with a 5 s hold the alarm is at step 639 (6.39 s).
  const double r0 = 60.0, T = 2.0, band = 30.0, hold = 5.0, dt = 0.01;
  const double t_cross = T * std::log(r0 / (r0 - band));
  const int k_out = static_cast<int>(std::ceil(t_cross / dt));
  REQUIRE(k_out == 139);
  const int k_alarm = k_out + 500;
  ResidualSmoother s;
  BandTimer timer;
  int alarms = 0;
  for (int k = 1; k <= 1000; ++k) {
    const BandState before = timer.state(hold);
    s.step(r0, dt, T);
    const BandState now = timer.step(outside_band(s.value, band), dt, hold);
    INFO("step " << k);
    if (k < k_out) {
      CHECK(now == BandState::kInBand);
      CHECK(timer.out_s() == 0.0);
    } else if (k < k_alarm) {
      CHECK(now == BandState::kOutOfBand);
      CHECK(timer.out_s() == doctest::Approx((k - k_out) * dt).epsilon(1e-12));
    } else {
      CHECK(now == BandState::kAlarm);
    }
    if (k == k_out) CHECK(timer.out_s() == 0.0);  // the first step out of band counts 0
    if (k == k_alarm) CHECK(timer.out_s() == hold);  // exactly: whole microseconds
    alarms += now == BandState::kAlarm && before != BandState::kAlarm ? 1 : 0;
  }
  CHECK(alarms == 1);

  // Steps that do not divide the hold: the first step at or past it (never before).
  BandTimer coarse;
  CHECK(coarse.step(true, 0.3, 1.0) == BandState::kOutOfBand);  // 0
  CHECK(coarse.step(true, 0.3, 1.0) == BandState::kOutOfBand);  // 0.3
  CHECK(coarse.step(true, 0.3, 1.0) == BandState::kOutOfBand);  // 0.6
  CHECK(coarse.step(true, 0.3, 1.0) == BandState::kOutOfBand);  // 0.9
  CHECK(coarse.step(true, 0.3, 1.0) == BandState::kAlarm);      // 1.2
  CHECK(coarse.out_s() == doctest::Approx(1.2).epsilon(1e-15));
}

TEST_CASE("one step in band resets the timer; a hold of 0 alarms at once, a NaN hold never") {
  BandTimer timer;
  for (int k = 0; k < 30; ++k) timer.step(true, 0.1, 2.0);
  CHECK(timer.state(2.0) == BandState::kAlarm);
  CHECK(timer.step(false, 0.1, 2.0) == BandState::kInBand);
  CHECK_FALSE(timer.outside());
  CHECK(timer.out_s() == 0.0);
  // Out again: from 0, and the whole hold again before the alarm.
  CHECK(timer.step(true, 0.1, 2.0) == BandState::kOutOfBand);
  CHECK(timer.out_s() == 0.0);
  for (int k = 1; k < 20; ++k) CHECK(timer.step(true, 0.1, 2.0) == BandState::kOutOfBand);
  CHECK(timer.step(true, 0.1, 2.0) == BandState::kAlarm);

  BandTimer at_once;
  CHECK(at_once.step(true, 0.1, 0.0) == BandState::kAlarm);
  CHECK(at_once.step(false, 0.1, 0.0) == BandState::kInBand);

  BandTimer never;
  for (int k = 0; k < 100; ++k) CHECK(never.step(true, 1.0, kNaN) == BandState::kOutOfBand);
}

TEST_CASE("the timer counts whole microseconds: 1000 steps of 10 ms are 10 s exactly") {
  double sum = 0.0;
  for (int k = 0; k < 1000; ++k) sum += 0.01;
  CHECK(sum < 10.0);  // why not a sum of doubles: it would alarm one step late
  BandTimer timer;
  CHECK(timer.step(true, 0.01, 10.0) == BandState::kOutOfBand);  // the first: 0
  for (int k = 1; k < 1000; ++k) CHECK(timer.step(true, 0.01, 10.0) == BandState::kOutOfBand);
  CHECK(timer.step(true, 0.01, 10.0) == BandState::kAlarm);
  CHECK(timer.out_s() == 10.0);

  // The firmware's steps, dt_us / 1e6, come back to the same microseconds.
  BandTimer fw;
  fw.step(true, 0.0, 1e9);
  std::uint64_t us = 0;
  for (std::uint32_t dt_us : {1u, 999u, 10000u, 33333u, 1000000u, 4294967295u}) {
    fw.step(true, static_cast<double>(dt_us) / 1e6, 1e9);
    us += dt_us;
    CHECK(fw.out_us_plus_1 == us + 1u);
  }
}

TEST_CASE("zeroed storage is in band; the count saturates instead of wrapping") {
  BandTimer zeroed;
  std::memset(static_cast<void*>(&zeroed), 0, sizeof zeroed);  // as the firmware creates it
  CHECK(zeroed.state(1.0) == BandState::kInBand);
  CHECK_FALSE(zeroed.outside());

  BandTimer full;
  full.out_us_plus_1 = std::numeric_limits<std::uint64_t>::max() - 5u;
  CHECK(full.step(true, 1.0, 1.0) == BandState::kAlarm);
  CHECK(full.out_us_plus_1 == std::numeric_limits<std::uint64_t>::max());
  CHECK(full.step(true, 1e300, 1.0) == BandState::kAlarm);
  CHECK(full.out_us_plus_1 == std::numeric_limits<std::uint64_t>::max());
}
