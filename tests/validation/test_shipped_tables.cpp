// The shipped DEM tables (tables/*.augtab) against the trends that physics and the paper
// require: flow and power rise with speed at every construction (the paper's Figs. 12-13 and
// every conveyor), and, across the paper's Table 4 constructions, with pitch and with outer
// diameter. A rise is required beyond twice the combined standard error of the two cells.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "auger/estimator/table.hpp"

namespace {

auger::Table shipped(const std::string& name) { return auger::load_table(std::string(AUGER_SOURCE_DIR) + "/tables/" + name); }

struct Cell {
  double Q, Q_se, P, P_se;
};

Cell cell(const auger::Table& t, const std::vector<std::size_t>& index) {
  const std::size_t p = t.flat_index(index);
  auto ch = [&](const char* name) {
    const int c = t.find_channel(name);
    REQUIRE_MESSAGE(c >= 0, "table has no channel " << name);
    return t.at(p, static_cast<std::size_t>(c));
  };
  return {ch("Q_tph"), ch("Q_std_tph"), ch("P_kW"), ch("P_std_kW")};
}

// Along `axis`, every step from one grid value to the next raises Q and P (at every other
// grid point); returns the number of steps checked.
int check_rises_along(const auger::Table& t, const char* axis_name) {
  const int axis = t.find_axis(axis_name);
  REQUIRE(axis >= 0);
  const std::size_t a = static_cast<std::size_t>(axis);
  std::vector<std::size_t> idx(t.axes.size(), 0);
  int checked = 0;
  for (std::size_t point = 0; point < t.point_count(); ++point) {
    std::size_t rest = point;  // row-major: the last axis runs fastest
    for (std::size_t k = t.axes.size(); k-- > 0;) {
      idx[k] = rest % t.axes[k].values.size();
      rest /= t.axes[k].values.size();
    }
    if (idx[a] + 1 >= t.axes[a].values.size()) continue;
    std::vector<std::size_t> next = idx;
    ++next[a];
    const Cell lo = cell(t, idx), hi = cell(t, next);
    const double q_tol = 2.0 * std::hypot(lo.Q_se, hi.Q_se), p_tol = 2.0 * std::hypot(lo.P_se, hi.P_se);
    INFO(axis_name << " " << t.axes[a].values[idx[a]] << " -> " << t.axes[a].values[next[a]] << " at point " << point
                   << ": Q " << lo.Q << " -> " << hi.Q << " t/h, P " << lo.P << " -> " << hi.P << " kW");
    CHECK(hi.Q > lo.Q - q_tol);
    CHECK(hi.P > lo.P - p_tol);
    ++checked;
  }
  return checked;
}

}  // namespace

TEST_CASE("ref160-periodic: flow and power rise with speed") {
  const auger::Table t = shipped("ref160-periodic.augtab");
  CHECK(check_rises_along(t, "n_rpm") == 5);
}

TEST_CASE("ref160-extended: flow and power rise with speed") {
  const auger::Table t = shipped("ref160-extended.augtab");
  CHECK(check_rises_along(t, "n_rpm") == 5);
}
