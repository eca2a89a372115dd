// Ratio of two series' means (power over flow: energy per tonne) with its standard error:
// against cases worked by hand and against the spread of many independent runs.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "auger/dem/measure/measure.hpp"

using namespace auger::dem;

TEST_CASE("ratio of means: a constant denominator gives the numerator's batch-mean error over it") {
  // Batch means of num 2, 4, 6, 8 over den 2: ratio 2.5, se = sd(1, 2, 3, 4) / sqrt(4).
  std::vector<double> num, den;
  for (int b = 1; b <= 4; ++b)
    for (int k = 0; k < 5; ++k) {
      num.push_back(2.0 * b + (k - 2) * 0.1);
      den.push_back(2.0);
    }
  const SeriesStats r = ratio_of_means(num, den, 4);
  CHECK(r.mean == doctest::Approx(2.5));
  CHECK(r.stderr_ == doctest::Approx(std::sqrt(5.0 / 3.0) / 2.0));
  CHECK(r.batches == 4);
}

TEST_CASE("ratio of means: a numerator proportional to the denominator has no error") {
  // Flow surging, power following it exactly: the energy per tonne is known exactly. An error
  // formula without the covariance would report 6.2 % here.
  std::vector<double> num, den;
  for (int i = 0; i < 80; ++i) {
    const double q = 1.0 + 0.3 * std::sin(0.37 * i);
    den.push_back(q);
    num.push_back(0.25 * q);
  }
  const SeriesStats r = ratio_of_means(num, den, 8);
  CHECK(r.mean == doctest::Approx(0.25));
  CHECK(r.stderr_ < 1e-12);
}

TEST_CASE("ratio of means: the reported error is the spread over independent runs") {
  // Power correlated with flow (rho 0.8), 64 samples a run, 8 batches; 2000 runs.
  std::mt19937 rng(7);
  std::normal_distribution<double> z(0.0, 1.0);
  const int runs = 2000;
  double sum = 0.0, sum2 = 0.0, se_sum = 0.0;
  for (int run = 0; run < runs; ++run) {
    std::vector<double> p, q;
    for (int i = 0; i < 64; ++i) {
      const double z1 = z(rng), z2 = z(rng);
      q.push_back(1.0 + 0.1 * z1);
      p.push_back(2.0 + 0.15 * (0.8 * z1 + 0.6 * z2));
    }
    const SeriesStats r = ratio_of_means(p, q, 8);
    sum += r.mean;
    sum2 += r.mean * r.mean;
    se_sum += r.stderr_;
  }
  const double mean = sum / runs, spread = std::sqrt(sum2 / runs - mean * mean), se = se_sum / runs;
  CHECK(mean == doctest::Approx(2.0).epsilon(0.002));
  // The true spread: var(P/Q) ~ (0.15^2 - 2*2*0.8*0.15*0.1 + 4*0.01) / 64.
  const double expected = std::sqrt((0.0225 - 0.048 + 0.04) / 64.0);
  CHECK(spread == doctest::Approx(expected).epsilon(0.06));
  // Batch means of 8 give the error to about a quarter in one run; over many runs the mean
  // reported error is the spread (to the bias of sqrt of a variance estimate, a few percent).
  CHECK(se == doctest::Approx(spread).epsilon(0.1));
}

TEST_CASE("ratio of means: bad input is refused") {
  CHECK_THROWS_AS(ratio_of_means({}, {}, 4), std::invalid_argument);
  CHECK_THROWS_AS(ratio_of_means({1.0, 2.0}, {1.0}, 2), std::invalid_argument);
  CHECK(std::isnan(ratio_of_means({1.0, 2.0}, {0.0, 0.0}, 2).mean));
}
