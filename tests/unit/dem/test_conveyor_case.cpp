#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/conveyor_case.hpp"
#include "auger/dem/sweep.hpp"

using namespace auger::dem;

TEST_CASE("sweep: a periodic_section case gives Q, P scaled to L_m and the measured fill") {
  const std::string path = std::string(AUGER_BINARY_DIR) + "/dem_sweep_section.toml";
  std::ofstream(path) << "[sweep]\nname = \"t\"\nL_m = 2.0\n[grid]\nD_mm = [100]\nd_mm = [40]\ns_mm = [60]\n"
                         "n_rpm = [60]\nfill_set = [0.5]\n[case]\nkind = \"periodic_section\"\npitches = 1\n"
                         "thickness_mm = 4\nradius_m = 0.004\nthreads = 1\nblock_s = 0.05\nwindow_blocks = 4\n"
                         "rel_tol = 0.5\nmin_warmup_s = 0.1\nmin_measure_s = 0.2\nmax_s = 0.5\nmax_settle_s = 0.4\n";
  const SweepSpec spec = load_sweep(path);
  CHECK(read_conveyor_case(spec).kind == "periodic_section");
  const auto cases = sweep_cases(spec);
  REQUIRE(cases.size() == 1);
  std::ostringstream log;
  const CaseResult r = run_conveyor_case(spec, cases[0], log);
  MESSAGE("Q " << r.Q_tph << " +- " << r.Q_std_tph << " t/h, P " << r.P_kW << " kW over 2 m, fill " << r.fill);
  CHECK(r.Q_tph > 0.0);
  CHECK(r.P_kW > 0.0);
  CHECK(r.fill == doctest::Approx(0.5).epsilon(0.03));
  // The grid's keys may not appear in [case].
  std::ofstream(path) << "[sweep]\nname = \"t\"\n[grid]\nD_mm = [100]\nd_mm = [40]\ns_mm = [60]\nn_rpm = [60]\n"
                         "[case]\nkind = \"periodic_section\"\nD_mm = 100\n";
  CHECK_THROWS_WITH_AS(read_conveyor_case(load_sweep(path)), doctest::Contains("D_mm"), std::runtime_error);
  std::remove(path.c_str());
}
