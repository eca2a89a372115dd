#pragma once
/// Fitting the catalogue's effects to a measured record: weighted nonlinear least squares
/// (Levenberg-Marquardt: Eigen's module, or our own) over the continuous parameters, exact
/// profiles over the two parameters that a derivative cannot move (material_change t0_s, a step
/// in time; scale_lag tau_s, a delay on the sample grid), and 95 % intervals that survive
/// correlated residuals (a cluster-robust sandwich over contiguous blocks in time, and
/// profile-likelihood intervals for t0_s and tau_s).
///
/// The forward model is the estimator's own apply_effects and LagFilter, so what is fitted is
/// exactly what the controller will apply. Units are the catalogue's: rpm, t/h, kW, s, h.
/// Residuals are relative (weighted by the model's own prediction) because the weigher's and the
/// power meter's noise grow with the reading; each channel's scale is estimated from the data.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auger/diagnosis/measured.hpp"
#include "auger/diagnosis/speed_curve.hpp"
#include "auger/estimator/effects.hpp"

namespace auger::diagnosis {

/// A record prepared for fitting: base predictions at every sample, weights, runs.
struct FitData {
  std::vector<double> t_s, n_rpm, level, hours;
  std::vector<double> Q_m, P_m;        ///< base model at the sample's speed
  std::vector<double> Q_y, P_y;        ///< measured
  std::vector<double> w_Q, w_P;        ///< 1 / (reference value of the channel) per sample
  std::vector<std::uint8_t> run_start; ///< 1 where a run starts (first sample, or after a gap)
  const SpeedCurve* curve = nullptr;
  EffectSet fixed;                     ///< effects the model already had (kept, not refitted)
  double dt_s = 1.0;                   ///< median sample spacing
  double mean_Q_tph = 0.0, mean_P_kW = 0.0;
  bool has_level = false;              ///< the record measures the hopper level
  bool has_hours = false;              ///< the record has an operating-hours column
  double h_first = 0.0, h_span = 0.0;  ///< first operating hours of the data and their span
  std::size_t size() const { return t_s.size(); }
};

/// Prepares samples [first, last) of the record taking every `stride`-th one.
FitData make_fit_data(const MeasuredRecord& record, const SpeedCurve& curve, const EffectSet& fixed,
                      std::size_t first, std::size_t last, std::size_t stride);

/// One effect of a candidate model: which of its parameters are fitted (bit i = parameter i);
/// the others stay at their neutral values.
struct Term {
  EffectKind kind = EffectKind::kCount;
  unsigned free_mask = 0;
};

/// A candidate model: the base model plus these effects.
struct Candidate {
  std::vector<Term> terms;
  /// Fitted parameters, all terms together.
  std::size_t param_count() const;
  /// "fill_level(f) + drive_losses(eta)".
  std::string label() const;
};

struct ParamEstimate {
  EffectKind kind = EffectKind::kCount;
  std::size_t index = 0;  ///< parameter of the effect (effect_spec(kind).params[index])
  double value = 0.0;
  double lo = 0.0, hi = 0.0;  ///< 95 % interval
};

struct FitResult {
  bool ok = false;
  Candidate candidate;
  EffectSet effects;                 ///< fixed + fitted, ready for apply_effects
  std::vector<ParamEstimate> params; ///< fitted parameters (intervals after intervals())
  double mse_Q = 0.0, mse_P = 0.0;   ///< weighted (relative) mean squares on the active samples
  /// 0.5 (ln mse_Q + ln mse_P): the negative log-likelihood per sample with one unknown
  /// variance per channel, up to a constant.
  double score() const;
};

/// Predictions of a model (an effect set) at every sample of `data`.
void predict_all(const FitData& data, const EffectSet& effects, std::vector<double>* Q_tph,
                 std::vector<double>* P_kW);

/// Weighted mean squares of the residuals of `effects` on the samples where active[i] != 0.
void weighted_mse(const FitData& data, const EffectSet& effects, const std::vector<std::uint8_t>& active,
                  double* mse_Q, double* mse_P);

/// The inner solver of the continuous parameters (everything else in fit_candidate is the same
/// for both): kOwn, our damped Gauss-Newton with every trial step clamped to the box; kEigen,
/// Eigen's MINPACK port (unsupported/Eigen/LevenbergMarquardt: a trust region on a pivoted QR)
/// on the box by projection. `auger diagnose-bench --compare-solvers` measures the two
/// (docs/diagnosis.md, "Solver").
enum class Solver { kOwn, kEigen };

/// The solver the diagnosis uses: Eigen's, which on the harder set's records took half the time
/// of ours per fit and ended lower more often than higher (docs/diagnosis.md, "Solver").
constexpr Solver kDefaultSolver = Solver::kEigen;

/// Fits a candidate on the active samples. Effects present in `start` start from its values;
/// the others from neutral values, with several starts where the problem has local minima
/// (inlet_limit's knee). `quick` (for cross-validation folds that start near the answer) runs
/// fewer iterations. Cost: O(samples x parameters x iterations).
FitResult fit_candidate(const FitData& data, const Candidate& candidate,
                        const std::vector<std::uint8_t>& active, const EffectSet* start = nullptr,
                        bool quick = false, Solver solver = kDefaultSolver);

/// Fills the 95 % intervals of a fit made on the same active samples.
void compute_intervals(const FitData& data, const std::vector<std::uint8_t>& active, FitResult* fit);

/// The candidate terms of one effect kind (e.g. drive_losses: eta; eta and P0; all three): its
/// row's variants (effect_descriptor.hpp); none for kCount.
std::vector<Term> terms_of(EffectKind kind);

/// Whether the record can show an effect at all (the columns its row needs): flight_wear needs
/// operating hours that change within the record, hopper_shear a measured hopper level.
bool applicable(const FitData& data, EffectKind kind);

/// How far a fitted effect lies outside what a plant can have (0: inside; the sum over its
/// parameters of the distance beyond the plausible range, relative to the range, plus the row's
/// rule between parameters). The ranges (plausible_range) are the rows': wear per 1000 h, drive
/// efficiency, fill factor, ...
double implausibility(const FitData& data, const Effect& effect);

/// The plausible range of parameter `index` of `kind` in this record's units (its row's); false
/// when the parameter has none (a time, a knee speed inside the record's speeds).
bool plausible_range(const FitData& data, EffectKind kind, std::size_t index, double* lo, double* hi);

}  // namespace auger::diagnosis
