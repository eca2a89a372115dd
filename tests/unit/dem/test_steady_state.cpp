// Steady-state detection on series whose answer is known: an exponential approach, a drift
// that never ends, stationary noise, and a channel whose mean is zero.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/scenario/conveyor_case.hpp"
#include "auger/dem/measure/steady_state.hpp"

using namespace auger::dem;

namespace {

SteadyStateOptions options() {
  SteadyStateOptions o;
  o.block_s = 0.1;
  o.window_blocks = 10;
  o.rel_tol = 0.02;
  o.min_measure_s = 1.0;
  o.target_rel_se = 0.005;
  o.max_s = 20.0;
  return o;
}

// Feeds blocks of f(t) + noise until the detector is done; returns its result.
template <class F>
SteadyStateResult feed(SteadyStateDetector& det, F f, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  const double b = det.options().block_s;
  for (int k = 1; !det.done(); ++k) {
    const double t = k * b;
    det.add_block(t, {f(t - 0.5 * b) + n(rng)});
  }
  return det.result();
}

}  // namespace

TEST_CASE("steady state: an exponential approach is measured after its transient, at its final value") {
  const double A = 4.0, tau = 0.4;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SteadyStateDetector det(options(), 1);
    const auto r = feed(det, [&](double t) { return A * (1.0 - std::exp(-t / tau)); }, 0.01 * A, seed);
    REQUIRE(r.settled);
    CHECK(r.precise);
    // The window's halves agree to 2 % only once the transient is down to a few percent.
    CHECK(A * std::exp(-r.onset_s / tau) < 0.06 * A);
    CHECK(r.onset_s > 0.5);
    CHECK(r.measure_s >= 1.0 - 1e-9);
    const SeriesStats& s = r.channels[0];
    CHECK(std::abs(s.mean - A) < std::max(4.0 * s.stderr_, 0.01 * A));
    CHECK(s.stderr_ <= 0.005 * std::abs(s.mean));
  }
}

TEST_CASE("steady state: a slow approach hidden by noise at first does not stay in the mean") {
  // Block noise of 5 % hides the trend of a 2 s time constant in the first window; the check
  // of the measured window's halves drops the early part until what is left is flat.
  SteadyStateOptions o = options();
  o.max_s = 60.0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SteadyStateDetector det(o, 1);
    const auto r = feed(det, [](double t) { return 1.0 - std::exp(-t / 2.0); }, 0.05, seed);
    REQUIRE(r.settled);
    CHECK(r.onset_s > 3.0);
    CHECK(std::abs(r.channels[0].mean - 1.0) < 0.03);
  }
}

TEST_CASE("steady state: a drift that never ends is not called steady") {
  SteadyStateOptions o = options();
  o.max_s = 6.0;
  SteadyStateDetector det(o, 1);
  const auto r = feed(det, [](double t) { return 1.0 + 0.2 * t; }, 0.005, 7);
  CHECK_FALSE(r.settled);
  CHECK(r.total_s == doctest::Approx(6.0));
  CHECK(r.describe({"Q"}).find("not steady") != std::string::npos);
}

TEST_CASE("steady state: stationary noise settles at the first full window after the minimum warm-up") {
  SteadyStateOptions o = options();
  o.min_warmup_s = 0.5;
  SteadyStateDetector det(o, 1);
  const auto r = feed(det, [](double) { return 2.0; }, 0.02, 11);
  REQUIRE(r.settled);
  CHECK(r.onset_s >= 0.5 - 1e-9);
  CHECK(r.onset_s <= 1.5);
  CHECK(r.channels[0].mean == doctest::Approx(2.0).epsilon(0.01));
}

TEST_CASE("steady state: a channel with mean zero needs its absolute floors") {
  SteadyStateOptions o = options();
  o.max_s = 5.0;
  {
    SteadyStateDetector det(o, 1);
    const auto r = feed(det, [](double) { return 0.0; }, 0.01, 3);
    CHECK_FALSE(r.precise);  // 0.5 % of zero is never reached
  }
  o.abs_se = {0.005};
  o.abs_tol = {0.01};
  SteadyStateDetector det(o, 1);
  const auto r = feed(det, [](double) { return 0.0; }, 0.01, 3);
  CHECK(r.settled);
  CHECK(r.precise);
  CHECK(r.total_s < 5.0);
}

TEST_CASE("steady state: bad options name the field") {
  SteadyStateOptions o = options();
  o.window_blocks = 5;
  CHECK_THROWS_WITH_AS(SteadyStateDetector(o, 1), doctest::Contains("window_blocks"), std::invalid_argument);
  o = options();
  o.block_s = 0;
  CHECK_THROWS_WITH_AS(SteadyStateDetector(o, 1), doctest::Contains("block_s"), std::invalid_argument);
  o = options();
  o.abs_tol = {0.1, 0.2};
  CHECK_THROWS_WITH_AS(SteadyStateDetector(o, 1), doctest::Contains("abs_tol"), std::invalid_argument);
  SteadyStateDetector det(options(), 2);
  CHECK_THROWS_AS(det.add_block(0.1, {1.0}), std::invalid_argument);
}

TEST_CASE("sweep case runner: the [case] table is checked before anything runs") {
  SweepSpec spec;
  spec.source = "sweep.toml";
  spec.case_kind = "ref160";
  spec.case_toml = "kind = \"ref160\"\nmax_s = 3.0\nblock_s = 0.05\n";
  const ConveyorCase c = read_conveyor_case(spec);
  CHECK(c.steady.max_s == 3.0);
  CHECK(c.steady.block_s == 0.05);

  spec.case_toml = "kind = \"ref160\"\nmax_time = 3.0\n";
  CHECK_THROWS_WITH(read_conveyor_case(spec), doctest::Contains("sweep.toml: [case] max_time is not a known key"));
  spec.case_toml = "kind = \"ref160\"\nwindow_blocks = 3\n";
  CHECK_THROWS_WITH(read_conveyor_case(spec), doctest::Contains("window_blocks"));
  spec.case_toml = "kind = \"ref160\"\nblock_s = \"fast\"\n";
  CHECK_THROWS_WITH(read_conveyor_case(spec), doctest::Contains("block_s must be a number"));
  spec.case_kind = "chute";
  spec.case_toml = "kind = \"chute\"\n";
  CHECK_THROWS_WITH(read_conveyor_case(spec), doctest::Contains("'chute' is not a known case kind"));

  // REF-160 has one geometry: another grid point is refused before the case is built.
  spec.case_kind = "ref160";
  spec.case_toml = "kind = \"ref160\"\n";
  SweepCase other;
  other.D_mm = 200;
  other.d_mm = 60;
  other.s_mm = 100;
  other.n_rpm = 40;
  std::ostringstream progress;
  CHECK_THROWS_WITH(run_conveyor_case(spec, other, progress), doctest::Contains("has one geometry"));
}

TEST_CASE("steady state: the ratio of two channels over the measured window") {
  // Power following the flow's surges exactly: energy per mass 0.3 with no error; the ratio is
  // taken over the measured window only (the transient before it has another ratio).
  SteadyStateDetector det(options(), 2);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.01);
  for (int k = 1; !det.done(); ++k) {
    const double t = 0.1 * k, q = 2.0 * (1.0 - std::exp(-t / 0.3)) + n(rng);
    det.add_block(t, {q, (t < 0.5 ? 0.9 : 0.3) * q});
  }
  const SteadyStateResult r = det.result();
  REQUIRE(r.settled);
  REQUIRE(r.onset_s > 0.5);
  const SeriesStats e = r.ratio(1, 0);
  CHECK(e.mean == doctest::Approx(0.3));
  CHECK(e.stderr_ < 1e-12);
  CHECK(e.mean == doctest::Approx(r.channels[1].mean / r.channels[0].mean));
  CHECK_THROWS_AS(r.ratio(2, 0), std::invalid_argument);
}
