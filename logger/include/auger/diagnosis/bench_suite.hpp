#pragma once
/// A harder test set for the diagnosis than its own generator's catalogue forms: records with
/// one to three hidden effects, many of them in shapes off the catalogue's forms (a smooth knee,
/// a curved wear, a ramp, a curved hopper shear and feed head), process drift, short records,
/// logging dropouts, spikes and missing optional columns; run over a model table, scored as a
/// confusion matrix, the exact-name rate (an ambiguous result whose alternatives hold the true
/// set counts as exact), the false-alarm rate on clean records and the rate of ambiguity said.
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "auger/diagnosis/diagnose.hpp"
#include "auger/diagnosis/generator.hpp"

namespace auger::diagnosis {

struct SuiteCase {
  std::string label;               ///< "seed 17: flight_wear(curved) + scale_gain; no level"
  std::vector<std::string> truth;  ///< catalogue names hidden in the record (sorted)
  GeneratorConfig config;
};

/// The draws of one suite record: its random stream, the scales of its model, and the config
/// the effects are hidden in. make_suite draws the record's settings from it, and each effect's
/// row (EffectDescriptor::suite_draw) its parameters.
struct SuiteDraw {
  /// A stream seeded with `rng_seed` that hides effects in `*target`, over a model whose top
  /// speed (rpm) and mean flow (t/h) and power (kW) over the speeds are given.
  SuiteDraw(std::uint64_t rng_seed, GeneratorConfig* target, double n_max, double mean_Q, double mean_P);
  double uniform(double lo, double hi);  ///< uniform in [lo, hi)
  bool coin(double p);                   ///< true with probability p
  double sign();                         ///< +1 or -1, even odds
  /// Hides an effect in the catalogue's form: `format` ("fill_level f=%.6g") filled with the
  /// values, parsed by parse_effect. Throws std::invalid_argument when it does not parse.
  void add(const char* format, double a, double b = 0.0, double c = 0.0);
  /// Hides an effect of another shape: `format` filled, parsed by parse_shape.
  void shape(const char* format, double a, double b, double c = 0.0);

  std::mt19937_64 rng;
  GeneratorConfig* config;
  double n_max_rpm, mean_Q_tph, mean_P_kW;
  double T_end_s = 0.0;  ///< end of the record's last run, set once its runs are drawn
};

/// `count` cases, deterministic for `seed`, over a model of the geometry in `model_config`
/// (D, d, s, speed range); a sixth of them clean.
std::vector<SuiteCase> make_suite(std::size_t count, std::uint64_t seed, const SpeedCurve& model,
                                  const GeneratorConfig& model_config);

struct SuiteOutcome {
  std::vector<std::string> named;                      ///< sorted
  std::vector<std::vector<std::string>> alternatives;  ///< each sorted
  bool exact = false, ambiguous = false, false_alarm = false, extra = false, missed = false;
  std::string error;                                   ///< a diagnosis that threw
};

struct SuiteSummary {
  std::vector<SuiteOutcome> outcomes;
  std::size_t records = 0, clean = 0, exact = 0, ambiguous = 0, false_alarms = 0, extra = 0, missed = 0;
  /// rows: the true effects (and "none" for a clean record), columns: the named ones ("none"
  /// when nothing is named); a record adds one count per (true, named) pair.
  std::vector<std::string> labels;
  std::vector<std::vector<std::size_t>> confusion;
  double seconds = 0.0;
};

/// Diagnoses every case against `model` on `threads` threads.
SuiteSummary run_suite(const Table& model, const std::vector<SuiteCase>& cases, const DiagnoseOptions& options,
                       std::size_t threads);

/// The summary as text: rates, the confusion matrix, every record that was not exact.
std::string format_suite(const SuiteSummary& summary, const std::vector<SuiteCase>& cases);

}  // namespace auger::diagnosis
