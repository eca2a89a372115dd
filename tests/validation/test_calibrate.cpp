// Calibration on real DEM runs, tiny: the container fill's bulk density and mass accounting,
// and a heap search that moves the angle toward its target (calibrate.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <iostream>
#include <numeric>
#include <string>

#include "auger/dem/calibration/calibrate.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

TEST_CASE("container fill: bulk density in the physical range, and the mass adds up") {
  using auger::kPi;
  ContainerFillConfig c;
  c.particles = 400;
  c.clearance_diameters = 1.0;
  c.max_settle_s = 0.5;
  const ContainerFillResult r = run_container_fill(c);
  MESSAGE("400 spheres: container radius " << r.container_radius_m * 1e3 << " mm, fill height " << r.fill_height_m * 1e3
                                           << " mm, core bulk density " << r.bulk_density_kg_m3 << " kg/m3 (solid fraction "
                                           << r.solid_fraction << "), overall " << r.overall_bulk_density_kg_m3 << " kg/m3");
  const double m1 = 4.0 / 3.0 * kPi * std::pow(c.radius_m, 3) * c.particle.density_kg_m3;
  CHECK(r.particles == 400);
  CHECK(r.total_mass_kg == doctest::Approx(400 * m1).epsilon(1e-12));
  CHECK(r.inserted_mass_kg == doctest::Approx(r.total_mass_kg).epsilon(1e-12));  // nothing lost
  const double slabs = std::accumulate(r.slab_mass_kg.begin(), r.slab_mass_kg.end(), 0.0);
  CHECK(slabs == doctest::Approx(r.total_mass_kg).epsilon(1e-12));
  // The overall density is the total mass over the filled volume; walls and the rough surface
  // loosen it, so it lies below the core's.
  CHECK(r.overall_bulk_density_kg_m3 * kPi * r.container_radius_m * r.container_radius_m * r.fill_height_m ==
        doctest::Approx(r.total_mass_kg).epsilon(1e-12));
  CHECK(r.overall_bulk_density_kg_m3 < r.bulk_density_kg_m3 * 1.02);
  CHECK(r.core_mass_kg < r.total_mass_kg);
  CHECK(r.solid_fraction > 0.5);
  CHECK(r.solid_fraction < 0.66);
  CHECK(r.solid_fraction == doctest::Approx(r.bulk_density_kg_m3 / c.particle.density_kg_m3));
}

TEST_CASE("calibration: a tiny heap search moves the angle toward the target") {
  CalibrationConfig c;
  c.target_angle_deg = 25.0;
  c.heap.particles = 250;
  c.heap.max_settle_s = 0.5;
  c.budget = 3;
  c.search.friction_start = 0.5;
  c.search.rolling_min = 0.0;  // mu_r 0 at mu 0.5: the spheres spread, the angle is low
  c.search.rolling_max = 0.4;
  c.search.grid = 2;
  c.search.tolerance_deg = 2.0;
  c.evaluate_table3 = false;
  c.fill.particles = 0;
  c.log = [](const std::string& s) { std::cerr << s << "\n"; };
  const CalibrationReport r = run_calibration(c);
  REQUIRE(!r.search.evaluations.empty());
  CHECK(r.search.evaluations.size() <= 3);
  CHECK(r.heap_runs == r.search.evaluations.size());
  const HeapEvaluation& first = r.search.evaluations.front();
  CHECK(first.angle_deg < 25.0);
  CHECK(std::abs(r.fitted.angle_deg - 25.0) < std::abs(first.angle_deg - 25.0));
  CHECK(r.angle_residual_deg == doctest::Approx(r.fitted.angle_deg - 25.0));
  CHECK(r.fitted_particle_density_kg_m3 ==
        doctest::Approx(c.heap.particle.density_kg_m3 * 1050.0 / r.fitted.bulk_density_kg_m3));
  for (const HeapEvaluation& e : r.search.evaluations) {
    CHECK(e.rolling_friction >= 0.0);
    CHECK(e.rolling_friction <= 0.4);
    CHECK(e.friction == 0.5);
  }
  // The search's rule, step by step: the grid's two ends bracket the target (0 deg with the
  // spheres spread, above 25 deg at mu_r 0.4), the next run is the secant step inside that
  // bracket, and the answer is the run closest to the target, whichever it is (at 250 spheres
  // the angle is too noisy for the last step to be the closest).
  REQUIRE(r.search.evaluations.size() == 3);
  const HeapEvaluation &lo = r.search.evaluations[0], &hi = r.search.evaluations[1], &step = r.search.evaluations[2];
  CHECK(lo.stage == "grid");
  CHECK(hi.stage == "grid");
  CHECK(step.stage == "rolling");
  CHECK(lo.rolling_friction == 0.0);
  CHECK(hi.rolling_friction == 0.4);
  CHECK(lo.angle_deg < 25.0);
  CHECK(hi.angle_deg > 25.0);
  const double secant = lo.rolling_friction + (25.0 - lo.angle_deg) / (hi.angle_deg - lo.angle_deg) *
                                                   (hi.rolling_friction - lo.rolling_friction);
  CHECK(step.rolling_friction == doctest::Approx(secant).epsilon(1e-6));
  const HeapEvaluation* closest = &lo;
  for (const HeapEvaluation& e : r.search.evaluations)
    if (std::abs(e.angle_deg - 25.0) < std::abs(closest->angle_deg - 25.0)) closest = &e;
  CHECK(r.fitted.rolling_friction == closest->rolling_friction);
  CHECK(r.fitted.angle_deg == closest->angle_deg);
}
