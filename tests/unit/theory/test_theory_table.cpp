// A theory as a table: grid, channels, provenance, file round trip, and the estimator on it.
#include <doctest/doctest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/units.hpp"

using namespace auger;

namespace {

TheoryParams corrected_basic() {
  TheoryParams p;
  p.method = TheoryMethod::kBasic;
  p.psi = 0.9;
  p.c0 = 5.5;
  return p;
}

}  // namespace

TEST_CASE("grid, channels and metadata of a theory table") {
  TheoryParams p;
  p.method = TheoryMethod::kCema;
  // Axes given out of order and with a duplicate: sorted and made unique.
  const Table t = make_theory_table(p, {200, 150}, {60}, {100, 150, 200, 150}, {20, 30, 40, 50, 60, 70, 80});
  REQUIRE(t.axes.size() == 4);
  CHECK(t.axes[0].values == std::vector<double>{150, 200});
  CHECK(t.axes[2].values == std::vector<double>{100, 150, 200});
  CHECK(t.point_count() == 2 * 1 * 3 * 7);
  const std::vector<std::string> expect = {"Q_tph", "P_kW", "P_friction_kW", "P_material_kW", "P_lift_kW",
                                           "P_shaft_kW", "P_motor_kW", "Fo", "e"};
  REQUIRE(t.channels.size() == expect.size());
  for (std::size_t c = 0; c < expect.size(); ++c) CHECK(t.channels[c].name == expect[c]);
  CHECK(t.meta("L_m") == "4");
  CHECK(t.meta("theory_method") == "cema");
  CHECK(t.meta("source").rfind("theory cema K=0.3 Fm=1.4", 0) == 0);

  // Each grid value is the theory at that point (in the table's units).
  const std::size_t flat = t.flat_index({1, 0, 2, 3});  // D 200, d 60, s 200, n 50
  const TheoryResult r = evaluate_theory(p, 0.2, 0.06, 0.2, rpm_to_rad_s(50));
  CHECK(t.at(flat, 0) == doctest::Approx(kg_s_to_tph(r.flow_kg_s)));
  CHECK(t.at(flat, 1) == doctest::Approx(W_to_kW(r.motor_W)));
  CHECK(t.at(flat, 2) == doctest::Approx(W_to_kW(r.friction_W)));
  CHECK(t.at(flat, 7) == doctest::Approx(r.overload_factor));
  CHECK(t.at(flat, 8) == doctest::Approx(0.88));
}

TEST_CASE("parts per method") {
  TheoryParams p;
  p.method = TheoryMethod::kIso7119;
  const Table t = make_theory_table(p, {160}, {70}, {75}, {20, 70});
  REQUIRE(t.channels.size() == 5);
  CHECK(t.channels[2].name == "P_H_kW");
  CHECK(t.channels[3].name == "P_N_kW");
  // P_kW = P_H + P_N + P_St at every point.
  for (std::size_t i = 0; i < t.point_count(); ++i)
    CHECK(t.at(i, 1) == doctest::Approx(t.at(i, 2) + t.at(i, 3) + t.at(i, 4)));
}

TEST_CASE("the CSV and .augtab files keep the theory exactly, and the estimator reads it") {
  const Table t = make_theory_table(corrected_basic(), {160}, {70}, {75}, {20, 30, 40, 50, 60, 70});
  const std::string csv = std::string(AUGER_BINARY_DIR) + "/test_theory_table.csv";
  const std::string bin = std::string(AUGER_BINARY_DIR) + "/test_theory_table.augtab";
  save_table(t, csv);
  save_table(t, bin);
  for (const std::string& path : {csv, bin}) {
    const Table back = load_table(path);
    CHECK(back.values == t.values);
    CHECK(back.meta("source") == t.meta("source"));
    std::remove(path.c_str());
  }
  // The basic method is linear in n, so interpolating between grid speeds is exact: at 65 rpm
  // the estimator must give the theory's own Q and P.
  const auto blob = encode_augtab(t);
  TableView view;
  REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
  Estimator est;
  REQUIRE(est.open(&view) == Status::kOk);
  Query q;
  q.outer_diameter_m = 0.16;
  q.shaft_diameter_m = 0.07;
  q.pitch_m = 0.075;
  q.speed_rad_s = rpm_to_rad_s(65);
  Prediction pr;
  REQUIRE(est.predict(q, OutOfRange::kRefuse, &pr) == Status::kOk);
  const TheoryResult r = evaluate_theory(corrected_basic(), 0.16, 0.07, 0.075, q.speed_rad_s);
  CHECK(pr.flow_kg_s == doctest::Approx(r.flow_kg_s).epsilon(1e-12));
  CHECK(pr.power_W == doctest::Approx(r.power_W).epsilon(1e-12));
}

TEST_CASE("invalid grids are refused with the point and the field named") {
  TheoryParams p = corrected_basic();
  try {
    make_theory_table(p, {160}, {70, 170}, {75}, {20});
    FAIL("expected an error");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("d_mm=170") != std::string::npos);
    CHECK(what.find("shaft diameter") != std::string::npos);
  }
  CHECK_THROWS_AS(make_theory_table(p, {}, {70}, {75}, {20}), std::invalid_argument);
  p.psi = 2.0;
  CHECK_THROWS_WITH_AS(make_theory_table(p, {160}, {70}, {75}, {20}), doctest::Contains("psi"),
                       std::invalid_argument);
}
