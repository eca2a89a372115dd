#include "auger/diagnosis/diagnose.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace auger::diagnosis {
namespace {

EffectSet without(const EffectSet& set, EffectKind kind) {
  EffectSet out;
  for (std::size_t i = 0; i < set.count; ++i)
    if (set.items[i].kind != kind) out.add(set.items[i]);
  return out;
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0, double e = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, a, b, c, e);
  return buf;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// One sentence per cause, in the terms of the plant, from the fitted parameters.
std::string evidence_for(const Effect& e, const FitData& d) {
  const double* p = e.params;
  const double n_max = max_of(d.n_rpm);
  switch (e.kind) {
    case EffectKind::kFillLevel:
      return fmt("Flow and power are both %.2f times the model's at every speed: the trough runs ",
                 p[0]) +
             (p[0] >= 1.0 ? "fuller" : "emptier") + " than the model assumed.";
    case EffectKind::kInletLimit:
      return fmt("Above %.0f rpm the weighed flow gains only %.0f %% of what the model adds with "
                 "speed, while below it flow and model agree: the inlet cannot feed the screw faster.",
                 p[0], 100.0 * p[1]);
    case EffectKind::kFlightWear: {
      const double h_lo = min_of(d.hours), h_hi = max_of(d.hours);
      return fmt("The flow falls short of the model by %.1f %% more for every 1000 operating hours "
                 "(%.1f %% at %.0f h, ",
                 100.0 * p[0], 100.0 * p[0] * h_lo / 1000.0, h_lo) +
             fmt("%.1f %% at %.0f h) while the power does not follow: worn flights let material leak back.",
                 100.0 * p[0] * h_hi / 1000.0, h_hi);
    }
    case EffectKind::kAeration:
      return fmt("Flow and power fall behind the model more the faster the screw turns, by %.1f %% "
                 "at %.0f rpm: the powder aerates and loses bulk density.",
                 100.0 * p[0] * n_max, n_max);
    case EffectKind::kHopperShear:
      return fmt("The power is %.3g kW higher with a full hopper than with an empty one while the "
                 "flow does not change: the shear layer under the hopper takes power.",
                 p[0]);
    case EffectKind::kMaterialChange:
      return fmt("From t = %.0f s (%.2f h into the record) the power is %+.1f %% off the model, "
                 "before that it agrees: the material changed.",
                 p[0], (p[0] - d.t_s.front()) / 3600.0, 100.0 * (p[1] - 1.0));
    case EffectKind::kDriveLosses: {
      double Qm = 0.0, Pm = 0.0;
      d.curve->predict(n_max, &Qm, &Pm);
      const double extra = Pm / p[0] + p[1] + p[2] * n_max - Pm;
      return fmt("The drive draws %.3g kW more than the model at %.0f rpm (efficiency %.2f, "
                 "%.3g kW at no load) while the flow agrees: motor, gearbox, bearings and seals "
                 "take power the material never sees.",
                 extra, n_max, p[0], p[1] + p[2] * n_max);
    }
    case EffectKind::kScaleGain:
      return fmt("The weighed flow is %.3f times the model's %+.3g t/h at every speed while the "
                 "power agrees: the weighing unit is mis-calibrated.",
                 p[0], p[1]);
    case EffectKind::kScaleLag:
      return fmt("After each speed step the weighed flow follows %.1f s late and settles over "
                 "%.1f s while the power follows at once: transport time and the scale's filter.",
                 p[0], p[1]);
    case EffectKind::kCount: break;
  }
  return "";
}

double rmse(const std::vector<double>& a, const std::vector<double>& b, std::size_t lo, std::size_t hi) {
  double s = 0.0;
  for (std::size_t i = lo; i < hi; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return hi > lo ? std::sqrt(s / static_cast<double>(hi - lo)) : 0.0;
}

}  // namespace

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
  return out;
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
                        fmt("%g..%g rpm", curve.min_rpm(), curve.max_rpm()) +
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
    NamedEffect ne;
    const EffectSpec& spec = effect_spec(t.kind);
    ne.name = spec.name;
    for (const ParamEstimate& p : best.params)
      if (p.kind == t.kind) ne.params.push_back({spec.params[p.index], p.value, p.lo, p.hi});
    const Effect* e = best.effects.find(t.kind);
    ne.evidence = evidence_for(*e, fd);
    ne.effect_size = effect_size(fd, best.effects, without(best.effects, t.kind), active);
    // The main cause is the first one chosen: the effect that alone explains the most.
    if (largest < 0.0) {
      largest = ne.effect_size;
      out.cause = ne.name;
      out.evidence = ne.evidence;
    }
    out.effects.push_back(ne);
  }
  if (out.effects.empty()) {
    out.cause = "none";
    out.evidence = fmt("The model explains the record within its noise (flow off by %.2f %% rms, power "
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
  j["excluded"] = {{"standstill", dg.excluded.standstill}, {"outside_grid", dg.excluded.outside_grid}};
  j["extended_model"] = dg.extended_model;
  return j.dump(2) + "\n";
}

}  // namespace auger::diagnosis

#include "auger/estimator/theory_table.hpp"

namespace auger::diagnosis {

Table make_theory_model(const TheoryParams& params, double D_mm, double d_mm, double s_mm, double n_max_rpm,
                        std::size_t steps) {
  if (!(n_max_rpm > 0.0) || steps < 2) throw std::invalid_argument("theory model: n_max_rpm must be positive");
  std::vector<double> n;
  for (std::size_t k = 0; k <= steps; ++k) n.push_back(n_max_rpm * static_cast<double>(k) / static_cast<double>(steps));
  return make_theory_table(params, {D_mm}, {d_mm}, {s_mm}, n);
}

}  // namespace auger::diagnosis
