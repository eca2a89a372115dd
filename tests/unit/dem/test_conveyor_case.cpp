// A sweep's periodic_section case run end to end (conveyor_case.hpp): Q, P and their errors
// scaled to L_m, the measured fill, flow against plug flow, eta_v and the energy per tonne by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/scenario/conveyor_case.hpp"
#include "auger/dem/sweep/sweep.hpp"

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
  SweepSpec spec4 = spec;
  spec4.length_m = 4.0;
  const CaseResult r = run_conveyor_case(spec, cases[0], log);
  const CaseResult r4 = run_conveyor_case(spec4, cases[0], log);
  MESSAGE("Q " << r.Q_tph << " +- " << r.Q_std_tph << " t/h, P " << r.P_kW << " +- " << r.P_std_kW
               << " kW over 2 m, " << r4.P_kW << " kW over 4 m, fill " << r.fill);
  // The same run (one thread, the same seed) for a conveyor twice as long: the same flow and
  // fill, twice the power and its standard error.
  CHECK(r4.Q_tph == doctest::Approx(r.Q_tph).epsilon(1e-12));
  CHECK(r4.Q_std_tph == doctest::Approx(r.Q_std_tph).epsilon(1e-12));
  CHECK(r4.fill == doctest::Approx(r.fill).epsilon(1e-12));
  CHECK(r4.P_kW == doctest::Approx(2.0 * r.P_kW).epsilon(1e-12));
  CHECK(r4.P_std_kW == doctest::Approx(2.0 * r.P_std_kW).epsilon(1e-12));
  CHECK(r.P_kW > 0.0);
  CHECK(r.fill == doctest::Approx(0.5).epsilon(0.03));
  // Plug flow of the annulus the flights sweep, A = pi/4 (D^2 - d^2), at its fill: the tube's
  // free section (radius D/2 + 5 mm clearance, less the shaft and the 4 mm flight) filled to
  // r.fill from below puts fill * free / A of the annulus under material.
  const double pi = 3.14159265358979323846, D = 0.100, d = 0.040, s = 0.060, n_rev_s = 1.0, R = 0.055;
  const double A = pi / 4.0 * (D * D - d * d), free = pi * R * R - pi / 4.0 * d * d - 0.004 / s * A;
  const double f = std::min(1.0, r.fill * free / A);
  const double plug_tph = 904.0 * f * A * s * n_rev_s * 3.6;
  MESSAGE("plug flow " << plug_tph << " t/h at annulus fill " << f << ": Q / plug " << r.Q_tph / plug_tph);
  CHECK(r.Q_tph - 2.0 * r.Q_std_tph <= plug_tph);
  // Conveyor screws run at 0.8-0.9 of plug flow (velocity coefficient, reference
  // screw-conveyor-methods.md §2.2); this one at least at half of it.
  CHECK(r.Q_tph >= 0.5 * plug_tph);
  // The volumetric efficiency against the plug flow of the whole annulus at the material's bulk
  // density (904 kg/m3 by default), by hand; and the energy per tonne: power over flow of the
  // same measured window, twice as much for twice the length, its error bounded by the two
  // relative errors added (Cauchy-Schwarz on the delta method).
  CHECK(read_conveyor_case(spec).bulk_density_kg_m3 == 904.0);
  const double full_tph = 904.0 * A * s * n_rev_s * 3.6;
  CHECK(r.eta_v == doctest::Approx(r.Q_tph / full_tph).epsilon(1e-9));
  CHECK(r.eta_v_std == doctest::Approx(r.Q_std_tph / full_tph).epsilon(1e-9));
  CHECK(r.E_kWh_per_t == doctest::Approx(r.P_kW / r.Q_tph).epsilon(1e-9));
  CHECK(r4.E_kWh_per_t == doctest::Approx(2.0 * r.E_kWh_per_t).epsilon(1e-9));
  CHECK(r.E_std_kWh_per_t > 0.0);
  CHECK(r.E_std_kWh_per_t <= r.E_kWh_per_t * (r.P_std_kW / r.P_kW + r.Q_std_tph / r.Q_tph) * (1.0 + 1e-9));
  // The grid's keys may not appear in [case].
  std::ofstream(path) << "[sweep]\nname = \"t\"\n[grid]\nD_mm = [100]\nd_mm = [40]\ns_mm = [60]\nn_rpm = [60]\n"
                         "[case]\nkind = \"periodic_section\"\nD_mm = 100\n";
  CHECK_THROWS_WITH_AS(read_conveyor_case(load_sweep(path)), doctest::Contains("D_mm"), std::runtime_error);
  std::remove(path.c_str());
}
