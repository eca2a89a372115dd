#pragma once
/// Time series and their statistics: batch means for the standard error of a mean.
#include <cstddef>
#include <vector>

namespace auger::dem {

/// Mean, standard deviation and standard error (from batch means) of a series.
struct SeriesStats {
  double mean = 0.0;
  double stddev = 0.0;   ///< of the samples
  double stderr_ = 0.0;  ///< of the mean, from the spread of batch means; 0 with < 2 batches
  std::size_t batches = 0;
};

/// Statistics of `samples` split into `batches` consecutive batches of equal length (the rest
/// dropped at the end). batches < 2 gives stderr_ = 0. Throws std::invalid_argument on empty input.
SeriesStats batch_means(const std::vector<double>& samples, std::size_t batches);

}  // namespace auger::dem
