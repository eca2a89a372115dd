// Min/max-per-bucket downsampling of the plant page: bounds, extremes kept, order, gaps, range.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "auger/logger/web/downsample.hpp"

using namespace auger::logger::web;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

void make(std::size_t n, double dt, std::vector<double>* t, std::vector<double>* v) {
  t->resize(n);
  v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    (*t)[i] = 1000.0 + static_cast<double>(i) * dt;
    (*v)[i] = std::sin(static_cast<double>(i) * 0.001) + 0.1 * std::sin(static_cast<double>(i) * 0.37);
  }
}
}  // namespace

TEST_CASE("few points come back unchanged") {
  const std::vector<double> t{1, 2, 3, 4}, v{10, 11, 9, 12};
  const auto out = downsample_minmax(t, v, 0, 10, 100);
  REQUIRE(out.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(out[i].t_s == t[i]);
    CHECK(out[i].v == v[i]);
  }
}

TEST_CASE("a day at 10 Hz becomes at most max_points, extremes and order kept") {
  std::vector<double> t, v;
  make(864000, 0.1, &t, &v);
  v[123456] = 50.0;   // a spike
  v[654321] = -50.0;  // a dip
  for (std::size_t max_points : {2u, 3u, 100u, 1000u, 4000u}) {
    const auto out = downsample_minmax(t, v, t.front(), t.back(), max_points);
    CHECK(out.size() <= max_points);
    CHECK(finite_points(out) >= max_points / 2);
    CHECK(std::is_sorted(out.begin(), out.end(), [](const SeriesPoint& a, const SeriesPoint& b) { return a.t_s < b.t_s; }));
    double hi = -1e9, lo = 1e9;
    for (const SeriesPoint& p : out) {
      hi = std::max(hi, p.v);
      lo = std::min(lo, p.v);
    }
    CHECK(hi == 50.0);
    CHECK(lo == -50.0);
  }
}

TEST_CASE("every output point is a stored sample") {
  std::vector<double> t, v;
  make(10000, 0.1, &t, &v);
  const auto out = downsample_minmax(t, v, t.front(), t.back(), 200);
  for (const SeriesPoint& p : out) {
    const auto it = std::lower_bound(t.begin(), t.end(), p.t_s);
    REQUIRE(it != t.end());
    CHECK(*it == p.t_s);
    CHECK(v[static_cast<std::size_t>(it - t.begin())] == p.v);
  }
}

TEST_CASE("the range limits the points") {
  std::vector<double> t, v;
  make(1000, 1.0, &t, &v);  // t = 1000 .. 1999
  const auto out = downsample_minmax(t, v, 1100.0, 1199.0, 1000);
  REQUIRE(out.size() == 100);
  CHECK(out.front().t_s == 1100.0);
  CHECK(out.back().t_s == 1199.0);
  CHECK(downsample_minmax(t, v, 5000.0, 6000.0, 100).empty());
  CHECK(downsample_minmax({}, {}, 0.0, 1.0, 100).empty());
}

TEST_CASE("missing values become one gap, never a point") {
  const std::vector<double> t{1, 2, 3, 4, 5, 6}, v{1, kNaN, kNaN, 4, 5, kNaN};
  const auto out = downsample_minmax(t, v, 0, 10, 100);
  REQUIRE(out.size() == 4);  // 1, gap, 4, 5 (a trailing gap is dropped)
  CHECK(out[0].v == 1);
  CHECK(std::isnan(out[1].v));
  CHECK(out[2].v == 4);
  CHECK(finite_points(out) == 3);

  // Bucketed: an empty stretch in the middle shows as a gap.
  std::vector<double> tb, vb;
  make(20000, 0.1, &tb, &vb);
  for (std::size_t i = 8000; i < 12000; ++i) vb[i] = kNaN;
  const auto coarse = downsample_minmax(tb, vb, tb.front(), tb.back(), 100);
  CHECK(coarse.size() <= 100);
  bool gap = false;
  for (const SeriesPoint& p : coarse) gap = gap || std::isnan(p.v);
  CHECK(gap);
  const auto all_missing = downsample_minmax({1, 2, 3}, {kNaN, kNaN, kNaN}, 0, 10, 100);
  CHECK(all_missing.empty());
}
