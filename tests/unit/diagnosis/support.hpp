#pragma once
// Shared pieces of the diagnosis tests: a synthetic model table and the hidden-effect scenarios.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "auger/diagnosis/diagnose.hpp"
#include "auger/diagnosis/generator.hpp"
#include "auger/estimator/table.hpp"

namespace auger::diagnosis::test {

// A one-screw table over speed with a DEM-like shape (fill falling and friction rising with
// speed), so that no effect is confounded with a plain proportionality: D 160, d 60, s 160 mm.
inline Table synthetic_table() {
  Table t;
  t.axes = {{"D_mm", "mm", {160.0}}, {"d_mm", "mm", {60.0}}, {"s_mm", "mm", {160.0}}, {"n_rpm", "rpm", {}}};
  t.channels = {{"Q_tph", "tph"}, {"P_kW", "kW"}};
  for (int n = 0; n <= 120; n += 10) {
    const double psi = 0.45 * (1.0 - 0.3 * n / 120.0);
    const double Q = 60.0 * 3.14159265358979 * 0.16 * 0.16 / 4.0 * 0.16 * n * psi * 1.05;
    const double P = (4.0 + 2.0 * n / 120.0) * Q * 4.0 / 367.0 + 0.05 * n / 120.0;
    t.axes[3].values.push_back(n);
    t.values.push_back(Q);
    t.values.push_back(P);
  }
  t.metadata = {{"L_m", "4.0"}, {"source", "test synthetic"}};
  return t;
}

// A short record: 8 runs of 5 min at 1 Hz spread over 3000 operating hours, one day apart.
inline GeneratorConfig test_config(std::uint64_t seed) {
  GeneratorConfig g;
  g.seed = seed;
  g.D_mm = 160.0;
  g.d_mm = 60.0;
  g.s_mm = 160.0;
  g.sessions = 8;
  g.session_s = 300.0;
  g.gap_s = 86400.0;
  g.rate_hz = 1.0;
  return g;
}

inline double record_end_s(const GeneratorConfig& g) {
  return static_cast<double>(g.sessions - 1) * (g.session_s + g.gap_s) + g.session_s;
}

inline Effect effect(const char* text) {
  Effect e;
  const std::string s(text);
  if (parse_effect(s.data(), s.size(), &e) != Status::kOk) throw std::invalid_argument(s);
  return e;
}

struct Scenario {
  std::string name;
  std::vector<std::string> expected;  // catalogue names that must be named
};

// The hidden effects of a scenario for one seed: parameters drawn from plant-like ranges.
inline std::vector<std::string> scenario_names() {
  return {"clean",        "fill_level",      "inlet_limit",  "flight_wear", "aeration",
          "hopper_shear", "material_change", "drive_losses", "scale_gain",  "scale_lag",
          "inlet_limit+hopper_shear", "fill_level+scale_lag", "smooth_knee", "curved_wear", "ramp_change"};
}

inline std::vector<std::string> expected_names(const std::string& scenario) {
  if (scenario == "clean") return {};
  if (scenario == "smooth_knee") return {"inlet_limit"};
  if (scenario == "curved_wear") return {"flight_wear"};
  if (scenario == "ramp_change") return {"material_change"};
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t plus = scenario.find('+', pos);
    out.push_back(scenario.substr(pos, plus == std::string::npos ? std::string::npos : plus - pos));
    if (plus == std::string::npos) break;
    pos = plus + 1;
  }
  return out;
}

inline GeneratorConfig scenario_config(const std::string& scenario, std::uint64_t seed) {
  GeneratorConfig g = test_config(seed);
  std::mt19937_64 rng(seed * 7919u + std::hash<std::string>{}(scenario));
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto sign = [&]() { return U(0.0, 1.0) < 0.5; };
  const double T_end = record_end_s(g);
  const double mean_P = 0.3, mean_Q = 5.0;  // rough levels of the synthetic table
  char buf[256];
  auto add = [&](const char* fmt, double a, double b = 0.0, double c = 0.0) {
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    g.effects.add(effect(buf));
  };
  for (const std::string& part : expected_names(scenario)) {
    if (scenario == "smooth_knee" || scenario == "curved_wear" || scenario == "ramp_change") break;
    if (part == "fill_level") add("fill_level f=%.6g", sign() ? U(1.1, 1.25) : U(0.8, 0.9));
    if (part == "inlet_limit") add("inlet_limit n_c_rpm=%.6g beta=%.6g", U(55.0, 85.0), U(0.2, 0.5));
    if (part == "flight_wear") add("flight_wear w_per_kh=%.6g h0=%.6g", U(0.03, 0.08), g.hours_start);
    if (part == "aeration") add("aeration a_per_rpm=%.6g", U(0.0015, 0.003));
    if (part == "hopper_shear") add("hopper_shear c_kW=%.6g", U(0.12, 0.25) * mean_P);
    if (part == "material_change") add("material_change t0_s=%.6g m=%.6g", U(0.2, 0.55) * T_end, sign() ? U(1.15, 1.3) : U(0.75, 0.85));
    if (part == "drive_losses") add("drive_losses eta=%.6g P0_kW=%.6g k_kW_per_rpm=0", U(0.8, 0.9), U(0.1, 0.2) * mean_P);
    if (part == "scale_gain") add("scale_gain g=%.6g b_tph=%.6g", sign() ? U(1.04, 1.08) : U(0.92, 0.96), U(-0.02, 0.02) * mean_Q);
    if (part == "scale_lag") add("scale_lag tau_s=%.6g T_s=%.6g", std::round(U(4.0, 10.0)), U(2.0, 6.0));
  }
  if (scenario == "smooth_knee") {
    std::snprintf(buf, sizeof buf, "smooth_knee n_c_rpm=%.6g beta=%.6g width_rpm=%.6g", U(55.0, 80.0), U(0.2, 0.5), U(6.0, 10.0));
    g.shapes.push_back(parse_shape(buf));
  } else if (scenario == "curved_wear") {
    const double e = U(1.5, 2.0), loss = U(0.1, 0.2);
    std::snprintf(buf, sizeof buf, "curved_wear w_per_kh=%.6g exponent=%.6g", loss / std::pow(3.5, e), e);
    g.shapes.push_back(parse_shape(buf));
  } else if (scenario == "ramp_change") {
    std::snprintf(buf, sizeof buf, "ramp_change t0_s=%.6g m=%.6g ramp_s=%.6g", U(0.2, 0.4) * T_end, U(1.2, 1.3), 0.2 * T_end);
    g.shapes.push_back(parse_shape(buf));
  }
  return g;
}

struct Outcome {
  bool correct = false;      // every hidden effect named and the cause one of them
  bool false_alarm = false;  // clean data: anything named
  std::size_t extra = 0;     // names beyond the hidden ones
  std::string named;         // "a,b"
  std::size_t params = 0, covered = 0;  // catalogue-form parameters and how many in their interval
  // A shape (smooth knee, curved wear, ramp) has no catalogue parameter, but its named effect
  // must sit where the shape does: the knee, the wear at the last hours fitted, the change's time and size.
  std::size_t shape_checks = 0, shape_located = 0;
  std::string shape_detail;
  Diagnosis diagnosis;
};

inline const NamedParam* named_param(const Diagnosis& d, const std::string& effect, const std::string& param) {
  for (const NamedEffect& e : d.effects)
    if (e.name == effect)
      for (const NamedParam& p : e.params)
        if (p.name == param) return &p;
  return nullptr;
}

// Whether the named effect sits where a shape does (Outcome::shape_checks), one check per
// quantity: inlet_limit's knee within the smooth knee's width (plus 5 rpm) of its centre; the flow
// lost to flight_wear at the last hours fitted within a third of the curved wear's loss there;
// material_change's time within the ramp (or the gap before its first run) and its factor within
// the ramp's range. The wear is judged at the fit part's last hours: beyond them a curve the fit
// took as a line is an extrapolation (the held-out score judges that).
inline void check_shape(const ShapedEffect& shape, const GeneratorConfig& g, const MeasuredRecord& rec, Outcome* o) {
  const Diagnosis& d = o->diagnosis;
  char buf[160];
  auto check = [&](bool ok, const char* what, double got, double lo, double hi) {
    ++o->shape_checks;
    o->shape_located += ok;
    std::snprintf(buf, sizeof buf, "%s%s %.4g in [%.4g, %.4g]", o->shape_detail.empty() ? "" : "; ", what, got, lo, hi);
    o->shape_detail += buf;
  };
  if (shape.kind == ShapeKind::kSmoothKnee) {
    const NamedParam* nc = named_param(d, "inlet_limit", "n_c_rpm");
    const double lo = shape.p[0] - shape.p[2] - 5.0, hi = shape.p[0] + shape.p[2] + 5.0;
    check(nc != nullptr && nc->value >= lo && nc->value <= hi, "knee rpm", nc ? nc->value : NAN, lo, hi);
  } else if (shape.kind == ShapeKind::kCurvedWear) {
    const double h = rec.hours[std::min(d.fit_samples, rec.size()) - 1];  // no sample is left out here
    const double truth = shape.p[0] * std::pow(std::max(h - shape.p[2], 0.0) / 1000.0, shape.p[1]);
    double loss = NAN;
    if (const Effect* e = d.fitted.find(EffectKind::kFlightWear)) {
      EffectSet one;
      one.add(*e);
      EffectInputs in;
      in.hours = h;
      double Q = 0.0, P = 0.0;
      if (apply_effects(one, BaseModel{nullptr, nullptr}, in, 1.0, 1.0, &Q, &P)) loss = 1.0 - Q;
    }
    check(std::fabs(loss - truth) <= truth / 3.0, "wear loss at the fit part's last hours", loss, truth * 2.0 / 3.0, truth * 4.0 / 3.0);
  } else if (shape.kind == ShapeKind::kRampChange) {
    const NamedParam* t0 = named_param(d, "material_change", "t0_s");
    const NamedParam* m = named_param(d, "material_change", "m");
    // A step time anywhere in the gap before the first run of the ramp is the same model.
    const double period = g.session_s + g.gap_s;
    const double lo = std::min(std::floor(shape.p[0] / period) * period + g.session_s, shape.p[0]);
    const double hi = shape.p[0] + shape.p[2];
    check(t0 != nullptr && t0->value >= lo && t0->value <= hi, "change time s", t0 ? t0->value : NAN, lo, hi);
    const double m_lo = 1.0 + 0.5 * (shape.p[1] - 1.0), m_hi = shape.p[1] + 0.05;
    check(m != nullptr && m->value >= m_lo && m->value <= m_hi, "change factor", m ? m->value : NAN, m_lo, m_hi);
  }
}

inline bool is_named(const Diagnosis& d, const std::string& name) {
  for (const NamedEffect& e : d.effects)
    if (e.name == name) return true;
  return false;
}

inline Outcome run_scenario(const std::string& scenario, std::uint64_t seed) {
  static const Table table = synthetic_table();
  const GeneratorConfig g = scenario_config(scenario, seed);
  const SpeedCurve curve = SpeedCurve::from_table(table, g.D_mm, g.d_mm, g.s_mm);
  const MeasuredRecord rec = generate_measured(curve, g);
  Outcome o;
  o.diagnosis = diagnose(table, rec, DiagnoseOptions());
  const Diagnosis& d = o.diagnosis;
  const std::vector<std::string> expected = expected_names(scenario);
  o.correct = true;
  bool cause_ok = expected.empty() ? d.cause == "none" : false;
  for (const std::string& e : expected) {
    o.correct = o.correct && is_named(d, e);
    cause_ok = cause_ok || d.cause == e;
  }
  o.correct = o.correct && cause_ok;
  for (const NamedEffect& e : d.effects) {
    o.named += (o.named.empty() ? "" : ",") + e.name;
    bool hidden = false;
    for (const std::string& x : expected) hidden = hidden || x == e.name;
    if (!hidden) ++o.extra;
  }
  o.false_alarm = expected.empty() && !d.effects.empty();
  for (const ShapedEffect& shape : g.shapes) check_shape(shape, g, rec, &o);
  // Parameter recovery for effects in the catalogue's form (not the shapes, whose "true" value
  // is not a catalogue parameter).
  for (std::size_t i = 0; i < g.effects.count; ++i) {
    const Effect& hidden = g.effects.items[i];
    const EffectSpec& spec = effect_spec(hidden.kind);
    for (const NamedEffect& e : d.effects) {
      if (e.name != spec.name) continue;
      for (const NamedParam& p : e.params) {
        for (std::size_t k = 0; k < spec.param_count; ++k) {
          if (p.name != spec.params[k]) continue;
          // material_change's t0 in a gap between runs: any value in the gap is the same model.
          ++o.params;
          if (hidden.params[k] >= p.lo && hidden.params[k] <= p.hi) ++o.covered;
        }
      }
    }
  }
  return o;
}

}  // namespace auger::diagnosis::test
