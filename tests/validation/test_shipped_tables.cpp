// The shipped DEM tables (tables/*.augtab) against the trends of physics and of the paper's
// Figs. 12-13: flow and power rise with speed at every construction, and across the paper's
// Table 4 constructions with the outer diameter; flow rises with pitch while the energy per
// tonne falls. A change is required beyond twice the combined standard error of the two cells.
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

// Calls step(lo, hi, label) for every pair of neighbouring grid points along the axis (hi one
// grid value further), at every combination of the other axes; returns the number of pairs.
template <class Step>
int for_each_step(const auger::Table& t, const char* axis_name, Step step) {
  const int axis = t.find_axis(axis_name);
  REQUIRE_MESSAGE(axis >= 0, "table has no axis " << axis_name);
  const std::size_t a = static_cast<std::size_t>(axis);
  std::vector<std::size_t> idx(t.axes.size(), 0);
  int steps = 0;
  for (std::size_t point = 0; point < t.point_count(); ++point) {
    std::size_t rest = point;  // row-major: the last axis runs fastest
    for (std::size_t k = t.axes.size(); k-- > 0;) {
      idx[k] = rest % t.axes[k].values.size();
      rest /= t.axes[k].values.size();
    }
    if (idx[a] + 1 >= t.axes[a].values.size()) continue;
    std::vector<std::size_t> next = idx;
    ++next[a];
    const std::string label = std::string(axis_name) + " " + std::to_string(t.axes[a].values[idx[a]]) + " -> " +
                              std::to_string(t.axes[a].values[next[a]]) + " at point " + std::to_string(point);
    step(cell(t, idx), cell(t, next), label);
    ++steps;
  }
  return steps;
}

enum class Rising { kFlowAndPower, kFlowOnly };

// Every step along the axis raises Q, and P unless kFlowOnly, by more than twice the combined
// standard error of the two cells; returns the number of steps checked.
int check_rises_along(const auger::Table& t, const char* axis_name, Rising rising = Rising::kFlowAndPower) {
  return for_each_step(t, axis_name, [&](const Cell& lo, const Cell& hi, const std::string& label) {
    INFO(label << ": Q " << lo.Q << " -> " << hi.Q << " t/h, P " << lo.P << " -> " << hi.P << " kW");
    CHECK(hi.Q - lo.Q > 2.0 * std::hypot(lo.Q_se, hi.Q_se));
    if (rising == Rising::kFlowAndPower) CHECK(hi.P - lo.P > 2.0 * std::hypot(lo.P_se, hi.P_se));
  });
}

// Every step along the axis lowers the energy per tonne P / Q by more than twice its combined
// standard error; returns the number of steps checked.
int check_specific_energy_falls_along(const auger::Table& t, const char* axis_name) {
  auto energy = [](const Cell& c) { return c.P / c.Q; };
  auto energy_se = [&](const Cell& c) { return energy(c) * std::hypot(c.P_se / c.P, c.Q_se / c.Q); };
  return for_each_step(t, axis_name, [&](const Cell& lo, const Cell& hi, const std::string& label) {
    INFO(label << ": P/Q " << energy(lo) << " -> " << energy(hi) << " kWh/t");
    CHECK(energy(lo) - energy(hi) > 2.0 * std::hypot(energy_se(lo), energy_se(hi)));
  });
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

// The six constructions of the paper's Table 4 (D 150 / 200, d 60, s 100 / 150 / 200 mm) at
// 20-80 rpm with the extended model.
TEST_CASE("paper-table4-cement: flow and power rise with speed (Figs. 12-13)") {
  const auger::Table t = shipped("paper-table4-cement.augtab");
  CHECK(check_rises_along(t, "n_rpm") == 2 * 3 * 6);
}

TEST_CASE("paper-table4-cement: flow and power rise with the outer diameter (Figs. 12-13)") {
  const auger::Table t = shipped("paper-table4-cement.augtab");
  CHECK(check_rises_along(t, "D_mm") == 3 * 7);
}

// Fig. 12's rise of flow with pitch holds; Fig. 13's rise of power with pitch does not in a
// trough kept full: the power goes into the bulk dragged against the trough, which a longer
// pitch does not add to, so the energy per tonne falls (the paper's conclusion for pitch).
TEST_CASE("paper-table4-cement: flow rises with pitch, the energy per tonne falls (Fig. 12)") {
  const auger::Table t = shipped("paper-table4-cement.augtab");
  CHECK(check_rises_along(t, "s_mm", Rising::kFlowOnly) == 2 * 2 * 7);
  CHECK(check_specific_energy_falls_along(t, "s_mm") == 2 * 2 * 7);
}
