#pragma once
// The firmware tests' tables, built from analytic.h with auger::Table (host C++ only): the blob
// generator writes them as C arrays, the differential test builds them in memory.
#include <string>
#include <utility>
#include <vector>

#include "analytic.h"
#include "auger/estimator/table.hpp"

namespace auger_fw_test {

/// One named test table: its C symbol stem and the metadata lines it adds to the base grid.
struct TableSpec {
  const char* name;
  bool with_fill;  ///< adds the axis "fill" (dimensionless) between s_mm and n_rpm
  std::vector<std::pair<std::string, std::string>> metadata;
};

/// Every table the tests use.
inline std::vector<TableSpec> table_specs() {
  return {
      {"base", false, {}},
      {"effects",
       false,
       {{"effect", "scale_gain g=1.1 b_tph=0.2"},
        {"effect", "drive_losses eta=0.8 P0_kW=0.05 k_kW_per_rpm=0.001"}}},
      {"inlet", false, {{"effect", "inlet_limit n_c_rpm=50 beta=0.3"}}},
      {"lag", false, {{"effect", "scale_lag tau_s=2 T_s=1"}}},
      {"lag_long", false, {{"effect", "scale_lag tau_s=60 T_s=0"}}},
      {"conditions",
       false,
       {{"effect", "flight_wear w_per_kh=0.05"},
        {"effect", "hopper_shear c_kW=0.1"},
        {"effect", "material_change t0_s=100 m=1.2"}}},
      {"feed", false, {{"effect", "feed_head h_q=0.2 h_p=0.5"}}},
      {"bad_effect", false, {{"effect", "warp_drive x=1"}}},
      {"density", false, {{"bulk_density_kg_m3", "1000"}}},
      {"bad_density", false, {{"bulk_density_kg_m3", "heavy"}}},
      {"fill", true, {}},
  };
}

/// The analytic grid with the given metadata.
inline auger::Table make_table(const TableSpec& spec) {
  auger::Table t;
  const std::vector<double> D = ANALYTIC_D_MM, ds = ANALYTIC_DS_MM, s = ANALYTIC_S_MM,
                            n = ANALYTIC_N_RPM, fill = ANALYTIC_FILL;
  t.axes.push_back({"D_mm", "mm", D});
  t.axes.push_back({"d_mm", "mm", ds});
  t.axes.push_back({"s_mm", "mm", s});
  if (spec.with_fill) t.axes.push_back({"fill", "", fill});
  t.axes.push_back({"n_rpm", "rpm", n});
  t.channels.push_back({"Q_tph", "tph"});
  t.channels.push_back({"P_kW", "kW"});
  t.metadata.push_back({"source", "tests/firmware analytic model (analytic.h)"});
  t.metadata.push_back({"L_m", "4.0"});
  for (const auto& kv : spec.metadata) t.metadata.push_back(kv);
  const std::vector<double> fills = spec.with_fill ? fill : std::vector<double>{0.45};
  // Row-major over the axes in order, channels innermost.
  for (double Dv : D)
    for (double dv : ds)
      for (double sv : s)
        for (double f : fills)
          for (double nv : n) {
            t.values.push_back(analytic_flow_tph(Dv, dv, sv, nv, f));
            t.values.push_back(analytic_power_node_kW(Dv, nv));
          }
  return t;
}

}  // namespace auger_fw_test
