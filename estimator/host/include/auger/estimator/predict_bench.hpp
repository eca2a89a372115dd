#pragma once
/// Timing of predictions, for `auger bench-predict`: a benchmark, never a test.
#include <cstddef>
#include <vector>

#include "auger/estimator/estimator.hpp"

namespace auger {

struct PredictBenchResult {
  std::size_t predictions = 0;      ///< per repeat
  std::vector<double> ns_per_prediction;  ///< one figure per repeat
  double median_ns = 0.0;
  double checksum = 0.0;            ///< sum of flows, so the work cannot be optimised away
};

/// Predicts every query `repeats` times over and times each pass with a steady clock.
PredictBenchResult time_predictions(const Estimator& estimator, const std::vector<Query>& queries,
                                    std::size_t repeats);

}  // namespace auger
