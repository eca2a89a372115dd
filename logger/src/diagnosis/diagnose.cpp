// The diagnosis (diagnose.hpp): the usable samples, the fit and selection on the first part in
// time, the named cause with its sentence of evidence and the test that separates alternatives,
// the gain on the held-out tail, the extended model and the JSON; a theory as the model.
#include "auger/diagnosis/diagnose.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "auger/diagnosis/effect_descriptor.hpp"
#include "auger/estimator/effect_text.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/number_text.hpp"

namespace auger::diagnosis {
namespace {

EffectSet without(const EffectSet& set, EffectKind kind) {
  EffectSet out;
  for (std::size_t i = 0; i < set.count; ++i)
    if (set.items[i].kind != kind) out.add(set.items[i]);
  return out;
}

double rmse(const std::vector<double>& a, const std::vector<double>& b, std::size_t lo, std::size_t hi) {
  double s = 0.0;
  for (std::size_t i = lo; i < hi; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return hi > lo ? std::sqrt(s / static_cast<double>(hi - lo)) : 0.0;
}

NamedEffect named_effect(const FitResult& fit, const Term& t, const FitData& fd, const std::vector<std::uint8_t>& active) {
  NamedEffect ne;
  const EffectSpec& spec = effect_spec(t.kind);
  ne.name = spec.name;
  for (const ParamEstimate& p : fit.params)
    if (p.kind == t.kind) ne.params.push_back({spec.params[p.index], p.value, p.lo, p.hi});
  const Effect* e = fit.effects.find(t.kind);
  ne.evidence = effect_descriptor(t.kind).evidence(*e, fd);
  ne.effect_size = effect_size(fd, fit.effects, without(fit.effects, t.kind), active);
  return ne;
}

std::string describe(const std::vector<NamedEffect>& effects) {
  std::string s;
  for (const NamedEffect& e : effects) {
    if (!s.empty()) s += " + ";
    s += e.name;
    std::string ps;
    for (const NamedParam& p : e.params) ps += (ps.empty() ? "" : ", ") + p.name + format_text(" %.3g", p.value);
    if (!ps.empty()) s += " (" + ps + ")";
  }
  return s.empty() ? "none" : s;
}

bool has(const std::vector<std::string>& v, const char* name) {
  return std::find(v.begin(), v.end(), name) != v.end();
}

}  // namespace

std::string separating_test(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> only;  // the effects one of the two has and the other lacks
  for (const std::string& x : a)
    if (!has(b, x.c_str())) only.push_back(x);
  for (const std::string& x : b)
    if (!has(a, x.c_str())) only.push_back(x);
  if (only.empty()) return "";
  // The lowest-ranked of the tests (the rows' own) that apply to the effects in `only`.
  bool in[static_cast<std::size_t>(EffectKind::kCount)] = {};
  for (const std::string& x : only) {
    EffectKind kind;
    if (effect_kind_from_name(x.data(), x.size(), &kind)) in[static_cast<std::size_t>(kind)] = true;
  }
  auto holds = [&](EffectKind kind) { return kind < EffectKind::kCount && in[static_cast<std::size_t>(kind)]; };
  const SeparatingTest* best = nullptr;
  for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
    if (!in[k]) continue;
    for (const SeparatingTest& t : effect_descriptor(static_cast<EffectKind>(k)).separating) {
      if (t.text == nullptr) break;
      if (t.with != EffectKind::kCount && !holds(t.with)) continue;
      if (holds(t.unless)) continue;
      if (best == nullptr || t.rank < best->rank) best = &t;
    }
  }
  if (best != nullptr) return best->text;
  return "runs at the speeds and levels where the alternatives' predictions differ most.";
}

void resolve_geometry(const MeasuredRecord& r, const DiagnoseOptions& o, double* D, double* dd, double* s) {
  if (o.D_mm > 0.0) {
    *D = o.D_mm;
    *dd = o.d_mm;
    *s = o.s_mm;
  } else if (r.has_geometry) {
    *D = r.D_mm;
    *dd = r.d_mm;
    *s = r.s_mm;
  } else {
    throw MeasuredError(r.source + ": no geometry (D_mm,d_mm,s_mm columns, the plant table, or --geometry D,d,s)");
  }
}

MeasuredRecord usable_samples(const MeasuredRecord& rec, const SpeedCurve& curve, Excluded* ex) {
  MeasuredRecord out = rec;
  out.t_s.clear();
  out.n_rpm.clear();
  out.P_kW.clear();
  out.Q_tph.clear();
  out.hopper_level.clear();
  out.hours.clear();
  const double lo = curve.min_rpm() - 1e-9 * std::fabs(curve.min_rpm());
  const double hi = curve.max_rpm() + 1e-9 * std::fabs(curve.max_rpm());
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const double n = rec.n_rpm[i];
    if (std::fabs(n) < kStandstill_rpm) {
      ++ex->standstill;
    } else if (!(n >= lo && n <= hi)) {
      ++ex->outside_grid;
    } else {
      out.push(rec.t_s[i], n, rec.P_kW[i], rec.Q_tph[i], rec.hopper_level[i], rec.hours[i]);
    }
  }
  // Isolated spikes of the measured-over-model ratios, within runs.
  const std::size_t n = out.size();
  if (n < 20) return out;
  std::vector<double> rq(n), rp(n), dts;
  for (std::size_t i = 0; i < n; ++i) {
    double Q = 0.0, P = 0.0;
    curve.predict(out.n_rpm[i], &Q, &P);
    rq[i] = Q > 0.0 ? out.Q_tph[i] / Q : 0.0;
    rp[i] = P > 0.0 ? out.P_kW[i] / P : 0.0;
    if (i > 0) dts.push_back(out.t_s[i] - out.t_s[i - 1]);
  }
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
  const double dt = dts[dts.size() / 2];
  std::vector<std::size_t> run(n, 0);
  for (std::size_t i = 1; i < n; ++i) run[i] = run[i - 1] + (out.t_s[i] - out.t_s[i - 1] > 5.0 * dt ? 1 : 0);
  // A spike differs from both its neighbours in the same run, in the same direction, by more
  // than 8 robust standard deviations of the sample-to-sample change; the edge of a lag or of a
  // step differs from one neighbour only.
  auto spikes = [&](const std::vector<double>& r) {
    std::vector<double> diffs;
    for (std::size_t i = 1; i < n; ++i)
      if (run[i] == run[i - 1]) diffs.push_back(std::fabs(r[i] - r[i - 1]));
    std::vector<std::uint8_t> flag(n, 0);
    if (diffs.size() < 10) return flag;
    std::nth_element(diffs.begin(), diffs.begin() + static_cast<std::ptrdiff_t>(diffs.size() / 2), diffs.end());
    const double sigma = 1.4826 * diffs[diffs.size() / 2] / std::sqrt(2.0);
    if (!(sigma > 0.0)) return flag;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (run[i - 1] != run[i] || run[i + 1] != run[i]) continue;
      const double a = r[i] - r[i - 1], b = r[i] - r[i + 1];
      flag[i] = (a > 0.0) == (b > 0.0) && std::fabs(a) > 8.0 * sigma && std::fabs(b) > 8.0 * sigma;
    }
    return flag;
  };
  const std::vector<std::uint8_t> fq = spikes(rq), fp = spikes(rp);
  MeasuredRecord kept = out;
  kept.t_s.clear();
  kept.n_rpm.clear();
  kept.P_kW.clear();
  kept.Q_tph.clear();
  kept.hopper_level.clear();
  kept.hours.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (fq[i] || fp[i]) {
      ++ex->outliers;
      continue;
    }
    kept.push(out.t_s[i], out.n_rpm[i], out.P_kW[i], out.Q_tph[i], out.hopper_level[i], out.hours[i]);
  }
  return kept;
}

Diagnosis diagnose(const Table& model, const MeasuredRecord& all, const DiagnoseOptions& o) {
  double D = 0.0, dd = 0.0, s = 0.0;
  resolve_geometry(all, o, &D, &dd, &s);
  const SpeedCurve curve = SpeedCurve::from_table(model, D, dd, s);
  // Standstill and speeds beyond the model's grid are no evidence about the model: left out,
  // counted, and the run refused when too few remain.
  Excluded excluded;
  const MeasuredRecord rec = usable_samples(all, curve, &excluded);
  if (rec.size() < 50) {
    throw MeasuredError(all.source + ": " + std::to_string(rec.size()) + " of " + std::to_string(all.size()) +
                        " samples usable (" + std::to_string(excluded.standstill) + " at standstill, " +
                        std::to_string(excluded.outside_grid) + " outside the model's speeds " +
                        format_text("%g..%g rpm", curve.min_rpm(), curve.max_rpm()) +
                        "); the diagnosis needs at least 50");
  }
  EffectSet fixed;
  for (const auto& kv : model.metadata) {
    if (kv.first != "effect") continue;
    Effect e;
    if (parse_effect(kv.second.data(), kv.second.size(), &e) != Status::kOk || fixed.add(e) != Status::kOk)
      throw TableError("model table: effect line '" + kv.second + "' cannot be read");
  }
  const std::size_t N = rec.size();
  if (N < 50) throw MeasuredError(rec.source + ": " + std::to_string(N) + " samples; the diagnosis needs at least 50");
  if (!(o.holdout_fraction > 0.0 && o.holdout_fraction < 0.9))
    throw std::invalid_argument("holdout fraction must lie in (0, 0.9)");
  const double t_split = rec.t_s.front() + (1.0 - o.holdout_fraction) * (rec.t_s.back() - rec.t_s.front());
  const auto n_fit = static_cast<std::size_t>(std::lower_bound(rec.t_s.begin(), rec.t_s.end(), t_split) - rec.t_s.begin());
  if (n_fit < 40 || N - n_fit < 10)
    throw MeasuredError(rec.source + ": too few samples before or after the hold-out split at t = " +
                        std::to_string(t_split) + " s");
  Diagnosis out;
  out.excluded = excluded;
  out.holdout_fraction = o.holdout_fraction;
  out.stride = std::max<std::size_t>(1, (n_fit + o.max_fit_samples - 1) / std::max<std::size_t>(o.max_fit_samples, 1));
  const FitData fd = make_fit_data(rec, curve, fixed, 0, n_fit, out.stride);
  const std::vector<std::uint8_t> active(fd.size(), 1);
  out.selection = select_effects(fd, active, o.selection);
  FitResult& best = out.selection.best;
  compute_intervals(fd, active, &best);
  out.fitted = best.effects;
  out.fit_samples = n_fit;
  out.holdout_samples = N - n_fit;

  // Gains at full resolution: the fit part and the hold-out.
  const FitData full = make_fit_data(rec, curve, fixed, 0, N, 1);
  std::vector<double> Qb, Pb, Qa, Pa;
  predict_all(full, fixed, &Qb, &Pb);
  predict_all(full, best.effects, &Qa, &Pa);
  out.fit = {rmse(Qb, full.Q_y, 0, n_fit), rmse(Qa, full.Q_y, 0, n_fit), rmse(Pb, full.P_y, 0, n_fit),
             rmse(Pa, full.P_y, 0, n_fit)};
  out.holdout = {rmse(Qb, full.Q_y, n_fit, N), rmse(Qa, full.Q_y, n_fit, N), rmse(Pb, full.P_y, n_fit, N),
                 rmse(Pa, full.P_y, n_fit, N)};

  double largest = -1.0;
  for (const Term& t : best.candidate.terms) {
    NamedEffect ne = named_effect(best, t, fd, active);
    // The main cause is the first one chosen: the effect that alone explains the most.
    if (largest < 0.0) {
      largest = ne.effect_size;
      out.cause = ne.name;
      out.evidence = ne.evidence;
    }
    out.effects.push_back(ne);
  }
  out.score = out.selection.cv_best_penalised;
  std::vector<std::string> chosen_names;
  for (const NamedEffect& e : out.effects) chosen_names.push_back(e.name);
  for (const Alternative& a : out.selection.alternatives) {
    NamedAlternative na;
    na.score = a.cv_score;
    na.implausibility = a.implausibility;
    for (const Term& t : a.fit.candidate.terms) {
      NamedEffect ne = named_effect(a.fit, t, fd, active);
      for (NamedParam& p : ne.params) p.lo = p.hi = p.value;
      na.effects.push_back(ne);
    }
    out.alternatives.push_back(na);
  }
  if (!out.alternatives.empty() && !out.effects.empty()) {
    std::vector<std::string> alt_names;
    for (const NamedEffect& e : out.alternatives.front().effects) alt_names.push_back(e.name);
    out.separating_test = separating_test(chosen_names, alt_names);
    std::string others;
    for (const NamedAlternative& a : out.alternatives) others += (others.empty() ? "" : "; ") + describe(a.effects);
    out.evidence += " Another explanation fits the record as well, within the selection's noise (" +
                    format_fixed(out.selection.noise, 3) + " in the held-out score): " + others +
                    "; named: " + describe(out.effects) +
                    (out.selection.chosen_by_plausibility
                         ? ", because the other's parameters lie outside what a plant can have (wear per 1000 h, "
                           "drive efficiency, fill factor)."
                         : ", the better scored of those whose parameters a plant can have.") +
                    " To tell them apart: " + out.separating_test;
  }
  if (out.effects.empty()) {
    out.cause = "none";
    out.evidence = format_text(
        "The model explains the record within its noise (flow off by %.2f %% rms, power "
        "by %.2f %% rms): no effect of the catalogue lowers the error on held-out "
        "blocks by more than its parameters cost.",
        100.0 * std::sqrt(best.mse_Q), 100.0 * std::sqrt(best.mse_P));
  }
  return out;
}

Table extended_model(const Table& model, const Diagnosis& dg) {
  Table t = model;
  t.metadata.erase(std::remove_if(t.metadata.begin(), t.metadata.end(),
                                  [](const auto& kv) { return kv.first == "effect"; }),
                   t.metadata.end());
  for (std::size_t i = 0; i < dg.fitted.count; ++i) {
    char line[256];
    if (!format_effect(dg.fitted.items[i], line, sizeof line))
      throw TableError("effect line too long for the extended model");
    t.metadata.emplace_back("effect", line);
  }
  t.set_meta("diagnosis_cause", dg.cause);
  return t;
}

std::string diagnosis_json(const Diagnosis& dg) {
  nlohmann::ordered_json j;
  j["cause"] = dg.cause;
  j["evidence"] = dg.evidence;
  j["effects"] = nlohmann::ordered_json::array();
  for (const NamedEffect& e : dg.effects) {
    nlohmann::ordered_json je;
    je["name"] = e.name;
    je["params"] = nlohmann::ordered_json::object();
    je["ci95"] = nlohmann::ordered_json::object();
    for (const NamedParam& p : e.params) {
      je["params"][p.name] = p.value;
      je["ci95"][p.name] = {p.lo, p.hi};
    }
    je["evidence"] = e.evidence;
    j["effects"].push_back(je);
  }
  j["fit"] = {{"Q_rmse_before_tph", dg.fit.Q_before_tph},
              {"Q_rmse_after_tph", dg.fit.Q_after_tph},
              {"P_rmse_before_kW", dg.fit.P_before_kW},
              {"P_rmse_after_kW", dg.fit.P_after_kW}};
  j["holdout"] = {{"fraction", dg.holdout_fraction},
                  {"Q_rmse_before_tph", dg.holdout.Q_before_tph},
                  {"Q_rmse_after_tph", dg.holdout.Q_after_tph},
                  {"P_rmse_before_kW", dg.holdout.P_before_kW},
                  {"P_rmse_after_kW", dg.holdout.P_after_kW}};
  j["alternatives"] = nlohmann::ordered_json::array();
  for (const NamedAlternative& a : dg.alternatives) {
    nlohmann::ordered_json ja;
    ja["effects"] = nlohmann::ordered_json::array();
    for (const NamedEffect& e : a.effects) {
      nlohmann::ordered_json je;
      je["name"] = e.name;
      je["params"] = nlohmann::ordered_json::object();
      for (const NamedParam& p : e.params) je["params"][p.name] = p.value;
      ja["effects"].push_back(je);
    }
    ja["score"] = a.score;
    ja["implausibility"] = a.implausibility;
    j["alternatives"].push_back(ja);
  }
  j["separating_test"] = dg.separating_test;
  j["excluded"] = {{"standstill", dg.excluded.standstill},
                   {"outside_grid", dg.excluded.outside_grid},
                   {"outliers", dg.excluded.outliers}};
  j["extended_model"] = dg.extended_model;
  return j.dump(2) + "\n";
}

Table make_theory_model(const TheoryParams& params, double D_mm, double d_mm, double s_mm, double n_max_rpm,
                        std::size_t steps) {
  if (!(n_max_rpm > 0.0) || steps < 2) throw std::invalid_argument("theory model: n_max_rpm must be positive");
  std::vector<double> n;
  for (std::size_t k = 0; k <= steps; ++k) n.push_back(n_max_rpm * static_cast<double>(k) / static_cast<double>(steps));
  return make_theory_table(params, {D_mm}, {d_mm}, {s_mm}, n);
}

}  // namespace auger::diagnosis
