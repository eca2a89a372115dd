// Multilinear interpolation: exact for multilinear functions, refusal and clamping outside.
#include <cmath>
#include <doctest/doctest.h>
#include <random>

#include "auger/estimator/interpolate.hpp"
#include "table_fixtures.hpp"

using namespace auger;

namespace {

struct Loaded {
  std::vector<std::uint8_t> blob;
  TableView view;
  explicit Loaded(const Table& t) : blob(encode_augtab(t)) { REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk); }
};

// Linear in each variable separately (with cross products): multilinear interpolation
// reproduces it exactly anywhere inside the grid.
void multilinear_model(double D, double d, double s, double n, double* Q, double* P) {
  *Q = 1e-6 * D * s * n + 0.01 * d;
  *P = 2.0 + 1e-3 * D * n - 1e-4 * d * s;
}

}  // namespace

TEST_CASE("exact at every grid point and for multilinear functions anywhere inside") {
  const Loaded t(test::make_table({150, 175, 200}, {50, 60, 70}, {75, 100, 150, 200}, {20, 40, 55, 80},
                                  multilinear_model));
  double out[2];
  double p[4] = {175, 60, 150, 55};
  REQUIRE(interpolate(t.view, p, OutOfRange::kRefuse, out) == Status::kOk);
  double Q, P;
  multilinear_model(175, 60, 150, 55, &Q, &P);
  CHECK(out[0] == doctest::Approx(Q).epsilon(1e-12));
  std::mt19937 rng(12345);  // fixed seed: reproducible points
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double q[4] = {150 + 50 * u(rng), 50 + 20 * u(rng), 75 + 125 * u(rng), 20 + 60 * u(rng)};
    REQUIRE(interpolate(t.view, q, OutOfRange::kRefuse, out) == Status::kOk);
    multilinear_model(q[0], q[1], q[2], q[3], &Q, &P);
    CHECK(out[0] == doctest::Approx(Q).epsilon(1e-11));
    CHECK(out[1] == doctest::Approx(P).epsilon(1e-11));
  }
}

TEST_CASE("between grid points a curved function is interpolated along the chord") {
  const Loaded t(test::make_table({160}, {70}, {75}, {20, 40, 80},
                                  [](double, double, double, double n, double* Q, double* P) {
                                    *Q = n * n;
                                    *P = std::sqrt(n);
                                  }));
  double out[2];
  const double p[4] = {160, 70, 75, 50};
  REQUIRE(interpolate(t.view, p, OutOfRange::kRefuse, out) == Status::kOk);
  // n = 50 lies a quarter of the way from 40 to 80.
  CHECK(out[0] == doctest::Approx(0.75 * 1600 + 0.25 * 6400));
  CHECK(out[1] == doctest::Approx(0.75 * std::sqrt(40.0) + 0.25 * std::sqrt(80.0)));
}

TEST_CASE("outside the grid: refused by default, clamped with a report when asked") {
  const Loaded t(test::make_table({150, 200}, {60}, {100, 200}, {20, 80}, test::linear_model));
  double out[2];
  const double p[4] = {150, 60, 100, 90};
  CHECK(interpolate(t.view, p, OutOfRange::kRefuse, out) == Status::kOutOfRange);
  std::uint32_t clamped = 0;
  REQUIRE(interpolate(t.view, p, OutOfRange::kClamp, out, &clamped) == Status::kOk);
  CHECK(clamped == (1u << 3));
  double Q, P;
  test::linear_model(150, 60, 100, 80, &Q, &P);
  CHECK(out[0] == doctest::Approx(Q));
  const double below[4] = {140, 60, 100, 50};
  REQUIRE(interpolate(t.view, below, OutOfRange::kClamp, out, &clamped) == Status::kOk);
  CHECK(clamped == 1u);
}

TEST_CASE("an axis with a single value accepts that value only") {
  const Loaded t(test::make_table({160}, {70}, {75}, {20, 70}, test::linear_model));
  double out[2];
  const double on[4] = {160, 70, 75, 30};
  CHECK(interpolate(t.view, on, OutOfRange::kRefuse, out) == Status::kOk);
  const double off[4] = {161, 70, 75, 30};
  CHECK(interpolate(t.view, off, OutOfRange::kRefuse, out) == Status::kOutOfRange);
  std::uint32_t clamped = 0;
  CHECK(interpolate(t.view, off, OutOfRange::kClamp, out, &clamped) == Status::kOk);
  CHECK(clamped == 1u);
}

TEST_CASE("a fifth axis (fill) is interpolated like the others") {
  Table t = test::make_table({160}, {70}, {75}, {20, 70}, test::linear_model);
  t.axes.push_back({"fill", "", {0.5, 1.0}});
  std::vector<double> values;
  for (std::size_t p = 0; p < 2; ++p)
    for (double fill : {0.5, 1.0}) {
      values.push_back(t.at(p, 0) * fill);
      values.push_back(t.at(p, 1) * fill);
    }
  t.values = values;
  const Loaded l(t);
  double out[2];
  const double p[5] = {160, 70, 75, 70, 0.75};
  REQUIRE(interpolate(l.view, p, OutOfRange::kRefuse, out) == Status::kOk);
  double Q, P;
  test::linear_model(160, 70, 75, 70, &Q, &P);
  CHECK(out[0] == doctest::Approx(0.75 * Q));
}

TEST_CASE("NaN coordinates are an argument error, not a number") {
  const Loaded t(test::make_table({160}, {70}, {75}, {20, 70}, test::linear_model));
  double out[2];
  const double p[4] = {160, 70, 75, std::nan("")};
  CHECK(interpolate(t.view, p, OutOfRange::kClamp, out) == Status::kBadArgument);
}
