// The heap profile and angle measurement of heap_test.hpp on a synthetic cone of spheres.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "auger/dem/calibration/heap_test.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

TEST_CASE("measure_heap: a cone of spheres gives its angle, height and base radius") {
  using auger::kPi;
  const double R = 0.003, d = 2 * R;
  for (double angle : {15.0, 30.0, 40.0}) {
    const double t = std::tan(angle * kPi / 180.0);
    const double base = 0.15, top = base * t;
    std::vector<Vec3> x;
    std::vector<double> r;
    // Spheres on a square lattice filling the cone z + R <= top - t * rho.
    for (double px = -base; px <= base; px += d)
      for (double py = -base; py <= base; py += d)
        for (double pz = R; pz + R <= top - t * std::hypot(px, py) + 1e-12; pz += d) {
          x.push_back({px, py, pz});
          r.push_back(R);
        }
    const HeapTestResult h = measure_heap(x, r, d);
    CAPTURE(angle);
    CHECK(h.angle_deg == doctest::Approx(angle).epsilon(0.08));
    CHECK(h.height_m == doctest::Approx(top).epsilon(0.1));
    CHECK(h.base_radius_m == doctest::Approx(base).epsilon(0.12));
    CHECK(h.fit_points >= 5);
  }
}

TEST_CASE("measure_heap: a bed spread flat is no heap, not a steep cone") {
  // A monolayer with one sphere on top in the middle: its centre column over the first ring
  // would read as a 45-52 deg "cone".
  const double R = 0.003, d = 2 * R;
  std::vector<Vec3> x;
  std::vector<double> r;
  for (double px = -0.1; px <= 0.1; px += d)
    for (double py = -0.1; py <= 0.1; py += d) {
      x.push_back({px, py, R});
      r.push_back(R);
    }
  x.push_back({0, 0, 3 * R});
  r.push_back(R);
  const HeapTestResult h = measure_heap(x, r, d);
  CHECK(h.spread_flat);
  CHECK(h.angle_deg == 0.0);
  CHECK(h.angle_cone_deg == 0.0);
}
