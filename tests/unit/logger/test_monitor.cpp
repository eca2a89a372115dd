// The live comparison against a table that is linear in speed (Q = 0.05 n t/h, P = 0.004 n kW),
// so that every expected value is worked out by hand: alignment by the transport delay,
// residuals, band events, torque times speed, the suggested speed, stale and unit checks.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "auger/estimator/table.hpp"
#include "auger/logger/plant/monitor.hpp"
#include "auger/units.hpp"
#include "logger_test_util.hpp"

using namespace auger;
using namespace auger::logger;

namespace {

const char* kDbc =
    "BO_ 256 Drive: 8 A\n"
    " SG_ Speed : 0|16@1+ (0.1,0) [0|6553.5] \"rpm\" B\n"
    " SG_ Power : 16|16@1+ (0.001,0) [0|65.535] \"kW\" B\n"
    " SG_ Torque : 32|16@1- (0.1,0) [-3276.8|3276.7] \"Nm\" B\n"
    " SG_ Volts : 48|16@1+ (0.1,0) [0|6553.5] \"V\" B\n"
    "BO_ 512 Scale: 4 A\n"
    " SG_ Flow : 7|16@0+ (0.001,0) [0|65.535] \"t/h\" B\n"
    "BO_ 513 Cmd: 2 A\n"
    " SG_ Speed : 0|16@1+ (0.1,0) [0|6553.5] \"rpm\" B\n";

struct Model {
  Table table = auger::logger::test::linear_table(0.05, 0.004);
  std::vector<std::uint8_t> blob = encode_augtab(table);
  TableView view;
  Estimator estimator;
  Model() {
    REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
    REQUIRE(estimator.open(&view) == Status::kOk);
  }
};

PlantConfig plant(double delay_s) {
  PlantConfig p;
  p.path = "test.toml";
  p.outer_diameter_m = 0.160;
  p.shaft_diameter_m = 0.060;
  p.pitch_m = 0.160;
  p.length_m = 4.0;
  p.required_flow_kg_s = tph_to_kg_s(3.0);
  p.min_speed_rad_s = rpm_to_rad_s(20);
  p.max_speed_rad_s = rpm_to_rad_s(120);
  p.speed = {"Drive", "Speed", 3};
  p.power = {"Drive", "Power", 4};
  p.flow = {"Scale", "Flow", 5};
  p.suggestion_signal = {"Cmd", "Speed", 6};
  p.flow_delay_s = delay_s;
  p.sample_period_s = 0.1;
  p.smoothing_s = 0.5;
  p.power_band_W = 200.0;
  p.flow_band_kg_s = tph_to_kg_s(0.3);
  p.band_hold_s = 3.0;
  return p;
}

double speed_at(double t) { return t < 10.0 ? 40.0 : 80.0; }

struct Run {
  std::vector<Sample> samples;
  std::vector<Event> events;
};

// 20 s of frames every 10 ms; the weighed flow is the table's flow at the speed of 2 s before;
// the drive reports the table's power plus 0.5 kW (or that power as torque).
Run simulate(Monitor& m, const DbcDatabase& db, bool torque, double stop_flow_at = 1e9) {
  Run r;
  const DbcMessage& drive = *db.find("Drive");
  const DbcMessage& scale = *db.find("Scale");
  auto put = [](const DbcMessage& msg, const char* name, double v, CanFrame* f) {
    const DbcSignal& s = msg.signals[static_cast<std::size_t>(msg.find_signal(name))];
    REQUIRE(insert_raw(s, physical_to_raw(s, v), f->data, f->len));
  };
  for (int k = 0; k <= 2000; ++k) {
    const double t = 100.0 + k * 0.01;
    const double n = speed_at(t - 100.0);
    CanFrame d;
    d.ts_s = t;
    d.id = 256;
    d.len = 8;
    put(drive, "Speed", n, &d);
    const double P_kW = 0.004 * n + 0.5;
    if (torque) {
      put(drive, "Torque", kW_to_W(P_kW) / rpm_to_rad_s(n), &d);
    } else {
      put(drive, "Power", P_kW, &d);
    }
    m.on_frame(d, &r.samples, &r.events);
    if (t - 100.0 < stop_flow_at) {
      CanFrame q;
      q.ts_s = t;
      q.id = 512;
      q.len = 4;
      put(scale, "Flow", 0.05 * speed_at(t - 100.0 - 2.0), &q);
      m.on_frame(q, &r.samples, &r.events);
    }
  }
  return r;
}

}  // namespace

TEST_CASE("flow residuals vanish when the transport delay is aligned, power shows its offset") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  Monitor m(plant(2.0), db, model.estimator);
  const Run r = simulate(m, db, false);
  REQUIRE(r.samples.size() > 190);
  CHECK(m.counters().unknown_ids == 0);
  int checked = 0;
  for (const Sample& s : r.samples) {
    const double t = s.t_s - 100.0;
    if (t < 2.2 || std::fabs(t - 12.0) < 0.25 || std::fabs(t - 10.0) < 0.25) continue;
    INFO("t = " << t);
    CHECK(s.n_rpm == doctest::Approx(speed_at(t)).epsilon(1e-6));
    CHECK(s.Q_pred_tph == doctest::Approx(0.05 * speed_at(t - 2.0)).epsilon(1e-9));
    CHECK(std::fabs(s.Q_resid_tph) < 0.0015);                 // signal resolution 0.001 t/h
    CHECK(s.P_pred_kW == doctest::Approx(0.004 * s.n_rpm).epsilon(1e-9));
    CHECK(s.P_resid_kW == doctest::Approx(0.5).epsilon(0.004));
    CHECK(s.n_suggested_rpm == doctest::Approx(60.0).epsilon(1e-6));
    ++checked;
  }
  CHECK(checked > 150);
  // The P offset (0.5 kW, band 0.2 kW) stays out of band: one event, after the hold time. The
  // smoothed residual starts from 0 at the first sample, 0.5 (1 - exp(-t/0.5)) kW, leaves the
  // band at 0.5 ln(0.5/0.3) = 0.255 s, so first outside it at the sample of 0.3 s; the event
  // comes the hold time (3 s) after that sample (residual_monitor.hpp).
  const double t_out = std::ceil(0.5 * std::log(0.5 / 0.3) / 0.1) * 0.1;
  int p_events = 0, q_events = 0;
  for (const Event& e : r.events) {
    if (e.kind == "P_out_of_band") {
      ++p_events;
      CHECK(e.t_s - r.samples.front().t_s == doctest::Approx(t_out + 3.0).epsilon(1e-9));
    }
    if (e.kind.rfind("Q_", 0) == 0) ++q_events;
  }
  CHECK(p_events == 1);
  CHECK(q_events == 0);
}

TEST_CASE("without the delay the flow residual shows the step for the delay's length") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(0.0);
  p.band_hold_s = 1.0;
  Monitor m(p, db, model.estimator);
  const Run r = simulate(m, db, false);
  int big = 0;
  for (const Sample& s : r.samples) {
    if (std::fabs(s.Q_resid_tph + 0.05 * 40.0) < 0.01) ++big;  // measured 2 t/h, predicted 4 t/h
  }
  CHECK(big >= 18);  // about 2 s of 0.1 s samples
  CHECK(big <= 21);
  bool q_event = false, back = false;
  for (const Event& e : r.events) {
    q_event = q_event || e.kind == "Q_out_of_band";
    back = back || e.kind == "Q_back_in_band";
  }
  CHECK(q_event);
  CHECK(back);
}

TEST_CASE("power from torque and speed, P = M omega") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(2.0);
  p.power = {};
  p.torque = {"Drive", "Torque", 4};
  Monitor m(p, db, model.estimator);
  const Run r = simulate(m, db, true);
  for (const Sample& s : r.samples) {
    const double t = s.t_s - 100.0;
    if (std::fabs(t - 10.0) < 0.25) continue;
    // Torque resolution 0.1 N m at 40 rpm is 0.42 W.
    CHECK(s.P_kW == doctest::Approx(0.004 * speed_at(t) + 0.5).epsilon(1e-3));
  }
}

TEST_CASE("the suggested speed: least energy for the required flow, or unreachable") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(2.0);
  Monitor m(p, db, model.estimator);
  // P/Q is the same at every speed; the lowest speed that gives 3 t/h is 3 / 0.05 = 60 rpm.
  REQUIRE(m.suggestion_status() == Status::kOk);
  CHECK(rad_s_to_rpm(m.suggestion().speed_rad_s) == doctest::Approx(60.0).epsilon(1e-6));
  CHECK(kg_s_to_tph(m.suggestion().flow_kg_s) == doctest::Approx(3.0).epsilon(1e-6));
  CanFrame f;
  REQUIRE(m.suggestion_frame(5.0, &f));
  CHECK(f.id == 513);
  CHECK(f.len == 2);
  CHECK((f.data[0] | (f.data[1] << 8)) == 600);  // 60.0 rpm at 0.1 rpm per bit

  p.required_flow_kg_s = tph_to_kg_s(20.0);  // 120 rpm gives 6 t/h at most
  Monitor u(p, db, model.estimator);
  CHECK(u.suggestion_status() == Status::kUnreachable);
  CHECK(kg_s_to_tph(u.suggestion().max_flow_kg_s) == doctest::Approx(6.0).epsilon(1e-6));
  const Run r = simulate(u, db, false);
  CHECK(std::isnan(r.samples.back().n_suggested_rpm));
}

TEST_CASE("a longer conveyor than the table's takes proportionally more power") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(2.0);
  p.length_m = 8.0;  // the table is for 4 m
  Monitor m(p, db, model.estimator);
  CHECK(m.length_factor() == doctest::Approx(2.0));
  double q = 0, pw = 0;
  REQUIRE(m.predict(rpm_to_rad_s(50), 0, 0, 0, &q, &pw));
  CHECK(W_to_kW(pw) == doctest::Approx(2.0 * 0.004 * 50).epsilon(1e-9));
  CHECK(kg_s_to_tph(q) == doctest::Approx(0.05 * 50).epsilon(1e-9));
}

TEST_CASE("a model with scale_lag delays and smooths the predicted flow in place of flow_delay_s") {
  auto run_with = [](const char* lag, Run* r) {
    Model model;
    model.table.metadata.emplace_back("effect", lag);
    model.blob = encode_augtab(model.table);
    REQUIRE(model.view.open(model.blob.data(), model.blob.size()) == Status::kOk);
    REQUIRE(model.estimator.open(&model.view) == Status::kOk);
    const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
    Monitor m(plant(0.0), db, model.estimator);  // the plant file names no delay
    *r = simulate(m, db, false);
  };
  Run pure, smooth;
  run_with("scale_lag tau_s=2 T_s=0", &pure);
  int checked = 0;
  for (const Sample& s : pure.samples) {
    const double t = s.t_s - 100.0;
    if (t < 2.2 || std::fabs(t - 12.0) < 0.25) continue;
    INFO("t = " << t);
    CHECK(s.Q_pred_tph == doctest::Approx(0.05 * speed_at(t - 2.0)).epsilon(1e-9));
    CHECK(std::fabs(s.Q_resid_tph) < 0.0015);
    ++checked;
  }
  CHECK(checked > 150);
  // First order over T = 1 s after the delay: 1 s after the delayed step (2 -> 4 t/h) the flow
  // has gone 1 - 1/e of the way (within the 0.1 s sampling).
  run_with("scale_lag tau_s=2 T_s=1", &smooth);
  const Sample* at13 = nullptr;
  for (const Sample& s : smooth.samples)
    if (std::fabs(s.t_s - 113.0) < 1e-6) at13 = &s;
  REQUIRE(at13 != nullptr);
  CHECK(at13->Q_pred_tph == doctest::Approx(4.0 - 2.0 * std::exp(-1.0)).epsilon(0.04));
  CHECK(smooth.samples.back().Q_pred_tph == doctest::Approx(4.0).epsilon(1e-3));
}

TEST_CASE("without a hopper level the model's feed_head takes the level as 1, as the diagnosis does") {
  Model model;
  model.table.metadata.emplace_back("effect", "feed_head h_q=0.2 h_p=0.5");
  model.blob = encode_augtab(model.table);
  REQUIRE(model.view.open(model.blob.data(), model.blob.size()) == Status::kOk);
  REQUIRE(model.estimator.open(&model.view) == Status::kOk);
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  Monitor m(plant(2.0), db, model.estimator);  // no level signal bound
  double q = 0, pw = 0;
  REQUIRE(m.predict(rpm_to_rad_s(50), std::nan(""), 0, 0, &q, &pw));
  CHECK(kg_s_to_tph(q) == doctest::Approx(0.05 * 50 * 1.2).epsilon(1e-9));
  CHECK(W_to_kW(pw) == doctest::Approx(0.004 * 50 * 1.5).epsilon(1e-9));
  REQUIRE(m.predict(rpm_to_rad_s(50), 0.5, 0, 0, &q, &pw));  // a measured level
  CHECK(kg_s_to_tph(q) == doctest::Approx(0.05 * 50 * 1.1).epsilon(1e-9));
  // The live samples of a plant without a level sensor predict the same.
  const Run r = simulate(m, db, false);
  CHECK(std::isnan(r.samples.back().hopper_level));
  CHECK(r.samples.back().Q_pred_tph == doctest::Approx(0.05 * 80 * 1.2).epsilon(1e-9));
}

TEST_CASE("a signal that stops is missing after stale_s, not held forever") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(2.0);
  p.stale_s = 1.0;
  Monitor m(p, db, model.estimator);
  const Run r = simulate(m, db, false, 15.0);
  CHECK(std::isfinite(r.samples.back().P_kW));
  CHECK(std::isnan(r.samples.back().Q_tph));
  CHECK(std::isnan(r.samples.back().Q_resid_tph));
}

TEST_CASE("plant signals that do not fit the DBC are errors naming the plant line") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  PlantConfig p = plant(2.0);
  p.power = {"Drive", "Volts", 4};
  CHECK_THROWS_WITH_AS(resolve_roles(p, db), "test.toml:4: signals.power: DBC signal Drive.Volts has unit 'V', expected 'kw', 'w', 'mw'", PlantError);
  p.power = {"Drive", "Nope", 4};
  CHECK_THROWS_WITH_AS(resolve_roles(p, db), doctest::Contains("test.toml:4: signals.power: message Drive of m.dbc has no signal 'Nope'"), PlantError);
  p.power = {"Engine", "Power", 4};
  CHECK_THROWS_WITH_AS(resolve_roles(p, db), doctest::Contains("message 'Engine' is not in m.dbc"), PlantError);
}

TEST_CASE("error frames become bus events with their classes") {
  BusWatcher w;
  CanFrame f;
  f.flags = kFrameError;
  f.len = 8;
  f.id = 0x40;  // CAN_ERR_BUSOFF
  Event e;
  REQUIRE(w.on_frame(f, &e));
  CHECK(e.kind == "bus_off");
  CHECK(w.bus_off());
  f.id = 0x100;  // CAN_ERR_RESTARTED
  REQUIRE(w.on_frame(f, &e));
  CHECK(e.kind == "restart");
  CHECK_FALSE(w.bus_off());
  f.flags = 0;
  CHECK_FALSE(w.on_frame(f, &e));
  CHECK(w.error_frames() == 2);
}

TEST_CASE("a frame stamped far in the future is left out and reported; a real gap is kept") {
  Model model;
  const DbcDatabase db = parse_dbc(kDbc, "m.dbc");
  const DbcMessage& drive = *db.find("Drive");
  const DbcSignal& speed = drive.signals[static_cast<std::size_t>(drive.find_signal("Speed"))];
  auto feed = [&](Monitor& m, Run& r, double t0, double t1) {
    for (double t = t0; t < t1 - 1e-9; t += 0.05) {
      CanFrame d;
      d.ts_s = t;
      d.id = 256;
      d.len = 8;
      REQUIRE(insert_raw(speed, physical_to_raw(speed, 50.0), d.data, d.len));
      m.on_frame(d, &r.samples, &r.events);
    }
  };
  Run base, odd, gap;
  {
    Monitor m(plant(0.0), db, model.estimator);
    feed(m, base, 100.0, 120.0);
  }
  {
    Monitor m(plant(0.0), db, model.estimator);
    feed(m, odd, 100.0, 110.0);
    CanFrame far;
    far.ts_s = 1e6;  // an unknown id with a wrong clock
    far.id = 0x7FF;
    far.len = 0;
    m.on_frame(far, &odd.samples, &odd.events);
    feed(m, odd, 110.0, 120.0);
    CHECK(m.counters().time_outliers == 1);
  }
  CHECK(odd.samples.size() == base.samples.size());
  bool reported = false;
  for (const Event& e : odd.events) reported = reported || e.kind == "time_outlier";
  CHECK(reported);
  {
    Monitor m(plant(0.0), db, model.estimator);
    feed(m, gap, 100.0, 110.0);
    feed(m, gap, 200.0, 210.0);
    CHECK(m.counters().time_outliers == 0);
    CHECK(gap.samples.size() >= base.samples.size() - 2);
    CHECK(gap.samples.back().t_s > 209.0);
  }
}
