// `auger bench-predict`'s timing loop (predict_bench.hpp): every query predicted per pass, each
// pass timed, the median taken. A benchmark, never a test.
#include "auger/estimator/predict_bench.hpp"

#include <algorithm>
#include <chrono>

namespace auger {

PredictBenchResult time_predictions(const Estimator& estimator, const std::vector<Query>& queries,
                                    std::size_t repeats) {
  PredictBenchResult result;
  result.predictions = queries.size();
  for (std::size_t r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    double sum = 0.0;
    for (const Query& q : queries) {
      Prediction p;
      if (estimator.predict(q, OutOfRange::kClamp, &p) == Status::kOk) sum += p.flow_kg_s;
    }
    const auto stop = std::chrono::steady_clock::now();
    result.checksum += sum;
    const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
    result.ns_per_prediction.push_back(queries.empty() ? 0.0 : ns / static_cast<double>(queries.size()));
  }
  std::vector<double> sorted = result.ns_per_prediction;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) {
    const std::size_t n = sorted.size();
    result.median_ns = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  }
  return result;
}

}  // namespace auger
