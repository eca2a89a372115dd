#pragma once
/// The diagnosis: predict every measured sample with a model, find which effects of the
/// catalogue the data support, name the cause (or `none`) with one sentence of evidence, write
/// the extended model and measure its gain on the last part of the record in time, which neither
/// the fit nor the selection ever saw. The result is the JSON of DESIGN.md.
#include <cstddef>
#include <string>
#include <vector>

#include "auger/diagnosis/measured.hpp"
#include "auger/diagnosis/selection.hpp"
#include "auger/diagnosis/speed_curve.hpp"
#include "auger/estimator/table.hpp"

namespace auger::diagnosis {

struct DiagnoseOptions {
  double holdout_fraction = 0.3;      ///< last part of the record in time, never fitted
  std::size_t max_fit_samples = 60000;///< longer fit parts are thinned (every k-th sample)
  SelectionOptions selection;
  /// Geometry in mm when the record has none (--geometry D,d,s); zeros: take the record's.
  double D_mm = 0.0, d_mm = 0.0, s_mm = 0.0;
};

struct NamedParam {
  std::string name;   ///< catalogue parameter name, e.g. "n_c_rpm"
  double value = 0.0;
  double lo = 0.0, hi = 0.0;  ///< 95 % interval
};

struct NamedEffect {
  std::string name;
  std::vector<NamedParam> params;  ///< the fitted ones (the others are at neutral values)
  std::string evidence;            ///< one sentence a plant engineer understands
  double effect_size = 0.0;        ///< RMS relative change when it is removed from the model
};

/// Another explanation within the selection's noise (the JSON's "alternatives").
struct NamedAlternative {
  std::vector<NamedEffect> effects;  ///< name and fitted parameters (no intervals)
  double score = 0.0;                ///< held-out score plus penalty (lower is better)
  double implausibility = 0.0;       ///< 0: every parameter within its plausible range
};

struct Rmse {
  double Q_before_tph = 0.0, Q_after_tph = 0.0, P_before_kW = 0.0, P_after_kW = 0.0;
};

/// Samples that the diagnosis leaves out, and why (the JSON's "excluded").
struct Excluded {
  std::size_t standstill = 0;    ///< screw at rest (|n| below kStandstill_rpm): no model applies
  std::size_t outside_grid = 0;  ///< speed outside the model's speeds: `auger predict` refuses those too
  std::size_t outliers = 0;      ///< an isolated spike of the weigher or the power meter
};

/// Below this speed (rpm) a sample is a standstill and is left out of the diagnosis.
constexpr double kStandstill_rpm = 0.5;

/// The samples of `record` that the model can be compared with: at speed and within the
/// curve's speeds (a relative 1e-9 beyond its ends allowed), and not an isolated spike: a
/// sample whose measured-over-model ratio of flow or power differs from both its neighbours in
/// the same run, the same way, by more than 8 robust standard deviations of the sample-to-sample
/// change. Counts the rest in `excluded`.
MeasuredRecord usable_samples(const MeasuredRecord& record, const SpeedCurve& curve, Excluded* excluded);

struct Diagnosis {
  std::string cause = "none";      ///< the main named cause
  Excluded excluded;               ///< samples left out (standstill, outside the grid)
  std::string evidence;            ///< the main cause's sentence (or why none)
  std::vector<NamedEffect> effects;
  double score = 0.0;              ///< the chosen model's held-out score plus penalty
  std::vector<NamedAlternative> alternatives;
  std::string separating_test;     ///< a test that tells the chosen one from the alternatives
  EffectSet fitted;                ///< every effect of the extended model (the model's own too)
  Rmse fit, holdout;
  double holdout_fraction = 0.3;
  std::size_t fit_samples = 0, holdout_samples = 0, stride = 1;
  std::string extended_model;      ///< path written (set by the caller that writes it)
  Selection selection;
};

/// The test a plant engineer can run that tells two explanations apart (they differ in the
/// effects `a` has and `b` lacks, and the other way round). Empty when the sets are equal.
std::string separating_test(const std::vector<std::string>& a, const std::vector<std::string>& b);

/// Runs the diagnosis of `record` against `model` (a table; its own effect lines are kept
/// fixed). Throws MeasuredError / TableError for unusable input (no geometry, geometry outside
/// the table, too few samples once standstill and outside-grid samples are left out).
Diagnosis diagnose(const Table& model, const MeasuredRecord& record, const DiagnoseOptions& options);

/// Geometry the diagnosis uses: the options' when given, else the record's; throws when neither.
void resolve_geometry(const MeasuredRecord& record, const DiagnoseOptions& options, double* D_mm,
                      double* d_mm, double* s_mm);

/// The extended model: the base table with every fitted effect as an "effect: name p=v ..."
/// metadata line (the estimator, the logger and the firmware API apply them on load).
Table extended_model(const Table& model, const Diagnosis& diagnosis);

/// The JSON of DESIGN.md ("cause", "effects", "fit", "holdout", "extended_model"), indented.
std::string diagnosis_json(const Diagnosis& diagnosis);

}  // namespace auger::diagnosis

#include "auger/estimator/theory.hpp"

namespace auger::diagnosis {

/// A theory as the model of a diagnosis: the method of `params` at one screw (mm) over speeds
/// 0..n_max_rpm in `steps` intervals (the basic and ISO methods are linear in speed, so the
/// table is exact between its nodes). Throws std::invalid_argument for bad coefficients.
Table make_theory_model(const TheoryParams& params, double D_mm, double d_mm, double s_mm,
                        double n_max_rpm, std::size_t steps = 64);

}  // namespace auger::diagnosis
