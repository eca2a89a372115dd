// The calibration search (calibrate.hpp) on synthetic angle functions, and the JSON report's
// keys. No DEM runs: the evaluator is a stub.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "auger/dem/calibration/calibrate.hpp"

using namespace auger::dem;

namespace {

// A stub evaluator from an angle function of (mu, mu_r); counts its calls.
struct Stub {
  double (*angle)(double, double);
  int calls = 0;
  HeapEvaluation operator()(double mu, double mu_r) {
    ++calls;
    HeapEvaluation e;
    e.angle_deg = angle(mu, mu_r);
    e.bulk_density_kg_m3 = 900.0;
    return e;
  }
};

// Monotone and curved in mu_r (saturates like the heap test's angle), rising with mu.
double curved(double mu, double mu_r) { return 10.0 + 40.0 * (1.0 - std::exp(-4.0 * mu_r)) + 20.0 * (mu - 0.5); }
// mu_r alone cannot reach 35.9 deg at mu 0.5 (35 at most): the search must raise mu.
double weak_rolling(double mu, double mu_r) { return 10.0 + 20.0 * mu_r + 30.0 * mu; }

void check_bounds(const SearchResult& r, const SearchOptions& o) {
  for (const HeapEvaluation& e : r.evaluations) {
    CHECK(e.friction >= o.friction_min);
    CHECK(e.friction <= o.friction_max);
    CHECK(e.rolling_friction >= o.rolling_min);
    CHECK(e.rolling_friction <= o.rolling_max);
  }
}

}  // namespace

TEST_CASE("search_angle: finds the root of a monotone angle(mu_r) within the tolerance and budget") {
  SearchOptions o;
  o.target_deg = 35.9;
  o.tolerance_deg = 0.2;
  o.max_evaluations = 12;
  Stub s{curved};
  std::size_t progress_calls = 0;
  const SearchResult r = search_angle(o, std::ref(s), [&](const HeapEvaluation&, std::size_t) { ++progress_calls; });
  const double root = -std::log(1.0 - 25.9 / 40.0) / 4.0;  // curved(0.5, root) = 35.9
  REQUIRE(r.converged);
  CHECK(r.stop_reason.find("tolerance") != std::string::npos);
  const HeapEvaluation& b = r.evaluations[r.best];
  CHECK(std::abs(b.angle_deg - 35.9) <= 0.2);
  CHECK(b.friction == 0.5);
  CHECK(b.rolling_friction == doctest::Approx(root).epsilon(0.02));
  CHECK(r.evaluations.size() <= 12);
  CHECK(static_cast<std::size_t>(s.calls) == r.evaluations.size());
  CHECK(progress_calls == r.evaluations.size());
  CHECK(r.evaluations[0].stage == "grid");
  CHECK(r.evaluations[0].rolling_friction == 0.0);
  CHECK(r.evaluations[2].rolling_friction == 0.5);
  check_bounds(r, o);
  MESSAGE("root " << root << " found as " << b.rolling_friction << " in " << r.evaluations.size() << " evaluations");
}

TEST_CASE("search_angle: stops when the budget is spent") {
  SearchOptions o;
  o.tolerance_deg = 1e-9;
  o.min_bracket = 0.0;
  for (std::size_t budget : {1u, 2u, 4u, 7u}) {
    o.max_evaluations = budget;
    Stub s{curved};
    const SearchResult r = search_angle(o, std::ref(s));
    CAPTURE(budget);
    CHECK(r.evaluations.size() == budget);
    CHECK(s.calls == static_cast<int>(budget));
    CHECK_FALSE(r.converged);
    CHECK(r.stop_reason.find("budget") != std::string::npos);
    check_bounds(r, o);
  }
}

TEST_CASE("search_angle: raises the friction when rolling resistance alone cannot reach the target") {
  SearchOptions o;
  o.tolerance_deg = 0.1;
  o.max_evaluations = 10;
  Stub s{weak_rolling};
  const SearchResult r = search_angle(o, std::ref(s));
  REQUIRE(r.converged);
  const HeapEvaluation& b = r.evaluations[r.best];
  CHECK(b.stage == "friction");
  CHECK(b.rolling_friction == 0.5);  // held at the grid point closest to the target
  CHECK(b.friction == doctest::Approx((35.9 - 20.0) / 30.0).epsilon(0.01));
  check_bounds(r, o);
}

TEST_CASE("search_angle: a target out of reach ends inside the bounds at the closest point") {
  SearchOptions o;
  o.max_evaluations = 10;
  {
    o.target_deg = 80.0;  // weak_rolling tops out at 50 deg (mu 1, mu_r 0.5)
    Stub s{weak_rolling};
    const SearchResult r = search_angle(o, std::ref(s));
    CHECK_FALSE(r.converged);
    CHECK(r.stop_reason.find("reach") != std::string::npos);
    CHECK(r.evaluations.size() == 4);  // the grid and one at the friction bound
    CHECK(r.evaluations[r.best].friction == 1.0);
    CHECK(r.evaluations[r.best].rolling_friction == 0.5);
    check_bounds(r, o);
  }
  {
    o.target_deg = 5.0;  // the least is 13 deg (mu 0.1, mu_r 0)
    Stub s{weak_rolling};
    const SearchResult r = search_angle(o, std::ref(s));
    CHECK_FALSE(r.converged);
    CHECK(r.evaluations[r.best].friction == 0.1);
    CHECK(r.evaluations[r.best].rolling_friction == 0.0);
    check_bounds(r, o);
  }
}

TEST_CASE("search_angle: bad options are refused") {
  Stub s{curved};
  SearchOptions o;
  o.grid = 1;
  CHECK_THROWS_AS(search_angle(o, std::ref(s)), std::invalid_argument);
  o = SearchOptions{};
  o.rolling_max = o.rolling_min;
  CHECK_THROWS_AS(search_angle(o, std::ref(s)), std::invalid_argument);
  o = SearchOptions{};
  o.friction_start = 2.0;
  CHECK_THROWS_AS(search_angle(o, std::ref(s)), std::invalid_argument);
  o = SearchOptions{};
  o.max_evaluations = 0;
  CHECK_THROWS_AS(search_angle(o, std::ref(s)), std::invalid_argument);
  CHECK(s.calls == 0);
}

TEST_CASE("write_calibration_json: every key of the report is there") {
  CalibrationReport r;
  Stub s{curved};
  r.search = search_angle(r.config.search, std::ref(s));
  r.fitted = r.search.evaluations[r.search.best];
  r.has_table3 = true;
  r.table3 = s(0.25, 0.1);
  r.has_fill = true;
  std::ostringstream os;
  write_calibration_json(r, os);
  const std::string j = os.str();
  for (const char* key : {"\"targets\"", "\"angle_deg\"", "\"bulk_density_kg_m3\"", "\"wall_friction\"", "\"options\"",
                          "\"evaluations\"", "\"rolling_friction\"", "\"friction\"", "\"stage\"", "\"converged\"",
                          "\"stop_reason\"", "\"fitted\"", "\"particle_density_for_target_bulk_kg_m3\"", "\"residual\"",
                          "\"bulk_density_fraction\"", "\"table3\"", "\"fill_fitted\"", "\"fill_table3\"",
                          "\"solid_fraction\"", "\"heap_runs\"", "\"wall_s\""}) {
    CAPTURE(key);
    CHECK(j.find(key) != std::string::npos);
  }
  CHECK(j.find("nan") == std::string::npos);
  // It parses, and gives the numbers back exactly; a value that has none is null.
  const nlohmann::json parsed = nlohmann::json::parse(j);
  CHECK(parsed["fitted"]["friction"].get<double>() == r.fitted.friction);
  CHECK(parsed["fitted"]["rolling_friction"].get<double>() == r.fitted.rolling_friction);
  CHECK(parsed["evaluations"].size() == r.search.evaluations.size());
  CHECK(parsed["converged"].get<bool>() == r.search.converged);
  r.wall_s = std::nan("");
  std::ostringstream with_nan;
  write_calibration_json(r, with_nan);
  CHECK(nlohmann::json::parse(with_nan.str())["wall_s"].is_null());
  std::ostringstream md;
  write_calibration_markdown(r, md, "plot.png");
  CHECK(md.str().find("What is left of the mismatch") != std::string::npos);
  CHECK(md.str().find("![angle against mu_r](plot.png)") != std::string::npos);
}
