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

/// The ratio of two series' means (mean = mean(num) / mean(den), as power over flow gives the
/// energy per mass) and its standard error by the delta method over the same batches, with the
/// covariance of the two batch means: se^2 = (var_n - 2 R cov + R^2 var_d) / (k mean_d^2). Power
/// and flow rise and fall together in a conveyor's surges, so leaving the covariance out would
/// overstate the error. stddev is 0 (a ratio of samples means nothing here); stderr_ is 0 with
/// < 2 batches. Throws std::invalid_argument on empty or unequal input; a zero mean of den
/// gives NaN.
SeriesStats ratio_of_means(const std::vector<double>& num, const std::vector<double>& den, std::size_t batches);

}  // namespace auger::dem
