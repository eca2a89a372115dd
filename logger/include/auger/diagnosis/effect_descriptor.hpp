#pragma once
/// What the diagnosis knows about each effect of the catalogue, one row per EffectKind, in
/// EffectKind order (a static_assert in effect_descriptor.cpp holds the table to the kinds):
/// the boxes and start values of its fit, its variants, which records can show it, the range a
/// plant's parameters can plausibly have, its sentence of evidence, the separating tests it
/// takes part in, and the parameter draws of the harder suite. The effect's name, parameters
/// and neutral values (EffectSpec) and its form (apply_effects, LagFilter) are the estimator's,
/// because the controller applies them; a row refers to them through its kind.
///
/// The fit (effects_fit.cpp), the selection (selection.cpp), the diagnosis (diagnose.cpp) and
/// the suite (bench_suite.cpp) read these rows and name no effect themselves, so adding an
/// effect to the diagnosis is its functions and its row in effect_descriptor.cpp.
/// Units are the catalogue's: rpm, t/h, kW, s, h.
#include <cstddef>
#include <cstdint>
#include <string>

#include "auger/diagnosis/effects_fit.hpp"
#include "auger/estimator/effects.hpp"

namespace auger::diagnosis {

struct SuiteDraw;  // bench_suite.hpp

/// The spans of a record that boxes are drawn from.
struct RecordRanges {
  double n_min = 0.0, n_max = 1.0;  ///< speeds, rpm (n_max at least 1e-6)
  double h_max = 0.0;               ///< span of the operating hours, h
  double t_min = 0.0, t_max = 0.0;  ///< first and last sample time, s
};

/// The box a parameter is fitted in, and its typical size (the step of finite differences).
struct ParamBox {
  double lo = 0.0, hi = 0.0, typical = 1.0;
};

/// How parameter 0 is fitted when a derivative cannot move it.
enum class GridParam : std::uint8_t {
  kNone,      ///< every parameter by Levenberg-Marquardt
  kStepTime,  ///< a step in time (t0_s): every split point scored at once, the factor (parameter 1) with it
  kDelay,     ///< a delay on the sample grid (tau_s): scanned, the filter time (parameter 1) refined near the best
};

/// Columns of the record without which an effect cannot show (bits of EffectDescriptor::needs).
enum RecordNeeds : unsigned {
  kNeedsNothing = 0u,
  kNeedsLevel = 1u,  ///< a measured hopper level
  kNeedsHours = 2u,  ///< operating hours that change within the record
};

/// A test a plant engineer can run that tells two explanations apart, for the effects one of
/// them has and the other lacks. The row's effect must be among those; `with` too, and
/// `unless` not (kCount: no condition). Of the tests that apply, the lowest rank is proposed;
/// tests of the same rank give the same text.
struct SeparatingTest {
  int rank = 0;
  EffectKind with = EffectKind::kCount;
  EffectKind unless = EffectKind::kCount;
  const char* text = nullptr;  ///< nullptr: no test (the end of a row's list)
};

constexpr std::size_t kMaxVariants = 3;
constexpr std::size_t kMaxSeparatingTests = 3;
constexpr std::size_t kMaxSuiteExclusions = 2;

struct EffectDescriptor {
  EffectKind kind;

  // The fit (effects_fit.cpp).
  /// Box of parameter `index`; `box` arrives unbounded with typical 1 and keeps what the row
  /// leaves alone.
  void (*bounds)(const FitData& data, const RecordRanges& ranges, std::size_t index, ParamBox* box);
  GridParam grid;
  /// The candidate terms: free-parameter masks (bit i = parameter i), the catalogue's form
  /// first; 0 ends the list.
  unsigned variants[kMaxVariants];
  /// The parameter that bends a line (in the hours or the level) into a curve: a variant that
  /// frees it is tried only as the upgrade of a straight one. 0: none.
  unsigned bend_mask;
  /// Start values besides the neutral ones, when the fit has none from before (nullptr: neutral).
  void (*start)(const FitData& data, double* params);
  /// Parameter 0 (a knee speed) started at four quantiles of the record's speeds: the problem
  /// has local minima there.
  bool speed_starts;
  /// A further start made from each of the others for the variant `free_mask` (in place in
  /// `params`); false: none for this record or variant. nullptr: none.
  bool (*extra_start)(const FitData& data, const RecordRanges& ranges, unsigned free_mask, double* params);

  // The selection (selection.cpp).
  unsigned needs;       ///< RecordNeeds bits
  /// A new term of this kind is screened with a full fit: its quick fit is too rough to rank it.
  bool screen_in_full;
  /// Tried in pairs in place of the chosen effect (false: it is found alone).
  bool in_pairs;

  // What a plant can have (effects_fit.cpp, implausibility).
  /// Plausible range of parameter `index` in the record's units; false when it has none.
  bool (*plausible)(const FitData& data, std::size_t index, double* lo, double* hi);
  /// Implausibility beyond the ranges: a rule between parameters (nullptr: none).
  double (*extra_implausibility)(const Effect& effect);

  // The diagnosis's words (diagnose.cpp).
  /// One sentence in the terms of the plant, from the fitted form over the record's own speeds,
  /// levels and hours (and the measured ratios where they tell), never a fixed claim.
  std::string (*evidence)(const Effect& effect, const FitData& data);
  SeparatingTest separating[kMaxSeparatingTests];

  // The harder suite (bench_suite.cpp).
  /// Hides the effect in the record being drawn (in the catalogue's form or, when `off_form`,
  /// in another shape); returns the label's suffix for the shape ("(curved)"), "" for the form.
  /// nullptr: the suite does not hide this effect.
  const char* (*suite_draw)(SuiteDraw& draw, bool off_form);
  /// Kinds the suite never hides together with this one (kCount: none); the rule holds both ways.
  EffectKind suite_not_with[kMaxSuiteExclusions];

  /// Name, parameters, neutral values: the estimator's catalogue entry.
  const EffectSpec& spec() const { return effect_spec(kind); }
};

/// The row of `kind` (kind < EffectKind::kCount).
const EffectDescriptor& effect_descriptor(EffectKind kind);

/// Rows in the table (EffectKind::kCount, held by a static_assert; the tests check it too).
std::size_t effect_descriptor_count();

}  // namespace auger::diagnosis
