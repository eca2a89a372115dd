#pragma once
/// Calibration on the conveyor itself: keys of a periodic-section scenario's [material] (one to
/// four: wall or trough friction, sliding or rolling friction, density, ...) searched within
/// stated bounds until the section's flow and power match measured values at one or more
/// speeds (reference/screw-conveyor-methods.md, section 8.1: verify a bulk calibration on the
/// screw itself at two speeds). Checks are targets the search never sees: the best point is
/// run at their speeds afterwards, and their misfit says how well the fit carries over.
///
/// The misfit of a run against a target is the sum over Q and P of r^2 / (tol^2 + se^2), r
/// and se relative to the target: a match within `tolerance` counts about 1 per channel. The
/// search is a compass search in each parameter's range scaled to [0, 1] (Kolda, Lewis and
/// Torczon 2003): try a step up and down along each parameter in turn, move to the first point
/// that lowers the misfit, halve the step when none does. Every run is kept in a journal, so a
/// stopped calibration goes on where it was and one that is run again costs nothing.
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace auger::dem {

struct CalibrationParameter {
  std::string key;  ///< a [material] key of the scenario
  double min = 0.0, max = 0.0, start = 0.0;
};

/// A measured flow and power at one speed (P for the calibration's L_m).
struct ConveyorTarget {
  double speed_rpm = 0.0;
  double Q_tph = 0.0;
  double P_kW = 0.0;
};

struct ConveyorCalibrationSpec {
  std::string source;    ///< the calibration file
  std::string scenario;  ///< a periodic_section scenario file (relative paths: to `source`)
  double length_m = 4.0;     ///< the conveyor length the target powers are for
  double tolerance = 0.05;   ///< relative misfit that counts as a match
  std::size_t budget = 8;    ///< points the search may evaluate (each runs every target speed)
  double start_step = 0.25;  ///< first step, as a fraction of each parameter's range
  double min_step = 1.0 / 64.0;  ///< the search ends when the step falls below this
  int threads = 0;           ///< OpenMP threads per run (0: the scenario's)
  std::vector<CalibrationParameter> parameters;
  std::vector<ConveyorTarget> targets;  ///< what the search fits
  std::vector<ConveyorTarget> checks;   ///< held out: run at the best point only
};

/// Reads a calibration file ([calibration], [[parameter]], [[target]], [[check]]). Throws
/// std::runtime_error naming the file, the line and the key.
ConveyorCalibrationSpec load_conveyor_calibration(const std::string& path);

/// One run's flow and power (P for the calibration's L_m) with their standard errors.
struct SectionResult {
  double Q_tph = 0.0, Q_se_tph = 0.0;
  double P_kW = 0.0, P_se_kW = 0.0;
};

/// Runs the scenario with the parameters at `values` at the target's speed.
using SectionEvaluator = std::function<SectionResult(const std::vector<double>& values, const ConveyorTarget& target)>;

struct CalibrationPoint {
  std::vector<double> values;           ///< one per parameter
  std::vector<SectionResult> results;   ///< one per target
  double misfit = 0.0;
};

struct ConveyorCalibrationResult {
  std::vector<CalibrationPoint> points;  ///< in the order they were evaluated
  std::size_t best = 0;
  std::vector<SectionResult> checks;     ///< the best point at the checks' speeds
  double check_misfit = 0.0;
  /// Per parameter: the half-width over which the misfit rises by 1 (a parabola through the
  /// best point and its nearest neighbours along that parameter); NaN where the search did not
  /// bracket the best point along it or the misfit does not curve up.
  std::vector<double> uncertainty;
  /// Sentences: targets that want a parameter moved in opposite directions at the best point,
  /// both outside the tolerance.
  std::vector<std::string> conflicts;
  bool matched = false;   ///< every target channel within the tolerance at the best point
  std::string stop_reason;
};

/// Misfit of the results against the targets (the sum above).
double conveyor_misfit(const ConveyorCalibrationSpec& spec, const std::vector<ConveyorTarget>& targets,
                       const std::vector<SectionResult>& results);

/// The search. `progress` (may be empty) hears of every point. Throws std::invalid_argument on
/// a bad spec (no parameter or target, bounds in the wrong order, a start outside them).
ConveyorCalibrationResult calibrate_conveyor(const ConveyorCalibrationSpec& spec, const SectionEvaluator& eval,
                                             const std::function<void(const CalibrationPoint&)>& progress = {});

/// Six significant digits: a point is min + u (max - min) with u a binary fraction, whose
/// shortest exact text may carry rounding noise (0.30500000000000005).
std::string six_digits(double value);

/// The evaluator that runs the scenario (run_periodic_section) with the journal `journal`:
/// a CSV of every run, read first, so that a run already made is not made again.
SectionEvaluator section_evaluator(const ConveyorCalibrationSpec& spec, const std::string& journal,
                                   std::ostream& progress);

}  // namespace auger::dem
