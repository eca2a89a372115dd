#pragma once
/// Calibration on the conveyor itself: keys of a periodic-section scenario's [material] (one to
/// four: wall or trough friction, sliding or rolling friction, density, ...) searched within
/// stated bounds until the section's flow and power match measured values at one or more
/// speeds (reference/screw-conveyor-methods.md, section 8.1: verify a bulk calibration on the
/// screw itself at two speeds). Bulk targets (the heap's angle of repose, a container's bulk
/// density) may be fitted in the same search, run on the scenario's material as it stands at each
/// point, so that the conveyor's fit cannot drift away from the bulk tests. Checks are targets the
/// search never sees: the best point is run at their speeds afterwards, and their misfit says
/// how well the fit carries over.
///
/// The misfit of a run against a target is the sum over Q and P of r^2 / (tol^2 + se^2), r
/// and se relative to the target, and over the bulk targets (v - target)^2 / (tol^2 + se^2) in
/// their own units: a match within the tolerance counts about 1 per channel. The
/// search is a compass search in each parameter's range scaled to [0, 1] (Kolda, Lewis and
/// Torczon 2003): try a step up and down along each parameter in turn, move to the first point
/// that lowers the misfit, halve the step when none does. Every run is kept in a journal, so a
/// stopped calibration goes on where it was and one that is run again costs nothing.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "auger/dem/calibration/calibrate.hpp"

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

/// A bulk test of the scenario's material at each point: the heap test's angle of repose (on a
/// bed of the material, the tube frictionless, heap_test.hpp) or the bulk density in a
/// container's core (the trough's wall pair on its floor and side, calibrate.hpp).
struct BulkTarget {
  enum class Test : std::uint8_t { kAngleOfRepose, kBulkDensity } test = Test::kAngleOfRepose;
  double value = 0.0;      ///< deg or kg/m3
  double tolerance = 0.0;  ///< in the same unit: a match within it counts about 1
  AngleMeasure measure = AngleMeasure::kCone;  ///< which heap angle (calibrate.hpp)
  std::size_t particles = 1000;
  std::size_t seeds = 1;   ///< runs averaged (seeds 1 .. seeds); their spread gives the error
};

/// A bulk test's mean over its seeds and the standard error of that mean (0 for one seed).
struct BulkResult {
  double value = 0.0, se = 0.0;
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
  std::vector<BulkTarget> bulk_targets; ///< fitted too ([[bulk_target]])
  std::vector<ConveyorTarget> checks;   ///< held out: run at the best point only
};

/// Reads a calibration file ([calibration], [[parameter]], [[target]], [[bulk_target]],
/// [[check]]). Throws
/// std::runtime_error naming the file, the line and the key.
ConveyorCalibrationSpec load_conveyor_calibration(const std::string& path);

/// One run's flow and power (P for the calibration's L_m) with their standard errors.
struct SectionResult {
  double Q_tph = 0.0, Q_se_tph = 0.0;
  double P_kW = 0.0, P_se_kW = 0.0;
};

/// Runs the scenario with the parameters at `values` at the target's speed.
using SectionEvaluator = std::function<SectionResult(const std::vector<double>& values, const ConveyorTarget& target)>;
/// Runs a bulk test on the scenario's material with the parameters at `values`.
using BulkEvaluator = std::function<BulkResult(const std::vector<double>& values, const BulkTarget& target)>;

struct CalibrationPoint {
  std::vector<double> values;           ///< one per parameter
  std::vector<SectionResult> results;   ///< one per target
  std::vector<BulkResult> bulk;         ///< one per bulk target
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
double bulk_misfit(const std::vector<BulkTarget>& targets, const std::vector<BulkResult>& results);

/// A bulk target's name in reports ("angle of repose (cone)", "bulk density").
std::string bulk_target_name(const BulkTarget& t);

/// The search. `progress` (may be empty) hears of every point. Throws std::invalid_argument on
/// a bad spec (no parameter or target, bounds in the wrong order, a start outside them, bulk
/// targets without a bulk evaluator).
ConveyorCalibrationResult calibrate_conveyor(const ConveyorCalibrationSpec& spec, const SectionEvaluator& eval,
                                             const BulkEvaluator& bulk_eval = {},
                                             const std::function<void(const CalibrationPoint&)>& progress = {});

/// The evaluator that runs the scenario (run_periodic_section) with the journal `journal`:
/// a CSV of every run, read first, so that a run already made is not made again.
SectionEvaluator section_evaluator(const ConveyorCalibrationSpec& spec, const std::string& journal,
                                   std::ostream& progress);

/// The evaluator that runs the bulk tests on the scenario's material (its particle, its
/// particle pair and its trough's pair), journaled in `journal` keyed by that material, so a
/// point that leaves the material as it was (a flight friction, say) reuses the run.
BulkEvaluator bulk_evaluator(const ConveyorCalibrationSpec& spec, const std::string& journal, std::ostream& progress);

}  // namespace auger::dem
