#pragma once
/// Which effects the data support: forward selection over the catalogue (every effect alone,
/// then each remaining one added to the best set so far), scored by the error on held-out
/// contiguous blocks of the fit part of the record (blocked cross-validation in time), with a
/// penalty per fitted parameter. An effect is named only when it lowers the held-out score by
/// more than its parameters cost AND changes the prediction by a margin a plant engineer would
/// notice (min_effect): with a long record every tiny drift is statistically "significant".
#include <cstddef>
#include <string>
#include <vector>

#include "auger/diagnosis/effects_fit.hpp"

namespace auger::diagnosis {

struct SelectionOptions {
  std::size_t folds = 5;             ///< contiguous held-out blocks of the fit part
  std::size_t max_effects = 3;       ///< effects named at most
  double penalty_per_param = 0.01;   ///< held-out score (0.5 ln MSE_Q + 0.5 ln MSE_P) per parameter
  double min_effect = 0.015;         ///< smallest RMS relative change of Q or P worth naming
  std::size_t prescreen = 4;         ///< candidates per step cross-validated (best by fit score)
  std::size_t prescreen_pairs = 3;   ///< of the pairs tried in place of one effect, cross-validated
  std::size_t pair_kinds = 10;       ///< pairs are made of this many kinds (the best fitting alone)
  /// An effect is added only when its held-out gain (less the penalty) exceeds this many
  /// standard errors of the blocks' own gains (score_difference_error): slow drift moves whole
  /// blocks, and a gain that the blocks do not agree on is drift, not an effect.
  double significance = 1.0;
};

/// One candidate tried, for the report.
struct CandidateScore {
  std::size_t step = 0;       ///< forward-selection step (1: effects alone)
  std::string label;          ///< "fill_level(f) + scale_lag(tau_s,T_s)"
  std::size_t params = 0;
  double fit_score = 0.0;     ///< on the whole fit part
  double cv_score = 0.0;      ///< on held-out blocks (NaN when not cross-validated)
  double effect_size = 0.0;   ///< RMS relative change of the prediction the added effect makes
  bool accepted = false;
};

/// Another explanation that fits within the selection's noise of the chosen one.
struct Alternative {
  FitResult fit;                 ///< fitted on all active samples
  double cv_score = 0.0;         ///< held-out score plus the parameter penalty
  double implausibility = 0.0;   ///< implausibility() summed over its effects
};

struct Selection {
  FitResult best;                     ///< the chosen model, fitted on all active samples
  double cv_none = 0.0;               ///< held-out score of the model alone
  double cv_best = 0.0;               ///< held-out score of the chosen model
  double cv_best_penalised = 0.0;     ///< cv_best plus the parameter penalty
  double best_implausibility = 0.0;
  std::vector<CandidateScore> tried;  ///< every candidate, in the order tried
  /// Explanations within `noise` of the chosen one (held-out score plus penalty); the chosen
  /// one is the most plausible of them (then the best scored).
  std::vector<Alternative> alternatives;
  /// How far the near explanations' scores lie from the best one's (at least the penalty). An
  /// explanation is near within twice score_difference_error (at least the penalty), plus the
  /// penalty of the parameters it has beyond the best one.
  double noise = 0.0;
  bool chosen_by_plausibility = false;///< the chosen one is not the best scored
};

/// RMS over the active samples of the relative change between two models' predictions, the
/// larger of the Q and P channels (relative to the base model's prediction).
double effect_size(const FitData& data, const EffectSet& a, const EffectSet& b,
                   const std::vector<std::uint8_t>& active);

/// Held-out score of a candidate: each fold refitted without its block (starting from `start`),
/// residuals of every block pooled.
double cross_validate(const FitData& data, const Candidate& candidate, const std::vector<std::uint8_t>& active,
                      const EffectSet& start, std::size_t folds);

/// Held-out sums per contiguous block (the residual sums of squares of each channel).
struct BlockSums {
  std::vector<double> sq, sp, n;
  std::vector<std::size_t> run;  ///< the run (of the record) each block starts in
};

/// cross_validate, also returning the per-block sums (for the noise of a difference).
double cross_validate(const FitData& data, const Candidate& candidate, const std::vector<std::uint8_t>& active,
                      const EffectSet& start, std::size_t folds, BlockSums* blocks);

/// Standard error of the mean over held-out blocks of each block's own log ratio of two
/// models' residuals (both channels): how well the blocks agree on a difference of scores.
double score_difference_error(const BlockSums& a, const BlockSums& b);

/// score_difference_error over the record's runs instead of its blocks (the blocks of a run
/// summed): the process drift is shared within a run, so its blocks are not independent
/// evidence. The blocks' error when fewer than four runs are held out.
double run_difference_error(const BlockSums& a, const BlockSums& b);

/// Runs the forward selection on the active samples (the fit part of the record).
Selection select_effects(const FitData& data, const std::vector<std::uint8_t>& active,
                         const SelectionOptions& options);

}  // namespace auger::diagnosis
