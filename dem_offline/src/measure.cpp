#include "auger/dem/measure.hpp"

#include <cmath>
#include <stdexcept>

namespace auger::dem {

SeriesStats batch_means(const std::vector<double>& x, std::size_t batches) {
  if (x.empty()) throw std::invalid_argument("batch_means: no samples");
  SeriesStats s;
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.stddev = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
  if (batches > x.size()) batches = x.size();
  s.batches = batches;
  if (batches < 2) return s;
  const std::size_t len = x.size() / batches;
  std::vector<double> means(batches, 0.0);
  double mm = 0.0;
  for (std::size_t b = 0; b < batches; ++b) {
    for (std::size_t k = 0; k < len; ++k) means[b] += x[b * len + k];
    means[b] /= static_cast<double>(len);
    mm += means[b];
  }
  mm /= static_cast<double>(batches);
  double vb = 0.0;
  for (double m : means) vb += (m - mm) * (m - mm);
  vb /= static_cast<double>(batches - 1);
  s.stderr_ = std::sqrt(vb / static_cast<double>(batches));
  return s;
}

}  // namespace auger::dem
