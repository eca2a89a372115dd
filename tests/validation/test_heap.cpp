// Angle of repose in the lifted-cylinder heap test (heap_test.hpp): the REF-160 cement model
// (paper Table 3) against a rough and a slick sphere model. AUGER_DEM_LONG=1: one larger heap.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "skip.hpp"
#include "auger/dem/calibration/heap_test.hpp"

using namespace auger::dem;

namespace {

bool long_run() {
  const char* v = std::getenv("AUGER_DEM_LONG");
  return v != nullptr && std::string(v) == "1";
}

// The floor is a bed of the particle material (pair = particle-particle), as a rough base: on
// the paper's steel floor (mu_r 0.01) the cement spheres roll away and no heap stands.
HeapTestConfig config(std::size_t n, double mu, double mu_r) {
  HeapTestConfig c;
  c.particles = n;
  c.seed = 7;
  c.particle_particle.friction = mu;
  c.particle_particle.rolling_friction = mu_r;
  c.particle_floor = c.particle_particle;
  c.max_settle_s = 0.6;
  c.log = [](const std::string& s) { std::cerr << s << "\n"; };
  return c;
}

HeapTestResult run(const std::string& label, const HeapTestConfig& c) {
  const HeapTestResult r = run_heap_test(c);
  MESSAGE(label << ": " << c.particles << " spheres, angle of repose " << r.angle_deg << " deg (line fit of "
                << r.fit_points << " rings; cone atan(H/R_b) " << r.angle_cone_deg << " deg), heap height "
                << r.height_m * 1e3 << " mm, base radius " << r.base_radius_m * 1e3 << " mm, bulk density in the tube "
                << r.bulk_density_kg_m3 << " kg/m3, " << r.steps << " steps (" << r.simulated_s << " s)");
  return r;
}

}  // namespace

TEST_CASE("heap test: the angle of repose rises with friction and rolling resistance") {
  const std::size_t n = 1000;
  const HeapTestResult rough = run("mu 0.5, mu_r 0.1 (CDT)", config(n, 0.5, 0.1));
  const HeapTestResult cement = run("cement, Table 3: mu 0.25, mu_r 0.1 (CDT)", config(n, 0.25, 0.1));
  const HeapTestResult slick = run("mu 0.05, mu_r 0", config(n, 0.05, 0.0));
  // The material the shipped DEM tables use, calibrated to the paper's 35.9 deg (docs/study/ref160.md).
  HeapTestConfig cc = config(n, 0.5, 0.7);
  cc.particle.density_kg_m3 = 1897.0;
  const HeapTestResult calibrated = run("calibrated: mu 0.5, mu_r 0.7 (CDT), 1897 kg/m3", cc);
  MESSAGE("paper Table 2, measured: angle of repose 35.9 deg, bulk density 1050 kg/m3");
  // A 1000-sphere heap is 3-4 layers high: the line fit is coarse, the cone angle steadier.
  CHECK(rough.angle_cone_deg > 15.0);
  CHECK(rough.angle_deg > 10.0);
  CHECK(rough.angle_cone_deg < 40.0);
  // Table 3's cement makes a low heap (9 deg by the line fit here, 14.5 in a heap of 6000 spheres:
  // far below the paper's measured 35.9, the reason the tables use the calibrated material); held
  // near what it makes, so that a change shows.
  CHECK(cement.angle_deg > 6.0);
  CHECK(cement.angle_deg < 14.0);
  // The calibrated material makes the paper's angle within the coarse heap's few degrees.
  CHECK(calibrated.angle_deg > 35.9 - 6.0);
  CHECK(calibrated.angle_deg < 35.9 + 6.0);
  CHECK(cement.angle_cone_deg < rough.angle_cone_deg);
  CHECK(slick.angle_cone_deg < 5.0);
  CHECK(slick.angle_deg < 0.4 * rough.angle_deg);
  CHECK(rough.fit_points >= 3);
  CHECK(cement.bulk_density_kg_m3 > 800.0);
  CHECK(cement.bulk_density_kg_m3 < 1100.0);
}

// The angle of repose is the material's, not the heap's: six times the spheres must make the same
// cone, and there the line fit of the flank must agree with the cone (in the 1000-sphere heap it
// does not: seen 9.1 deg by the line fit against 16.3 deg for the cone; 6000 spheres: 14.5 and
// 15.2 deg, 15 rings fitted).
TEST_CASE("heap test, long (AUGER_DEM_LONG=1): the cement model's angle holds in a heap six times larger" *
          doctest::test_suite("may_skip")) {
  if (!long_run()) return auger::test::skip("the long heap runs with AUGER_DEM_LONG=1 only (ctest -L long)");
  const HeapTestResult small = run("cement, Table 3: mu 0.25, mu_r 0.1 (CDT)", config(1000, 0.25, 0.1));
  HeapTestConfig c = config(6000, 0.25, 0.1);
  c.max_settle_s = 1.0;
  const HeapTestResult big = run("cement, Table 3: mu 0.25, mu_r 0.1 (CDT)", c);
  for (const auto& [r, h] : big.profile) MESSAGE("profile r = " << r * 1e3 << " mm, h = " << h * 1e3 << " mm");
  CHECK(big.height_m > 1.5 * small.height_m);
  CHECK(big.fit_points > small.fit_points);
  CHECK(std::abs(big.angle_cone_deg - small.angle_cone_deg) < 3.0);
  CHECK(std::abs(big.angle_deg - big.angle_cone_deg) < 3.0);
  CHECK(big.angle_deg > 11.0);
  CHECK(big.angle_deg < 18.0);
}
