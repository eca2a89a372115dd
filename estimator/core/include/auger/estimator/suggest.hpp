#pragma once
/// Speed suggestion: the speed that delivers a required flow with the least specific energy.
/// No heap, no exceptions: the controller runs it too.
#include <cstddef>

#include "auger/estimator/efficiency.hpp"
#include "auger/estimator/estimator.hpp"

namespace auger {

/// Uniform speed samples of the search (plus the end points); see suggest_speed().
constexpr std::size_t kSuggestSamples = 128;

struct SpeedSuggestion {
  double speed_rad_s = 0.0;
  double flow_kg_s = 0.0;
  double power_W = 0.0;
  double specific_energy_J_per_kg = 0.0;  ///< P / Q
  /// The most the conveyor delivers within the limits, and where (filled in every case).
  double max_flow_kg_s = 0.0;
  double max_flow_speed_rad_s = 0.0;
};

/// Searches speeds in [min_speed_rad_s, max_speed_rad_s] (clipped to the table's speed axis)
/// at the geometry of `geometry` (its speed is ignored; its extra axes and effect inputs are
/// used) for the least specific energy P/Q among speeds whose flow is at least
/// `required_flow_kg_s`. Predictions include the model's effects.
///
/// Method: kSuggestSamples + 1 uniform samples; where the flow crosses the requirement between
/// two samples, the crossing is found by bisection; the best point is then refined by a
/// golden-section search over the neighbouring sample intervals. For a table without effects,
/// Q and P are piecewise linear in n, so P/Q is monotonic between grid speeds and the optimum
/// is a grid speed, a crossing or an end of the range, which this finds to about 1e-9 of the
/// range. Among speeds whose specific energy is equal within 1e-9 (relative), the lowest speed
/// wins (less wear for the same energy).
///
/// Returns kOk with `out` filled; kUnreachable when no speed delivers the flow (then `out`
/// holds the point of most flow, also in max_flow_*); kOutOfRange when the geometry lies
/// outside the table or the speed limits miss the table's speed range; kBadArgument for a
/// null pointer, an estimator not opened, min > max or a non-finite or negative requirement.
/// Cost: about kSuggestSamples + 200 predictions.
Status suggest_speed(const Estimator& estimator, const Query& geometry, double required_flow_kg_s,
                     double min_speed_rad_s, double max_speed_rad_s, SpeedSuggestion* out);

}  // namespace auger
