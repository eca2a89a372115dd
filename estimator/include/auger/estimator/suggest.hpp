#pragma once
/// Speed suggestion: the speed that delivers a required flow with the least specific energy.
/// No heap, no exceptions: the controller runs it too.
#include "auger/estimator/estimator.hpp"

namespace auger {

struct SpeedSuggestion {
  double speed_rad_s = 0.0;
  double flow_kg_s = 0.0;
  double power_W = 0.0;
  double specific_energy_J_per_kg = 0.0;
  /// When the flow is unreachable: the most the conveyor delivers within the limits, and where.
  double max_flow_kg_s = 0.0;
  double max_flow_speed_rad_s = 0.0;
};

/// Searches speeds in [min_speed_rad_s, max_speed_rad_s] (clipped to the table) at the geometry
/// of `geometry` (its speed is ignored) for the least specific energy P/Q among speeds whose
/// flow is at least `required_flow_kg_s`. kUnreachable (with max_flow_* filled) when no speed
/// delivers it.
Status suggest_speed(const Estimator& estimator, const Query& geometry, double required_flow_kg_s,
                     double min_speed_rad_s, double max_speed_rad_s, SpeedSuggestion* out);

}  // namespace auger
