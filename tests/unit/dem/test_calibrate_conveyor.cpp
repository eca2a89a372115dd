// The conveyor calibration's search and what it says about its best point, on models whose
// answer is known: a flow and a power linear in one parameter, two parameters, targets that no
// value can meet together, and bulk targets beside the conveyor's; the bulk tests' evaluator
// against the heap test run directly.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/calibration/calibrate_conveyor.hpp"
#include "auger/dem/calibration/heap_test.hpp"

using namespace auger::dem;

namespace {

ConveyorCalibrationSpec spec_with(std::vector<CalibrationParameter> params, std::vector<ConveyorTarget> targets) {
  ConveyorCalibrationSpec s;
  s.parameters = std::move(params);
  s.targets = std::move(targets);
  s.tolerance = 0.02;
  s.budget = 40;
  s.min_step = 1.0 / 256.0;
  return s;
}

// Flow falls and power rises with the flight friction x; both in proportion to the speed.
SectionResult linear_model(double x, double n_rpm) {
  const double k = n_rpm / 50.0;
  return {k * 5.0 * (1.0 - 0.8 * x), 0.01 * k, k * (0.1 + 0.5 * x), 0.001 * k};
}

}  // namespace

TEST_CASE("calibration: one parameter is found where flow and power both match") {
  // Targets made at x = 0.3: Q 3.8 and P 0.25 at 50 rpm, scaled at 20 rpm.
  auto spec = spec_with({{"wall_friction", 0.1, 0.6, 0.5}},
                        {{20.0, 0.4 * 3.8, 0.4 * 0.25}, {50.0, 3.8, 0.25}});
  spec.checks = {{70.0, 1.4 * 3.8, 1.4 * 0.25}};
  std::size_t calls = 0;
  const auto r = calibrate_conveyor(spec, [&](const std::vector<double>& v, const ConveyorTarget& t) {
    ++calls;
    return linear_model(v[0], t.speed_rpm);
  });
  const double x = r.points[r.best].values[0];
  MESSAGE("x " << x << " after " << r.points.size() << " points: " << r.stop_reason);
  CHECK(r.matched);
  CHECK(std::abs(x - 0.3) < 0.02);
  CHECK(r.points.size() <= spec.budget);
  CHECK(calls == 2 * r.points.size() + 1);  // every point at both speeds, the check once
  CHECK(r.check_misfit < 2.0);
  CHECK(r.conflicts.empty());
}

TEST_CASE("calibration: the uncertainty is where the misfit rises by one") {
  // Flow only, Q = 4 x, target 2 (x = 0.5), tolerance 0.1: misfit = (2 (x - 0.5))^2 / 0.01, so
  // misfit + 1 lies 0.05 from the best point. The search brackets it with its last steps.
  ConveyorCalibrationSpec spec = spec_with({{"friction", 0.0, 1.0, 0.3}}, {{50.0, 2.0, 1.0}});
  spec.tolerance = 0.1;
  spec.min_step = 0.05;
  const auto r = calibrate_conveyor(spec, [](const std::vector<double>& v, const ConveyorTarget&) {
    return SectionResult{4.0 * v[0], 0.0, 1.0, 0.0};
  });
  REQUIRE(r.uncertainty.size() == 1);
  REQUIRE(std::isfinite(r.uncertainty[0]));
  CHECK(r.uncertainty[0] == doctest::Approx(0.05).epsilon(1e-6));
  CHECK(std::abs(r.points[r.best].values[0] - 0.5) <= 0.05 + 1e-12);
}

TEST_CASE("calibration: two parameters, each moving one channel") {
  // Q depends on a only, P on b only: Q = 2 + 4 a, P = 0.1 + b; targets at a = 0.25, b = 0.6.
  auto spec = spec_with({{"trough_friction", 0.0, 1.0, 0.8}, {"wall_friction", 0.0, 1.0, 0.1}}, {{50.0, 3.0, 0.7}});
  const auto r = calibrate_conveyor(spec, [](const std::vector<double>& v, const ConveyorTarget&) {
    return SectionResult{2.0 + 4.0 * v[0], 0.0, 0.1 + v[1], 0.0};
  });
  // Matched within 2 %: |(2 + 4 a) / 3 - 1| <= 0.02 gives |a - 0.25| <= 0.015, |(0.1 + b) / 0.7 - 1| <= 0.02
  // gives |b - 0.6| <= 0.014.
  CHECK(r.matched);
  CHECK(std::abs(r.points[r.best].values[0] - 0.25) <= 0.015 + 1e-12);
  CHECK(std::abs(r.points[r.best].values[1] - 0.6) <= 0.014 + 1e-12);
}

TEST_CASE("calibration: targets that no value meets together are named") {
  // The flow wants x = 0.1 (Q 4.6), the power wants x = 0.5 (P 0.35): the best point meets
  // neither, and the two pull the parameter apart.
  auto spec = spec_with({{"wall_friction", 0.0, 1.0, 0.3}}, {{50.0, 4.6, 0.35}});
  const auto r = calibrate_conveyor(spec, [](const std::vector<double>& v, const ConveyorTarget& t) {
    return linear_model(v[0], t.speed_rpm);
  });
  CHECK_FALSE(r.matched);
  REQUIRE(r.conflicts.size() == 1);
  CHECK(r.conflicts[0].find("to meet P at 50 rpm, wall_friction must rise; to meet Q at 50 rpm, it must fall") !=
        std::string::npos);
  const double x = r.points[r.best].values[0];
  CHECK(x > 0.1);
  CHECK(x < 0.5);
}

TEST_CASE("calibration: the budget bounds the runs, and bad specs are refused") {
  auto spec = spec_with({{"wall_friction", 0.1, 0.6, 0.6}}, {{50.0, 3.8, 0.25}});
  spec.budget = 3;
  const auto r = calibrate_conveyor(spec, [](const std::vector<double>& v, const ConveyorTarget& t) {
    return linear_model(v[0], t.speed_rpm);
  });
  CHECK(r.points.size() == 3);
  CHECK(r.stop_reason.find("budget") != std::string::npos);
  auto bad = spec_with({{"wall_friction", 0.6, 0.1, 0.3}}, {{50.0, 3.8, 0.25}});
  CHECK_THROWS_AS(calibrate_conveyor(bad, {}), std::invalid_argument);
  bad = spec_with({}, {{50.0, 3.8, 0.25}});
  CHECK_THROWS_AS(calibrate_conveyor(bad, {}), std::invalid_argument);
  bad = spec_with({{"wall_friction", 0.1, 0.6, 0.3}}, {{50.0, 3.8, 0.25}});
  bad.budget = 0;
  CHECK_THROWS_AS(calibrate_conveyor(bad, {}), std::invalid_argument);
}

TEST_CASE("calibration: a bulk target fitted beside the conveyor's own") {
  // Q and P depend on the flights' friction x only (linear_model, targets at x = 0.3), the heap
  // angle on the rolling friction y only: 20 + 30 y deg, target 35 +- 0.5 (y = 0.5 +- 0.017).
  auto spec = spec_with({{"wall_friction", 0.1, 0.6, 0.5}, {"rolling_friction", 0.0, 1.0, 0.9}},
                        {{20.0, 0.4 * 3.8, 0.4 * 0.25}, {50.0, 3.8, 0.25}});
  BulkTarget heap;
  heap.value = 35.0;
  heap.tolerance = 0.5;
  spec.bulk_targets = {heap};
  std::size_t bulk_calls = 0;
  const auto r = calibrate_conveyor(
      spec, [](const std::vector<double>& v, const ConveyorTarget& t) { return linear_model(v[0], t.speed_rpm); },
      [&](const std::vector<double>& v, const BulkTarget&) {
        ++bulk_calls;
        return BulkResult{20.0 + 30.0 * v[1], 0.1};
      });
  const CalibrationPoint& best = r.points[r.best];
  MESSAGE("x " << best.values[0] << ", y " << best.values[1] << " after " << r.points.size() << " points");
  CHECK(r.matched);
  CHECK(std::abs(best.values[0] - 0.3) < 0.02);
  CHECK(std::abs(best.values[1] - 0.5) <= 0.5 / 30.0 + 1e-12);
  REQUIRE(best.bulk.size() == 1);
  CHECK(std::abs(best.bulk[0].value - 35.0) <= 0.5);
  CHECK(bulk_calls == r.points.size());
  // The misfit holds the bulk channel: (v - target)^2 / (tol^2 + se^2).
  CHECK(bulk_misfit({heap}, {{36.0, 0.0}}) == doctest::Approx(4.0));
  CHECK(bulk_misfit({heap}, {{36.0, 0.5}}) == doctest::Approx(2.0));
}

TEST_CASE("calibration: a bulk target that pulls against the conveyor is named") {
  // One parameter, the rolling friction: the power wants it high (P = 0.1 + 0.5 x, target 0.35:
  // x = 0.5), the heap angle wants it low (20 + 30 x, target 23: x = 0.1).
  auto spec = spec_with({{"rolling_friction", 0.0, 1.0, 0.3}}, {{50.0, 5.0, 0.35}});
  BulkTarget heap;
  heap.value = 23.0;
  heap.tolerance = 0.5;
  spec.bulk_targets = {heap};
  const auto r = calibrate_conveyor(
      spec, [](const std::vector<double>& v, const ConveyorTarget&) { return SectionResult{5.0, 0.0, 0.1 + 0.5 * v[0], 0.0}; },
      [](const std::vector<double>& v, const BulkTarget&) { return BulkResult{20.0 + 30.0 * v[0], 0.0}; });
  CHECK_FALSE(r.matched);
  REQUIRE(r.conflicts.size() == 1);
  CHECK(r.conflicts[0].find("to meet P at 50 rpm, rolling_friction must rise; to meet angle of repose (cone), it must fall") !=
        std::string::npos);
  // Bulk targets without an evaluator are refused.
  CHECK_THROWS_AS(calibrate_conveyor(spec, [](const std::vector<double>&, const ConveyorTarget&) { return SectionResult{}; }),
                  std::invalid_argument);
}

TEST_CASE("bulk evaluator: the heap test on the scenario's material, journaled by that material") {
  const std::string dir = std::string(AUGER_BINARY_DIR);
  const std::string scen = dir + "/bulk_scenario.toml", journal = dir + "/bulk.journal.csv";
  std::ofstream(scen) << "[case]\nkind = \"periodic_section\"\nD_mm = 100\nd_mm = 40\ns_mm = 60\n[material]\n"
                         "friction = 0.5\nrolling_friction = 0.3\nradius_m = 0.004\ntrough_friction = 0.52\n[run]\nthreads = 1\n";
  std::remove(journal.c_str());
  ConveyorCalibrationSpec spec;
  spec.scenario = scen;
  spec.parameters = {{"wall_friction", 0.1, 0.6, 0.3}};
  BulkTarget heap;
  heap.value = 30.0;
  heap.tolerance = 1.0;
  heap.particles = 300;
  std::ostringstream progress;
  const BulkResult a = bulk_evaluator(spec, journal, progress)({0.3}, heap);
  // The same test run directly on the scenario's particle and pair, on a bed of the material.
  HeapTestConfig h;
  h.radius_m = 0.004;
  h.particle_particle.friction = 0.5;
  h.particle_particle.rolling_friction = 0.3;
  h.particle_floor = h.particle_particle;
  h.particles = 300;
  h.seed = 1;
  const HeapTestResult direct = run_heap_test(h);
  CHECK(a.value == direct.angle_cone_deg);
  CHECK(a.se == 0.0);
  // Another flight friction leaves the material as it was (the trough has its own pair): the
  // journal answers, nothing runs.
  std::ostringstream again;
  const BulkResult b = bulk_evaluator(spec, journal, again)({0.5}, heap);
  CHECK(b.value == a.value);
  CHECK(again.str().find("test:") == std::string::npos);
  CHECK(progress.str().find("angle of repose (cone) test: 300 spheres") != std::string::npos);
  std::remove(journal.c_str());
  std::remove(scen.c_str());
}

TEST_CASE("calibration file: values read, mistakes named with file and line") {
  const std::string dir = std::string(AUGER_BINARY_DIR);
  const std::string scen = dir + "/calib_scenario.toml", path = dir + "/calib.toml";
  std::ofstream(scen) << "[case]\nkind = \"periodic_section\"\nD_mm = 100\nd_mm = 40\ns_mm = 60\n[material]\n"
                         "friction = 0.5\n";
  std::ofstream(path) << "[calibration]\nscenario = \"calib_scenario.toml\"\nL_m = 2\nbudget = 5\n"
                         "[[parameter]]\nkey = \"wall_friction\"\nmin = 0.1\nmax = 0.6\n"
                         "[[target]]\nspeed_rpm = 50\nQ_tph = 4.3\nP_kW = 0.26\n"
                         "[[check]]\nspeed_rpm = 20\nQ_tph = 1.7\nP_kW = 0.1\n";
  const ConveyorCalibrationSpec s = load_conveyor_calibration(path);
  CHECK(s.scenario == scen);
  CHECK(s.length_m == 2.0);
  CHECK(s.budget == 5);
  REQUIRE(s.parameters.size() == 1);
  CHECK(s.parameters[0].start == doctest::Approx(0.35));
  CHECK(s.targets.size() == 1);
  CHECK(s.checks.size() == 1);
  // A key the scenario's [material] does not know is refused with the scenario's name.
  std::ofstream(path) << "[calibration]\nscenario = \"calib_scenario.toml\"\n"
                         "[[parameter]]\nkey = \"wall_fricton\"\nmin = 0.1\nmax = 0.6\n"
                         "[[target]]\nspeed_rpm = 50\nQ_tph = 4.3\nP_kW = 0.26\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("wall_fricton"), std::runtime_error);
  std::ofstream(path) << "[calibration]\nscenario = \"calib_scenario.toml\"\n"
                         "[[parameter]]\nkey = \"wall_friction\"\nmin = 0.6\nmax = 0.1\n"
                         "[[target]]\nspeed_rpm = 50\nQ_tph = 4.3\nP_kW = 0.26\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("calib.toml:6"), std::runtime_error);
  std::ofstream(path) << "[calibration]\nscenario = \"calib_scenario.toml\"\n"
                         "[[parameter]]\nkey = \"wall_friction\"\nmin = 0.1\nmax = 0.6\n"
                         "[[target]]\nspeed_rpm = 50\nQ_tph = -4.3\nP_kW = 0.26\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("Q_tph"), std::runtime_error);
  // Bulk targets: an angle (cone by default, 1 deg), a bulk density (2 % by default), and their mistakes.
  std::ofstream(path) << "[calibration]\nscenario = \"calib_scenario.toml\"\n"
                         "[[parameter]]\nkey = \"rolling_friction\"\nmin = 0.1\nmax = 0.9\n"
                         "[[target]]\nspeed_rpm = 50\nQ_tph = 4.3\nP_kW = 0.26\n"
                         "[[bulk_target]]\nangle_deg = 36.2\nmeasure = \"line\"\nseeds = 2\n"
                         "[[bulk_target]]\nbulk_density_kg_m3 = 1050\n";
  const ConveyorCalibrationSpec b = load_conveyor_calibration(path);
  REQUIRE(b.bulk_targets.size() == 2);
  CHECK(b.bulk_targets[0].test == BulkTarget::Test::kAngleOfRepose);
  CHECK(b.bulk_targets[0].measure == AngleMeasure::kLine);
  CHECK(b.bulk_targets[0].tolerance == 1.0);
  CHECK(b.bulk_targets[0].seeds == 2);
  CHECK(b.bulk_targets[0].particles == 1000);
  CHECK(b.bulk_targets[1].test == BulkTarget::Test::kBulkDensity);
  CHECK(b.bulk_targets[1].tolerance == doctest::Approx(21.0));
  CHECK(b.bulk_targets[1].particles == 1500);
  const std::string head = "[calibration]\nscenario = \"calib_scenario.toml\"\n"
                           "[[parameter]]\nkey = \"rolling_friction\"\nmin = 0.1\nmax = 0.9\n"
                           "[[target]]\nspeed_rpm = 50\nQ_tph = 4.3\nP_kW = 0.26\n";
  std::ofstream(path) << head << "[[bulk_target]]\nangle_deg = 36.2\nbulk_density_kg_m3 = 1050\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("calib.toml:12"), std::runtime_error);
  std::ofstream(path) << head << "[[bulk_target]]\nangle_deg = 36.2\ntolerance_kg_m3 = 10\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("tolerance_kg_m3"), std::runtime_error);
  std::ofstream(path) << head << "[[bulk_target]]\nangle_deg = 95\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("below 90"), std::runtime_error);
  std::ofstream(path) << head << "[[bulk_target]]\nbulk_density_kg_m3 = 1050\nparticles = 1e6\n";
  CHECK_THROWS_AS(load_conveyor_calibration(path), std::runtime_error);
  std::ofstream(path) << head << "[[bulk_target]]\nbulk_densty_kg_m3 = 1050\n";
  CHECK_THROWS_WITH_AS(load_conveyor_calibration(path), doctest::Contains("bulk_densty_kg_m3"), std::runtime_error);
  std::remove(path.c_str());
  std::remove(scen.c_str());
}
