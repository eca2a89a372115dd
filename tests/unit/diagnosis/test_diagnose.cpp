// The diagnosis end to end in the library: the paper's own loop (Section 4), the extended model
// predicting through the estimator exactly what the diagnosis fitted, the JSON contract.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/units.hpp"
#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

namespace {

Table basic_method(double psi, double c0) {
  TheoryParams p;
  p.method = TheoryMethod::kBasic;
  p.psi = psi;
  p.c0 = c0;
  std::vector<double> n;
  for (int k = 0; k <= 24; ++k) n.push_back(5.0 * k);
  return make_theory_table(p, {160.0}, {60.0}, {160.0}, n);
}

}  // namespace

TEST_CASE("the paper's loop: psi 0.25 / c0 4.0 against a plant that follows psi 0.9 / c0 5.5") {
  // Paper Section 4: the basic method with its typical coefficients underestimated the
  // experiment; the trough ran full; psi 0.9 and c0 5.5 fixed it. Eq. 1: Q is proportional to
  // psi, so the fill factor is 0.9 / 0.25 = 3.6; Eq. 2: P = c0 Q L / 367, so beyond the fill
  // the power needs 5.5 / 4.0 = 1.375 more.
  const Table corrected = basic_method(0.9, 5.5), uncorrected = basic_method(0.25, 4.0);
  GeneratorConfig g = test_config(11);
  const SpeedCurve plant = SpeedCurve::from_table(corrected, 160.0, 60.0, 160.0);
  const MeasuredRecord rec = generate_measured(plant, g);
  const Diagnosis d = diagnose(uncorrected, rec, DiagnoseOptions());
  MESSAGE(d.evidence);
  for (const NamedEffect& e : d.effects) MESSAGE(e.name << " " << e.params[0].name << "=" << e.params[0].value);
  CHECK(d.cause == "fill_level");
  REQUIRE(is_named(d, "fill_level"));
  double f = 0.0;
  for (const NamedEffect& e : d.effects) {
    if (e.name != "fill_level") continue;
    f = e.params[0].value;
    CHECK(e.params[0].lo <= 3.6);
    CHECK(e.params[0].hi >= 3.6);
  }
  CHECK(f == doctest::Approx(3.6).epsilon(0.01));
  // The power correction: the extended model's power over f times the uncorrected power.
  const SpeedCurve model = SpeedCurve::from_table(uncorrected, 160.0, 60.0, 160.0);
  const BaseModel base = model.base_model();
  for (double n : {40.0, 70.0, 100.0}) {
    double Qm = 0.0, Pm = 0.0, Q = 0.0, P = 0.0;
    model.predict(n, &Qm, &Pm);
    EffectInputs in;
    in.n_rpm = n;
    in.hopper_level = 0.6;
    in.hours = 2000.0;
    in.t_s = rec.t_s.back();
    REQUIRE(apply_effects(d.fitted, base, in, Qm, Pm, &Q, &P));
    CAPTURE(n);
    CHECK(P / (f * Pm) == doctest::Approx(5.5 / 4.0).epsilon(0.03));
    CHECK(Q / Qm == doctest::Approx(3.6).epsilon(0.01));
  }
  CHECK(d.holdout.P_after_kW < 0.1 * d.holdout.P_before_kW);
  CHECK(d.holdout.Q_after_tph < 0.1 * d.holdout.Q_before_tph);
}

TEST_CASE("the extended model predicts through the estimator what the diagnosis fitted") {
  const Table table = synthetic_table();
  const GeneratorConfig g = scenario_config("inlet_limit+hopper_shear", 3);
  const SpeedCurve curve = SpeedCurve::from_table(table, 160.0, 60.0, 160.0);
  const MeasuredRecord rec = generate_measured(curve, g);
  const Diagnosis d = diagnose(table, rec, DiagnoseOptions());
  REQUIRE(d.fitted.count >= 2);
  const Table ext = extended_model(table, d);
  const auto blob = encode_augtab(ext);
  TableView view;
  REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
  Estimator est;
  REQUIRE(est.open(&view) == Status::kOk);
  CHECK(est.effects().count == d.fitted.count);
  const FitData fd = make_fit_data(rec, curve, EffectSet(), 0, rec.size(), 1);
  std::vector<double> Q, P;
  predict_all(fd, d.fitted, &Q, &P);
  for (std::size_t i = 0; i < rec.size(); i += 97) {
    Query q;
    q.outer_diameter_m = 0.16;
    q.shaft_diameter_m = 0.06;
    q.pitch_m = 0.16;
    q.speed_rad_s = rpm_to_rad_s(rec.n_rpm[i]);
    q.hopper_level = rec.hopper_level[i];
    q.hours = rec.hours[i];
    q.time_s = rec.t_s[i];
    Prediction p;
    REQUIRE(est.predict(q, OutOfRange::kClamp, &p) == Status::kOk);
    CHECK(kg_s_to_tph(p.flow_kg_s) == doctest::Approx(Q[i]).epsilon(1e-9));
    CHECK(W_to_kW(p.power_W) == doctest::Approx(P[i]).epsilon(1e-9));
  }
  // A model that already carries effects: they stay, and the diagnosis of its own data says none.
  const Diagnosis again = diagnose(ext, rec, DiagnoseOptions());
  CHECK(again.cause == "none");
  CHECK(again.fitted.count == d.fitted.count);
}

TEST_CASE("the paper's loop with an hours column that moves a few hours: no wear from the absolute hours") {
  // Issue 14: with the hours at 1300 and moving by well under an hour over the record, a wear
  // judged from hour zero took 27 % off the flow and fill_level went to 4.95. Judged from how
  // the hours change within the record, the answer is the paper's (f = 3.6 with the drive's
  // correction), or an ambiguity that lists it, with the no-load run that separates them.
  const Table corrected = basic_method(0.9, 5.5), uncorrected = basic_method(0.25, 4.0);
  GeneratorConfig g = test_config(11);
  g.hours_start = 1300.0;
  g.hours_span = 0.6;
  const SpeedCurve plant = SpeedCurve::from_table(corrected, 160.0, 60.0, 160.0);
  const MeasuredRecord rec = generate_measured(plant, g);
  const Diagnosis d = diagnose(uncorrected, rec, DiagnoseOptions());
  MESSAGE(d.evidence);
  auto paper_answer = [](const std::vector<NamedEffect>& effects) {
    bool fill = false, drive = false;
    for (const NamedEffect& e : effects) {
      if (e.name == "fill_level") fill = std::fabs(e.params[0].value - 3.6) < 0.05 * 3.6;
      if (e.name == "drive_losses") drive = true;
      if (e.name == "flight_wear") return false;
    }
    return fill && drive;
  };
  bool found = paper_answer(d.effects);
  for (const NamedAlternative& a : d.alternatives) found = found || paper_answer(a.effects);
  CHECK(found);
  CHECK(d.cause == "fill_level");
  if (!d.alternatives.empty()) CHECK(d.separating_test.find("no-load") != std::string::npos);
}

TEST_CASE("JSON: the DESIGN.md keys, none with its sentence") {
  const Table table = synthetic_table();
  const SpeedCurve curve = SpeedCurve::from_table(table, 160.0, 60.0, 160.0);
  const MeasuredRecord rec = generate_measured(curve, scenario_config("clean", 5));
  Diagnosis d = diagnose(table, rec, DiagnoseOptions());
  d.extended_model = "x.augtab";
  const nlohmann::json j = nlohmann::json::parse(diagnosis_json(d));
  CHECK(j.at("cause") == "none");
  CHECK(j.at("effects").empty());
  CHECK(j.at("evidence").get<std::string>().find("within its noise") != std::string::npos);
  for (const char* k : {"Q_rmse_before_tph", "Q_rmse_after_tph", "P_rmse_before_kW", "P_rmse_after_kW"}) {
    CHECK(j.at("fit").contains(k));
    CHECK(j.at("holdout").contains(k));
  }
  CHECK(j.at("holdout").at("fraction") == 0.3);
  CHECK(j.at("extended_model") == "x.augtab");
  CHECK(j.at("alternatives").is_array());
  CHECK(j.at("separating_test").is_string());
  CHECK(j.at("excluded").contains("outliers"));
  // Clean data: the extended model equals the model, and the noise sets the rmse: weigher
  // 0.5 % and drift 0.5 % of a ~5 t/h flow.
  CHECK(d.holdout.Q_after_tph == d.holdout.Q_before_tph);
  CHECK(d.holdout.Q_before_tph < 0.02 * 6.0);
}

TEST_CASE("bad input is refused with the reason") {
  const Table table = synthetic_table();
  MeasuredRecord r;
  r.source = "r.csv";
  for (int i = 0; i < 100; ++i) r.push(i, 60, 0.3, 5.0, 0.0, 0.0);
  CHECK_THROWS_WITH_AS(diagnose(table, r, DiagnoseOptions()), doctest::Contains("no geometry"), MeasuredError);
  DiagnoseOptions o;
  o.D_mm = 300.0;
  o.d_mm = 60.0;
  o.s_mm = 160.0;
  CHECK_THROWS_WITH_AS(diagnose(table, r, o), doctest::Contains("D_mm = 300 is outside"), TableError);
}

TEST_CASE("standstill and outside-grid samples are left out and counted; too few left is refused") {
  const Table table = synthetic_table();  // 0..120 rpm
  const SpeedCurve curve = SpeedCurve::from_table(table, 160.0, 60.0, 160.0);
  const MeasuredRecord clean = generate_measured(curve, scenario_config("inlet_limit", 3));
  const Diagnosis plain = diagnose(table, clean, DiagnoseOptions());
  REQUIRE(plain.cause == "inlet_limit");
  CHECK(plain.excluded.standstill == 0);
  CHECK(plain.excluded.outside_grid == 0);
  // Every fifth sample at standstill (speed, power and flow zero), a few at 500 rpm.
  MeasuredRecord odd = clean;
  std::size_t stopped = 0, fast = 0;
  for (std::size_t i = 0; i < odd.size(); ++i) {
    if (i % 5 == 0) {
      odd.n_rpm[i] = odd.P_kW[i] = odd.Q_tph[i] = 0.0;
      ++stopped;
    } else if (i % 97 == 1) {
      odd.n_rpm[i] = 500.0;
      ++fast;
    }
  }
  const Diagnosis d = diagnose(table, odd, DiagnoseOptions());
  CHECK(d.cause == "inlet_limit");
  CHECK(d.excluded.standstill == stopped);
  CHECK(d.excluded.outside_grid == fast);
  const nlohmann::json j = nlohmann::json::parse(diagnosis_json(d));
  CHECK(j.at("excluded").at("standstill") == stopped);
  CHECK(j.at("excluded").at("outside_grid") == fast);
  // Nothing at speed: refused, saying why.
  MeasuredRecord still = clean;
  for (std::size_t i = 0; i < still.size(); ++i) still.n_rpm[i] = still.P_kW[i] = still.Q_tph[i] = 0.0;
  CHECK_THROWS_WITH_AS(diagnose(table, still, DiagnoseOptions()), doctest::Contains("at standstill"), MeasuredError);
}
