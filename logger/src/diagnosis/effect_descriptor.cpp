// The diagnosis's table of effects (effect_descriptor.hpp): for each catalogue effect, its
// boxes, start values and variants, the records that can show it, its plausible ranges, its
// sentence of evidence, its separating tests and the suite's draws of its parameters; the
// functions of each effect first, then one row per EffectKind.
#include "auger/diagnosis/effect_descriptor.hpp"

#include <algorithm>
#include <cmath>

#include "auger/diagnosis/bench_suite.hpp"
#include "auger/number_text.hpp"

namespace auger::diagnosis {
namespace {

constexpr EffectKind kNone = EffectKind::kCount;

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double mean_P_of(const FitData& d) { return std::max(d.mean_P_kW, 1e-9); }
double mean_Q_of(const FitData& d) { return std::max(d.mean_Q_tph, 1e-9); }
double n_max_of(const FitData& d) { return std::max(*std::max_element(d.n_rpm.begin(), d.n_rpm.end()), 1e-6); }

// The measured over the model's flow and power in four speed bands (quartiles of the speed):
// the smallest and largest band ratio of each channel, straight from the data.
void band_ratios(const FitData& d, double* q_lo, double* q_hi, double* p_lo, double* p_hi) {
  std::vector<double> n = d.n_rpm;
  std::sort(n.begin(), n.end());
  double edges[5];
  for (int k = 0; k <= 4; ++k) edges[k] = n[std::min(n.size() - 1, static_cast<std::size_t>(k * (n.size() - 1) / 4))];
  *q_lo = *p_lo = 1e300;
  *q_hi = *p_hi = -1e300;
  for (int b = 0; b < 4; ++b) {
    double qy = 0.0, qm = 0.0, py = 0.0, pm = 0.0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const bool in = d.n_rpm[i] >= edges[b] && (b == 3 ? d.n_rpm[i] <= edges[4] : d.n_rpm[i] < edges[b + 1]);
      if (!in) continue;
      qy += d.Q_y[i];
      qm += d.Q_m[i];
      py += d.P_y[i];
      pm += d.P_m[i];
    }
    if (qm <= 0.0 || pm <= 0.0) continue;
    *q_lo = std::min(*q_lo, qy / qm);
    *q_hi = std::max(*q_hi, qy / qm);
    *p_lo = std::min(*p_lo, py / pm);
    *p_hi = std::max(*p_hi, py / pm);
  }
  if (*q_lo > *q_hi) *q_lo = *q_hi = *p_lo = *p_hi = 1.0;
}

std::string measured_ratios(const FitData& d) {
  double ql, qh, pl, ph;
  band_ratios(d, &ql, &qh, &pl, &ph);
  return format_text(" (measured over model by speed band: flow %.2f-%.2f, power %.2f-%.2f)", ql, qh, pl, ph);
}

// A test of a rank; ranks order the tests across the table, the lowest that applies is proposed.
constexpr SeparatingTest separating(int rank, const char* text, EffectKind with = kNone, EffectKind unless = kNone) {
  return {rank, with, unless, text};
}

// The separating tests' texts that several rows share (one rank, one text).
constexpr const char* kNoLoadAgainstFill =
    "a no-load run (the screw empty) at two speeds: drive losses draw power with no material in the "
    "trough, a fuller trough or a feed head does not.";
constexpr const char* kFillTheHopper =
    "a run at one speed while the hopper is filled from low to full: the hopper's effects grow with its "
    "level, the others do not.";
constexpr const char* kTopSpeedSettled =
    "runs at the top speed with the hopper kept full and the powder settled: aeration lowers flow and "
    "power together, a feed limit the flow more than the power.";

// --- fill_level -----------------------------------------------------------------------------

void fill_level_bounds(const FitData&, const RecordRanges&, std::size_t, ParamBox* b) {
  b->lo = 0.02;
  b->hi = 50.0;
}

// A model's fill can be off by a factor (the paper's psi 0.25 against a full trough), not more.
bool fill_level_plausible(const FitData&, std::size_t, double* lo, double* hi) {
  *lo = 0.25;
  *hi = 4.0;
  return true;
}

std::string fill_level_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  return format_text("The fitted fill factor %.2f scales flow and power alike", p[0]) + measured_ratios(d) +
         ": the trough runs " + (p[0] >= 1.0 ? "fuller" : "emptier") + " than the model assumed.";
}

const char* fill_level_draw(SuiteDraw& s, bool) {
  s.add("fill_level f=%.6g", 1.0 + s.sign() * s.uniform(0.1, 0.25));
  return "";
}

// --- inlet_limit ----------------------------------------------------------------------------

void inlet_limit_bounds(const FitData&, const RecordRanges& r, std::size_t i, ParamBox* b) {
  if (i == 0) {
    b->lo = r.n_min;
    b->hi = r.n_max;
    b->typical = r.n_max;
  } else {
    b->lo = 0.0;
    b->hi = 1.5;
  }
}

void inlet_limit_start(const FitData&, double* v) { v[1] = 0.5; }

// The knee speed has no plausible range of its own: any speed inside the record's.
bool inlet_limit_plausible(const FitData&, std::size_t i, double* lo, double* hi) {
  if (i != 1) return false;
  *lo = 0.0;
  *hi = 1.0;
  return true;
}

std::string inlet_limit_evidence(const Effect& e, const FitData&) {
  const double* p = e.params;
  return format_text(
      "Above %.0f rpm the weighed flow gains only %.0f %% of what the model adds with "
      "speed, while below it flow and model agree: the inlet cannot feed the screw faster.",
      p[0], 100.0 * p[1]);
}

const char* inlet_limit_draw(SuiteDraw& s, bool off_form) {
  if (off_form) {
    s.shape("smooth_knee n_c_rpm=%.6g beta=%.6g width_rpm=%.6g", s.uniform(0.45, 0.7) * s.n_max_rpm,
            s.uniform(0.2, 0.5), s.uniform(0.05, 0.08) * s.n_max_rpm);
    return "(smooth)";
  }
  s.add("inlet_limit n_c_rpm=%.6g beta=%.6g", s.uniform(0.45, 0.7) * s.n_max_rpm, s.uniform(0.2, 0.5));
  return "";
}

// --- flight_wear ----------------------------------------------------------------------------

// Judged from how the hours change within the record (h0 = its first hours): the loss over the
// record's span stays within -50 .. 95 %.
void flight_wear_bounds(const FitData& d, const RecordRanges& r, std::size_t i, ParamBox* b) {
  const double wear_max = r.h_max > 0.0 ? 1000.0 / r.h_max : 0.0;
  if (i == 0) {
    b->lo = -0.5 * wear_max;
    b->hi = 0.95 * wear_max;
    b->typical = std::max(wear_max, 1e-9);
  } else if (i == 1) {
    b->lo = d.h_first - 5.0 * r.h_max;
    b->hi = d.h_first;
    b->typical = std::max(r.h_max, 1.0);
  } else if (i == 2) {
    b->lo = -0.7;
    b->hi = 2.0;
  }
}

// h0 starts at the record's first hours and stays there in the catalogue's form.
void flight_wear_start(const FitData& d, double* v) { v[1] = d.h_first; }

// A wear curve with its start free is also tried from a curve since hour zero (a square root,
// the same loss over the record): from the record's own first hours the fit cannot reach the
// wear the record began with.
bool flight_wear_extra_start(const FitData& d, const RecordRanges& r, unsigned free_mask, double* v) {
  if (free_mask != 0x7u || r.h_max <= 0.0) return false;
  ParamBox h0_box;
  flight_wear_bounds(d, r, 1, &h0_box);
  const double h0 = std::max(h0_box.lo, 0.0);
  const double x0 = (d.h_first - h0) / 1000.0, x1 = (d.h_first + r.h_max - h0) / 1000.0;
  if (!(x1 > x0)) return false;
  const double loss = v[2] == 0.0 ? v[0] * r.h_max / 1000.0 : 0.1;
  v[0] = loss / (std::sqrt(x1) - std::sqrt(x0));
  v[1] = h0;
  v[2] = -0.5;
  return true;
}

// Worn flights lose at most about 10 % of the flow per 1000 operating hours.
bool flight_wear_plausible(const FitData&, std::size_t i, double* lo, double* hi) {
  if (i == 0) {
    *lo = 0.0;
    *hi = 0.1;
    return true;
  }
  if (i == 2) {
    *lo = -0.7;
    *hi = 2.0;
    return true;
  }
  return false;
}

// Judged from the hours within the record: nil at its first hours h0.
std::string flight_wear_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  const double h_hi = max_of(d.hours);
  Effect at_end = e;
  EffectSet one;
  one.add(at_end);
  EffectInputs in;
  in.hours = h_hi;
  double Q = 1.0, P = 1.0;
  apply_effects(one, d.curve->base_model(), in, 1.0, 1.0, &Q, &P);
  return format_text(
             "Over the record's %.0f operating hours (%.0f to %.0f h) the flow falls short of the model by "
             "a growing amount, %.1f %% at the end",
             h_hi - p[1], p[1], h_hi, 100.0 * (1.0 - Q)) +
         (p[2] == 0.0 ? format_text(" (%.1f %% per 1000 h)", 100.0 * p[0])
                      : format_text(" (a curve of exponent %.2f)", 1.0 + p[2])) +
         ", while the power does not follow: worn flights let material leak back.";
}

// A curve from the record's start, or (a third of them) a square root of the hours since hour
// zero: the wear before the record is then a constant the record cannot tell.
const char* flight_wear_draw(SuiteDraw& s, bool off_form) {
  const GeneratorConfig& g = *s.config;
  const double loss = s.uniform(0.08, 0.2);
  if (off_form) {
    const bool root = s.coin(0.5);
    const double e = root ? s.uniform(0.5, 0.7) : s.uniform(1.5, 2.0);
    const double h0 = root && s.coin(0.6) ? 0.0 : g.hours_start;
    const double x1 = (g.hours_start + g.hours_span - h0) / 1000.0, x0 = (g.hours_start - h0) / 1000.0;
    const double w = loss / (std::pow(x1, e) - std::pow(x0, e));
    s.shape("curved_wear w_per_kh=%.6g exponent=%.6g h0=%.6g", w, e, h0);
    return root ? (h0 == 0.0 ? "(sqrt since 0 h)" : "(sqrt)") : "(curved)";
  }
  s.add("flight_wear w_per_kh=%.6g h0=%.6g", loss / (g.hours_span / 1000.0), g.hours_start);
  return "";
}

// --- aeration -------------------------------------------------------------------------------

void aeration_bounds(const FitData&, const RecordRanges& r, std::size_t, ParamBox* b) {
  b->lo = -0.5 / r.n_max;
  b->hi = 0.95 / r.n_max;
  b->typical = 1.0 / r.n_max;
}

// Density loss at the top speed: up to 30 %.
bool aeration_plausible(const FitData& d, std::size_t, double* lo, double* hi) {
  *lo = 0.0;
  *hi = 0.3 / n_max_of(d);
  return true;
}

std::string aeration_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  const double n_max = max_of(d.n_rpm);
  return format_text(
      "Flow and power fall behind the model more the faster the screw turns, by %.1f %% "
      "at %.0f rpm: the powder aerates and loses bulk density.",
      100.0 * p[0] * n_max, n_max);
}

const char* aeration_draw(SuiteDraw& s, bool) {
  s.add("aeration a_per_rpm=%.6g", s.uniform(0.12, 0.3) / s.n_max_rpm);
  return "";
}

// --- feed_head ------------------------------------------------------------------------------

void feed_head_bounds(const FitData&, const RecordRanges&, std::size_t i, ParamBox* b) {
  if (i < 2) {
    b->lo = -0.5;
    b->hi = 3.0;
    b->typical = 0.1;
  } else {
    b->lo = -0.7;
    b->hi = 2.0;
  }
}

// The head raises the flow by up to a half and the power by up to twice (more than the flow).
bool feed_head_plausible(const FitData&, std::size_t i, double* lo, double* hi) {
  if (i == 0) {
    *lo = 0.0;
    *hi = 0.5;
  } else if (i == 1) {
    *lo = 0.0;
    *hi = 1.0;
  } else {
    *lo = -0.7;
    *hi = 2.0;
  }
  return true;
}

// The head presses material into the flights, which costs more power than flow.
double feed_head_extra_implausibility(const Effect& e) {
  return e.params[1] < e.params[0] ? (e.params[0] - e.params[1]) / 0.5 : 0.0;
}

std::string feed_head_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  const double L_lo = d.has_level ? min_of(d.level) : 1.0, L_hi = d.has_level ? max_of(d.level) : 1.0;
  // The fitted form's own factor at a level (the level to the power 1 + bend when curved).
  auto head = [&](double L, double h) { return 1.0 + h * (p[2] == 0.0 ? L : std::pow(std::max(L, 0.0), 1.0 + p[2])); };
  std::string s = d.has_level
                      ? format_text(
                            "With the hopper level between %.2f and %.2f the fitted head raises the flow "
                            "%.2f-%.2f times",
                            L_lo, L_hi, head(L_lo, p[0]), head(L_hi, p[0])) +
                            format_text(" and the power %.2f-%.2f times", head(L_lo, p[1]), head(L_hi, p[1]))
                      : format_text(
                            "Without a hopper level in the record the fitted head raises the flow %.2f times "
                            "and the power %.2f times at every speed",
                            1.0 + p[0], 1.0 + p[1]);
  s += measured_ratios(d);
  s += p[1] > p[0] ? ": the head of material over the inlet presses more material into the flights, "
                     "for more power than flow."
                   : ": flow and power rise with the feed, the power not more than the flow (unlike a head "
                     "over the inlet, which costs more power than flow).";
  return s;
}

const char* feed_head_draw(SuiteDraw& s, bool off_form) {
  const double hq = s.uniform(0.12, 0.3), hp = hq * s.uniform(1.6, 2.5);
  if (off_form) {
    s.shape("curved_head h_q=%.6g h_p=%.6g exponent=%.6g", hq, hp, s.uniform(0.5, 0.8));
    return "(curved)";
  }
  s.add("feed_head h_q=%.6g h_p=%.6g", hq, hp);
  return "";
}

// --- hopper_shear ---------------------------------------------------------------------------

void hopper_shear_bounds(const FitData& d, const RecordRanges&, std::size_t i, ParamBox* b) {
  const double P = mean_P_of(d);
  if (i == 0) {
    b->lo = -10.0 * P;
    b->hi = 10.0 * P;
    b->typical = P;
  } else {
    b->lo = -0.7;
    b->hi = 2.0;
  }
}

bool hopper_shear_plausible(const FitData& d, std::size_t i, double* lo, double* hi) {
  const double P = mean_P_of(d);
  if (i == 0) {
    *lo = 0.0;
    *hi = 1.0 * P;
  } else {
    *lo = -0.7;
    *hi = 2.0;
  }
  return true;
}

// The fitted form over the record's own levels (the level to the power 1 + bend when curved).
std::string hopper_shear_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  auto shear = [&](double L) { return p[0] * (p[1] == 0.0 ? L : std::pow(std::max(L, 0.0), 1.0 + p[1])); };
  const double L_lo = min_of(d.level), L_hi = max_of(d.level);
  return format_text("With the hopper level between %.2f and %.2f the power rises by %.3g kW", L_lo, L_hi,
                     shear(L_hi) - shear(L_lo)) +
         (p[1] == 0.0 ? format_text(" (%.3g kW at a full hopper)", p[0])
                      : format_text(" (a curve of exponent %.2f)", 1.0 + p[1])) +
         " while the flow does not change: the shear layer under the hopper takes power.";
}

const char* hopper_shear_draw(SuiteDraw& s, bool off_form) {
  const double cc = s.uniform(0.15, 0.3) * s.mean_P_kW;
  if (off_form) {
    s.shape("curved_shear c_kW=%.6g exponent=%.6g", cc, s.uniform(1.4, 2.0));
    return "(curved)";
  }
  s.add("hopper_shear c_kW=%.6g", cc);
  return "";
}

// --- material_change ------------------------------------------------------------------------

void material_change_bounds(const FitData&, const RecordRanges& r, std::size_t i, ParamBox* b) {
  if (i == 0) {
    b->lo = r.t_min;
    b->hi = r.t_max;
    b->typical = r.t_max - r.t_min;
  } else {
    b->lo = 0.05;
    b->hi = 20.0;
  }
}

// The time of the change has no plausible range: any time in the record.
bool material_change_plausible(const FitData&, std::size_t i, double* lo, double* hi) {
  if (i != 1) return false;
  *lo = 0.5;
  *hi = 2.0;
  return true;
}

std::string material_change_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  return format_text(
      "From t = %.0f s (%.2f h into the record) the power is %+.1f %% off the model, "
      "before that it agrees: the material changed.",
      p[0], (p[0] - d.t_s.front()) / 3600.0, 100.0 * (p[1] - 1.0));
}

const char* material_change_draw(SuiteDraw& s, bool off_form) {
  const double t0 = s.uniform(0.2, 0.5) * s.T_end_s, m = 1.0 + s.sign() * s.uniform(0.15, 0.3);
  if (off_form) {
    s.shape("ramp_change t0_s=%.6g m=%.6g ramp_s=%.6g", t0, m, 0.1 * s.T_end_s);
    return "(ramp)";
  }
  s.add("material_change t0_s=%.6g m=%.6g", t0, m);
  return "";
}

// --- drive_losses ---------------------------------------------------------------------------

// Losses: an efficiency above 1 or a negative loss would be a drive that makes power.
void drive_losses_bounds(const FitData& d, const RecordRanges& r, std::size_t i, ParamBox* b) {
  const double P = mean_P_of(d);
  if (i == 0) {
    b->lo = 0.05;
    b->hi = 1.0;
  } else if (i == 1) {
    b->lo = 0.0;
    b->hi = 10.0 * P;
    b->typical = P;
  } else {
    b->lo = 0.0;
    b->hi = 10.0 * P / r.n_max;
    b->typical = P / r.n_max;
  }
}

// A drive's efficiency lies between 0.5 (a worm gear) and 1; its no-load power below the load.
bool drive_losses_plausible(const FitData& d, std::size_t i, double* lo, double* hi) {
  const double P = mean_P_of(d);
  if (i == 0) {
    *lo = 0.5;
    *hi = 1.0;
  } else if (i == 1) {
    *lo = 0.0;
    *hi = P;
  } else {
    *lo = 0.0;
    *hi = P / n_max_of(d);
  }
  return true;
}

std::string drive_losses_evidence(const Effect& e, const FitData& d) {
  const double* p = e.params;
  const double n_max = max_of(d.n_rpm);
  double Qm = 0.0, Pm = 0.0;
  d.curve->predict(n_max, &Qm, &Pm);
  const double extra = Pm / p[0] + p[1] + p[2] * n_max - Pm;
  return format_text(
      "The drive draws %.3g kW more than the model at %.0f rpm (efficiency %.2f, "
      "%.3g kW at no load) while the flow agrees: motor, gearbox, bearings and seals "
      "take power the material never sees.",
      extra, n_max, p[0], p[1] + p[2] * n_max);
}

const char* drive_losses_draw(SuiteDraw& s, bool) {
  s.add("drive_losses eta=%.6g P0_kW=%.6g k_kW_per_rpm=0", s.uniform(0.8, 0.9), s.uniform(0.1, 0.2) * s.mean_P_kW);
  return "";
}

// --- scale_gain -----------------------------------------------------------------------------

// A weighing unit off by more than about 20 % is noticed at commissioning; larger gains are the
// process (fill, density), which scales the power too.
void scale_gain_bounds(const FitData& d, const RecordRanges&, std::size_t i, ParamBox* b) {
  const double Q = mean_Q_of(d);
  if (i == 0) {
    b->lo = 0.8;
    b->hi = 1.25;
  } else {
    b->lo = -10.0 * Q;
    b->hi = 10.0 * Q;
    b->typical = Q;
  }
}

bool scale_gain_plausible(const FitData& d, std::size_t i, double* lo, double* hi) {
  const double Q = mean_Q_of(d);
  if (i == 0) {
    *lo = 0.85;
    *hi = 1.15;
  } else {
    *lo = -0.1 * Q;
    *hi = 0.1 * Q;
  }
  return true;
}

std::string scale_gain_evidence(const Effect& e, const FitData&) {
  const double* p = e.params;
  return format_text(
      "The weighed flow is %.3f times the model's %+.3g t/h at every speed while the "
      "power agrees: the weighing unit is mis-calibrated.",
      p[0], p[1]);
}

const char* scale_gain_draw(SuiteDraw& s, bool) {
  s.add("scale_gain g=%.6g b_tph=%.6g", 1.0 + s.sign() * s.uniform(0.04, 0.08), s.uniform(-0.02, 0.02) * s.mean_Q_tph);
  return "";
}

// --- scale_lag ------------------------------------------------------------------------------

void scale_lag_bounds(const FitData& d, const RecordRanges&, std::size_t i, ParamBox* b) {
  if (i == 0) {
    b->lo = 0.0;
    b->hi = std::min(60.0, 250.0 * d.dt_s);
    b->typical = 10.0;
  } else {
    b->lo = 0.0;
    b->hi = 600.0;
    b->typical = 10.0;
  }
}

void scale_lag_start(const FitData& d, double* v) { v[1] = 2.0 * d.dt_s; }

bool scale_lag_plausible(const FitData&, std::size_t i, double* lo, double* hi) {
  if (i == 0) {
    *lo = 0.0;
    *hi = 60.0;
  } else {
    *lo = 0.0;
    *hi = 120.0;
  }
  return true;
}

std::string scale_lag_evidence(const Effect& e, const FitData&) {
  const double* p = e.params;
  return format_text(
      "After each speed step the weighed flow follows %.1f s late and settles over "
      "%.1f s while the power follows at once: transport time and the scale's filter.",
      p[0], p[1]);
}

const char* scale_lag_draw(SuiteDraw& s, bool) {
  s.add("scale_lag tau_s=%.6g T_s=%.6g", std::round(s.uniform(4.0, 10.0)), s.uniform(2.0, 6.0));
  return "";
}

// --- the table ------------------------------------------------------------------------------
// Each row: kind; fit: bounds, grid, variants, bend_mask, start, speed_starts, extra_start;
// selection: needs, screen_in_full, in_pairs; plausible, extra_implausibility; evidence,
// separating tests; suite_draw, suite_not_with.

constexpr EffectDescriptor kRows[] = {
    {EffectKind::kFillLevel,
     fill_level_bounds, GridParam::kNone, {0x1u}, 0u, nullptr, false, nullptr,
     kNeedsNothing, false, true,
     fill_level_plausible, nullptr,
     fill_level_evidence, {},
     fill_level_draw, {kNone, kNone}},
    {EffectKind::kInletLimit,
     inlet_limit_bounds, GridParam::kNone, {0x3u}, 0u, inlet_limit_start, true, nullptr,
     kNeedsNothing, false, true,
     inlet_limit_plausible, nullptr,
     inlet_limit_evidence, {separating(9, kTopSpeedSettled)},
     inlet_limit_draw, {kNone, kNone}},
    // The flexible variant (a curve from an earlier start) takes up a wear that is not a line.
    {EffectKind::kFlightWear,
     flight_wear_bounds, GridParam::kNone, {0x1u, 0x7u}, 0x4u, flight_wear_start, false, flight_wear_extra_start,
     kNeedsHours, false, true,
     flight_wear_plausible, nullptr,
     flight_wear_evidence,
     {separating(2, "a record across more operating hours (runs weeks apart): wear grows with the hours, a "
                    "constant offset does not.")},
     flight_wear_draw, {kNone, kNone}},
    {EffectKind::kAeration,
     aeration_bounds, GridParam::kNone, {0x1u}, 0u, nullptr, false, nullptr,
     kNeedsNothing, false, true,
     aeration_plausible, nullptr,
     aeration_evidence, {separating(9, kTopSpeedSettled)},
     aeration_draw, {EffectKind::kInletLimit, kNone}},
    // Without a level, feed_head is a constant factor on flow and on power: fill_level and a
    // weigher gain say the same with names a plant can check. The level to a power: the
    // flexible variant for a head that is not a line in the level.
    {EffectKind::kFeedHead,
     feed_head_bounds, GridParam::kNone, {0x3u, 0x7u}, 0x4u, nullptr, false, nullptr,
     kNeedsLevel, false, true,
     feed_head_plausible, feed_head_extra_implausibility,
     feed_head_evidence,
     {separating(4, kFillTheHopper, kNone, EffectKind::kFillLevel),
      separating(5,
                 "runs at one speed with the hopper nearly empty and nearly full: a feed head raises flow and "
                 "power with the level, a fuller trough does not.",
                 EffectKind::kFillLevel)},
     feed_head_draw, {EffectKind::kHopperShear, EffectKind::kFillLevel}},
    {EffectKind::kHopperShear,
     hopper_shear_bounds, GridParam::kNone, {0x1u, 0x3u}, 0x2u, nullptr, false, nullptr,
     kNeedsLevel, false, true,
     hopper_shear_plausible, nullptr,
     hopper_shear_evidence, {separating(4, kFillTheHopper)},
     hopper_shear_draw, {kNone, kNone}},
    {EffectKind::kMaterialChange,
     material_change_bounds, GridParam::kStepTime, {0x3u}, 0u, nullptr, false, nullptr,
     kNeedsNothing, false, true,
     material_change_plausible, nullptr,
     material_change_evidence,
     {separating(8, "a sample of the material from before and after the change (moisture, bulk density): a "
                    "material change is a step in time, the others are not.")},
     material_change_draw, {kNone, kNone}},
    {EffectKind::kDriveLosses,
     drive_losses_bounds, GridParam::kNone, {0x1u, 0x3u, 0x7u}, 0u, nullptr, false, nullptr,
     kNeedsNothing, false, true,
     drive_losses_plausible, nullptr,
     drive_losses_evidence,
     {separating(1, kNoLoadAgainstFill, EffectKind::kFillLevel),
      separating(1, kNoLoadAgainstFill, EffectKind::kFeedHead),
      separating(7, "a no-load run (the screw empty) at two speeds: drive losses draw power with no material in "
                    "the trough.")},
     drive_losses_draw, {kNone, kNone}},
    {EffectKind::kScaleGain,
     scale_gain_bounds, GridParam::kNone, {0x1u, 0x3u}, 0u, nullptr, false, nullptr,
     kNeedsNothing, false, true,
     scale_gain_plausible, nullptr,
     scale_gain_evidence,
     {separating(6, "a calibration check of the weigher (a known test mass, or a catch sample weighed "
                    "off-line): a mis-calibrated weigher changes the weighed flow only, the process changes "
                    "the power too.")},
     scale_gain_draw, {kNone, kNone}},
    // A lag shows in the dynamics, which no static effect mimics: it is found alone, and its
    // delay is scanned on the grid even when it is screened.
    {EffectKind::kScaleLag,
     scale_lag_bounds, GridParam::kDelay, {0x3u}, 0u, scale_lag_start, false, nullptr,
     kNeedsNothing, true, false,
     scale_lag_plausible, nullptr,
     scale_lag_evidence,
     {separating(3,
                 "a speed step up and back down, each held a few minutes: a lag delays the flow after every "
                 "step and then reaches the model, a feed limit caps the flow at high speed however long it is "
                 "held.",
                 EffectKind::kInletLimit),
      separating(10, "a speed step held a few minutes: a lag shows only in the first tens of seconds after the "
                     "step.")},
     scale_lag_draw, {kNone, kNone}},
};

constexpr std::size_t kRowCount = sizeof kRows / sizeof kRows[0];

constexpr bool rows_in_kind_order() {
  for (std::size_t k = 0; k < kRowCount; ++k)
    if (kRows[k].kind != static_cast<EffectKind>(k)) return false;
  return true;
}

static_assert(kRowCount == static_cast<std::size_t>(EffectKind::kCount), "one diagnosis row per effect kind");
static_assert(rows_in_kind_order(), "the diagnosis rows in EffectKind order");

}  // namespace

const EffectDescriptor& effect_descriptor(EffectKind kind) { return kRows[static_cast<std::size_t>(kind)]; }

std::size_t effect_descriptor_count() { return kRowCount; }

}  // namespace auger::diagnosis
