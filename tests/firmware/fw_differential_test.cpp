// Differential test: the C API against the C++ estimator it wraps (the same numbers, bit for
// bit, since the firmware must compute what the workstation computes; the monitor's smoothing
// and alarm are the core's residual monitor, which the logger uses) and against the
// double-precision closed forms of analytic.h. Randomised: the seed is printed and can be set
// with AUGER_TEST_SEED.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "analytic.h"
#include "auger/estimator/estimator.hpp"
#include "auger/estimator/residual_monitor.hpp"
#include "auger/estimator/table_view.hpp"
#include "auger/units.hpp"
#include "auger_fw.h"
#include "test_tables.hpp"
#if AUGER_FW_HAVE_SUGGEST
#include "auger/estimator/suggest.hpp"
#endif

namespace {

std::uint32_t test_seed() {
  static const std::uint32_t seed = [] {
    const char* env = std::getenv("AUGER_TEST_SEED");
    const std::uint32_t s = env != nullptr ? static_cast<std::uint32_t>(std::strtoul(env, nullptr, 10))
                                           : std::random_device{}();
    std::cout << "fw_differential_test: seed " << s << " (set AUGER_TEST_SEED to repeat)\n";
    return s;
  }();
  return seed;
}

struct Loaded {
  std::vector<std::uint8_t> blob;
  auger::TableView view;
  auger::Estimator estimator;
};

// Keeps the blob and the C++ view at fixed addresses (the view and estimator point into them).
void load(const char* name, Loaded* out) {
  for (const auto& spec : auger_fw_test::table_specs()) {
    if (std::strcmp(spec.name, name) != 0) continue;
    out->blob = auger::encode_augtab(auger_fw_test::make_table(spec));
    REQUIRE(out->view.open(out->blob.data(), out->blob.size()) == auger::Status::kOk);
    REQUIRE(out->estimator.open(&out->view) == auger::Status::kOk);
    return;
  }
  FAIL("no test table named " << name);
}

auger_fw_config_t config(double D_m, double d_m, double s_m, std::uint8_t clamp) {
  auger_fw_config_t c;
  auger_fw_config_default(&c);
  c.outer_diameter_m = D_m;
  c.shaft_diameter_m = d_m;
  c.pitch_m = s_m;
  c.clamp_to_grid = clamp;
  return c;
}

}  // namespace

TEST_CASE("predictions equal the C++ estimator's bit for bit, and the closed forms") {
  std::mt19937 rng(test_seed());
  std::uniform_real_distribution<double> D(150.0, 200.0), d(60.0, 70.0), s(75.0, 100.0),
      n(20.0, 70.0), wide_n(5.0, 90.0), fill(0.3, 0.6), level(0.0, 1.0), hours(0.0, 5000.0);
  for (const char* name : {"base", "effects", "inlet", "fill"}) {
    CAPTURE(name);
    Loaded cpp;
    load(name, &cpp);
    const bool has_fill = std::strcmp(name, "fill") == 0;
    for (int trial = 0; trial < 40; ++trial) {
      const double Dv = D(rng), dv = d(rng), sv = s(rng), fv = has_fill ? fill(rng) : 0.45;
      const std::uint8_t clamp = trial % 2 == 0 ? 0u : 1u;
      auger_fw_config_t c = config(Dv * 1e-3, dv * 1e-3, sv * 1e-3, clamp);
      c.extra[0] = has_fill ? fv : 0.0;
      auger_fw_t fw;
      REQUIRE(auger_fw_init(&fw, &c, cpp.blob.data(), cpp.blob.size()) == AUGER_FW_OK);
      for (int k = 0; k < 25; ++k) {
        const double n_rpm = clamp != 0u ? wide_n(rng) : n(rng);
        const auger_fw_conditions_t cond = {level(rng), hours(rng), 100.0 * k};
        auger::Query q;
        q.outer_diameter_m = Dv * 1e-3;
        q.shaft_diameter_m = dv * 1e-3;
        q.pitch_m = sv * 1e-3;
        q.speed_rad_s = auger::rpm_to_rad_s(n_rpm);
        q.extra[0] = c.extra[0];
        q.hopper_level = cond.hopper_level;
        q.hours = cond.hours;
        q.time_s = cond.time_s;
        auger::Prediction ref;
        const auger::Status want = cpp.estimator.predict(
            q, clamp != 0u ? auger::OutOfRange::kClamp : auger::OutOfRange::kRefuse, &ref);
        auger_fw_prediction_t got;
        const auger_fw_status_t st = auger_fw_predict(&fw, q.speed_rad_s, &cond, &got);
        REQUIRE(static_cast<int>(st) == static_cast<int>(want));
        if (st != AUGER_FW_OK) continue;
        CHECK(got.flow_kg_s == ref.flow_kg_s);
        CHECK(got.power_W == ref.power_W);
        CHECK(got.base_flow_kg_s == ref.base_flow_kg_s);
        CHECK(got.base_power_W == ref.base_power_W);
        CHECK(got.clamped_axes == ref.clamped_axes);
        // The table alone against the closed form, at the speed actually used.
        const double n_used = std::fmin(std::fmax(n_rpm, 20.0), 70.0);
        const double q_ref = analytic_flow_tph(Dv, dv, sv, n_used, fv) * 1000.0 / 3600.0;
        const double p_ref = analytic_power_interp_kW(Dv, n_used) * 1e3;
        CHECK(std::fabs(got.base_flow_kg_s - q_ref) <= 1e-12 * (1.0 + q_ref));
        CHECK(std::fabs(got.base_power_W - p_ref) <= 1e-9 * (1.0 + p_ref));
      }
    }
  }
}

TEST_CASE("a corrupt blob gets the same status from the C API as from the table view") {
  std::mt19937 rng(test_seed() + 1u);
  Loaded cpp;
  load("base", &cpp);
  const auger_fw_config_t c = config(0.160, 0.070, 0.075, 0u);
  std::uniform_int_distribution<std::size_t> pos(0, cpp.blob.size() - 1);
  std::uniform_int_distribution<int> bit(0, 7);
  int bad = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> b = cpp.blob;
    const std::size_t at = pos(rng);
    b[at] = static_cast<std::uint8_t>(b[at] ^ (1u << bit(rng)));
    std::size_t len = b.size();
    if (trial % 3 == 0) len = pos(rng);  // truncated as well
    auger::TableView view;
    const auger::Status want = view.open(b.data(), len);
    auger_fw_t fw;
    const auger_fw_status_t got = auger_fw_init(&fw, &c, b.data(), len);
    CAPTURE(at);
    CAPTURE(len);
    CHECK(want != auger::Status::kOk);  // one flipped bit never passes the CRC
    CHECK(static_cast<int>(got) == static_cast<int>(want));
    bad += got != AUGER_FW_OK ? 1 : 0;
  }
  CHECK(bad == 300);
}

TEST_CASE("the monitor's scale_lag is auger::LagFilter fed the static predictions") {
  Loaded cpp;
  load("lag", &cpp);
  auger_fw_lag_t lag_storage;
  auger_fw_config_t c = config(0.160, 0.070, 0.075, 0u);
  c.lag_storage = &lag_storage;
  c.lag_storage_bytes = sizeof lag_storage;
  auger_fw_t fw;
  REQUIRE(auger_fw_init(&fw, &c, cpp.blob.data(), cpp.blob.size()) == AUGER_FW_OK);
  const auger::Effect* e = cpp.estimator.effects().find(auger::EffectKind::kScaleLag);
  REQUIRE(e != nullptr);
  auger::LagFilter ref;
  std::mt19937 rng(test_seed() + 2u);
  std::uniform_real_distribution<double> n(20.0, 70.0);
  double n_rpm = 40.0;
  for (int k = 1; k <= 3000; ++k) {
    if (k % 150 == 0) n_rpm = n(rng);
    const double t = static_cast<double>(k * 10000) / 1e6;  // as the monitor keeps time
    auger::Query q;
    q.outer_diameter_m = 0.160;
    q.shaft_diameter_m = 0.070;
    q.pitch_m = 0.075;
    q.speed_rad_s = auger::rpm_to_rad_s(n_rpm);
    q.time_s = t;
    auger::Prediction p;
    REQUIRE(cpp.estimator.predict(q, auger::OutOfRange::kClamp, &p) == auger::Status::kOk);
    const double q_tph = auger::kg_s_to_tph(p.flow_kg_s);
    if (k == 1) ref.reset(e->params[0], e->params[1], q_tph);
    const double want = auger::tph_to_kg_s(ref.step(t, q_tph));
    const auger_fw_measurement_t m = {q.speed_rad_s, p.power_W, want, 0.0, 0.0};
    auger_fw_monitor_out_t out;
    auger_fw_monitor_step(&fw, &m, 10000u, &out);
    REQUIRE(out.predicted_flow_kg_s == want);
    REQUIRE(out.predicted_power_W == p.power_W);
    // The plant here is the model itself: nothing left over.
    REQUIRE(out.flow_residual_kg_s == 0.0);
    REQUIRE(out.power_residual_W == 0.0);
    REQUIRE(out.state == AUGER_FW_MON_OK);
  }
}

TEST_CASE("the monitor's smoothing and alarm are the core's residual monitor, bit for bit") {
  Loaded cpp;
  load("base", &cpp);
  std::mt19937 rng(test_seed() + 4u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    auger_fw_config_t c = config(0.160, 0.070, 0.075, 0u);
    c.residual_time_constant_s = trial == 0 ? 0.0 : 0.2 + 4.0 * unit(rng);
    c.flow_band_kg_s = trial == 1 ? 0.0 : 0.02;
    c.power_band_W = trial == 2 ? 0.0 : 40.0;
    c.alarm_delay_s = trial == 3 ? 0.0 : 0.5 + 2.5 * unit(rng);
    c.max_step_us = 200000u;
    auger_fw_t fw;
    REQUIRE(auger_fw_init(&fw, &c, cpp.blob.data(), cpp.blob.size()) == AUGER_FW_OK);
    // The firmware's composition of the core's parts: one weight, one timer for both bands.
    auger::ResidualSmoother flow, power;
    auger::BandTimer band;
    std::uint32_t alarms = 0;
    auger::BandState last = auger::BandState::kInBand;
    double flow_offset = 0.0, power_offset = 0.0;
    for (int k = 1; k <= 4000; ++k) {
      if (k % 250 == 1) {  // a new fault every 2.5 s or so: in band, out, far out
        flow_offset = 0.06 * (unit(rng) - 0.5);
        power_offset = 120.0 * (unit(rng) - 0.5);
      }
      const double pick = unit(rng);
      const std::uint32_t dt_us = pick < 0.05 ? 0u
                                  : pick < 0.10 ? 500000u  // clamped to max_step_us
                                  : pick < 0.30 ? 1u + static_cast<std::uint32_t>(150000.0 * unit(rng))
                                                : 10000u;
      // Predictions are checked elsewhere: the readings are the model plus the offset.
      auger::Query q;
      q.outer_diameter_m = 0.160;
      q.shaft_diameter_m = 0.070;
      q.pitch_m = 0.075;
      q.speed_rad_s = auger::rpm_to_rad_s(40.0);
      auger::set_hopper_level(q, 0.5);
      auger::Prediction p;
      REQUIRE(cpp.estimator.predict(q, auger::OutOfRange::kClamp, &p) == auger::Status::kOk);
      const double power_W = unit(rng) < 0.03 ? nan : p.power_W + power_offset;
      const double flow_kg_s = unit(rng) < 0.03 ? nan : p.flow_kg_s + flow_offset;
      const auger_fw_measurement_t m = {q.speed_rad_s, power_W, flow_kg_s, 0.5, 0.0};
      auger_fw_monitor_out_t out;
      auger_fw_monitor_step(&fw, &m, dt_us, &out);
      REQUIRE(out.predicted_power_W == p.power_W);

      const double dt_s = static_cast<double>(dt_us < c.max_step_us ? dt_us : c.max_step_us) / 1e6;
      const double w = auger::smoothing_weight(dt_s, c.residual_time_constant_s);
      power.step(power_W - out.predicted_power_W, w);
      flow.step(flow_kg_s - out.predicted_flow_kg_s, w);
      const auger::BandState now =
          band.step(auger::outside_band(flow.value, c.flow_band_kg_s) ||
                        auger::outside_band(power.value, c.power_band_W),
                    dt_s, c.alarm_delay_s);
      if (now == auger::BandState::kAlarm && last != auger::BandState::kAlarm) ++alarms;
      last = now;
      CAPTURE(k);
      REQUIRE(out.power_residual_smooth_W == power.value_or_zero());
      REQUIRE(out.flow_residual_smooth_kg_s == flow.value_or_zero());
      REQUIRE(out.out_of_band_s == band.out_s());
      REQUIRE(static_cast<int>(out.state) == static_cast<int>(now));
      REQUIRE(out.counters.alarms == alarms);
    }
    CHECK(alarms > 0u);
  }
}

#if AUGER_FW_HAVE_SUGGEST
TEST_CASE("the suggested speed equals auger::suggest_speed's") {
  std::mt19937 rng(test_seed() + 3u);
  std::uniform_real_distribution<double> D(150.0, 200.0), s(75.0, 100.0), frac(0.0, 1.3);
  for (const char* name : {"base", "effects", "inlet"}) {
    CAPTURE(name);
    Loaded cpp;
    load(name, &cpp);
    for (int trial = 0; trial < 12; ++trial) {
      const double Dv = D(rng), sv = s(rng);
      const auger_fw_config_t c = config(Dv * 1e-3, 0.065, sv * 1e-3, 0u);
      auger_fw_t fw;
      REQUIRE(auger_fw_init(&fw, &c, cpp.blob.data(), cpp.blob.size()) == AUGER_FW_OK);
      auger::Query q;
      q.outer_diameter_m = Dv * 1e-3;
      q.shaft_diameter_m = 0.065;
      q.pitch_m = sv * 1e-3;
      const double lo = cpp.estimator.min_speed_rad_s(), hi = cpp.estimator.max_speed_rad_s();
      auger::Prediction top;
      q.speed_rad_s = hi;
      REQUIRE(cpp.estimator.predict(q, auger::OutOfRange::kRefuse, &top) == auger::Status::kOk);
      const double required = frac(rng) * top.flow_kg_s;
      auger::SpeedSuggestion ref;
      const auger::Status want = auger::suggest_speed(cpp.estimator, q, required, lo, hi, &ref);
      auger_fw_suggestion_t got;
      const auger_fw_status_t st = auger_fw_suggest(&fw, required, lo, hi, &got);
      CAPTURE(required);
      REQUIRE(static_cast<int>(st) == static_cast<int>(want));
      CHECK(got.speed_rad_s == ref.speed_rad_s);
      CHECK(got.flow_kg_s == ref.flow_kg_s);
      CHECK(got.power_W == ref.power_W);
      CHECK(got.specific_energy_J_per_kg == ref.specific_energy_J_per_kg);
      CHECK(got.max_flow_kg_s == ref.max_flow_kg_s);
      CHECK(got.max_flow_speed_rad_s == ref.max_flow_speed_rad_s);
      if (st == AUGER_FW_OK) CHECK(got.flow_kg_s >= required * (1.0 - 1e-9));
    }
  }
}
#endif
