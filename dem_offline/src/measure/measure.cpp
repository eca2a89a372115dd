// Batch-mean statistics of time series (measure.hpp): mean, standard deviation and standard error,
// and a ratio of means (power over flow) whose error keeps the two series' covariance.
#include "auger/dem/measure/measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auger::dem {

namespace {

double mean_of(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

// Means of `batches` consecutive batches of equal length (the rest dropped at the end).
std::vector<double> batch_means_of(const std::vector<double>& x, std::size_t batches) {
  const std::size_t len = x.size() / batches;
  std::vector<double> means(batches, 0.0);
  for (std::size_t b = 0; b < batches; ++b) {
    for (std::size_t k = 0; k < len; ++k) means[b] += x[b * len + k];
    means[b] /= static_cast<double>(len);
  }
  return means;
}

// Sample covariance of two equally long series (the variance when a and b are the same).
double covariance(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = mean_of(a), mb = mean_of(b);
  double c = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) c += (a[i] - ma) * (b[i] - mb);
  return c / static_cast<double>(a.size() - 1);
}

}  // namespace

SeriesStats batch_means(const std::vector<double>& x, std::size_t batches) {
  if (x.empty()) throw std::invalid_argument("batch_means: no samples");
  SeriesStats s;
  s.mean = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.stddev = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
  if (batches > x.size()) batches = x.size();
  s.batches = batches;
  if (batches < 2) return s;
  const std::vector<double> means = batch_means_of(x, batches);
  s.stderr_ = std::sqrt(covariance(means, means) / static_cast<double>(batches));
  return s;
}

SeriesStats ratio_of_means(const std::vector<double>& num, const std::vector<double>& den, std::size_t batches) {
  if (num.empty() || num.size() != den.size())
    throw std::invalid_argument("ratio_of_means: the two series must be non-empty and of equal length");
  SeriesStats s;
  const double mn = mean_of(num), md = mean_of(den);
  if (md == 0.0) {
    s.mean = s.stderr_ = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean = mn / md;
  if (batches > num.size()) batches = num.size();
  s.batches = batches;
  if (batches < 2) return s;
  const std::vector<double> bn = batch_means_of(num, batches), bd = batch_means_of(den, batches);
  const double R = s.mean;
  const double var = covariance(bn, bn) - 2.0 * R * covariance(bn, bd) + R * R * covariance(bd, bd);
  s.stderr_ = std::sqrt(std::max(var, 0.0) / static_cast<double>(batches)) / std::abs(md);
  return s;
}

}  // namespace auger::dem
