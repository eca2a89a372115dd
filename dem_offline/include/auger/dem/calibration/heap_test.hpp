#pragma once
/// The angle-of-repose heap test: a lifted cylinder. Spheres are placed at random (no overlap)
/// in a vertical tube standing on a floor, settle, the tube is lifted at a set speed and
/// switched off, the heap settles, and the angle is measured from the heap's surface profile.
/// A calibration (searching friction and rolling resistance for a measured angle and bulk
/// density) is meant to call run_heap_test() in a loop.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

struct HeapTestConfig {
  Material particle{"cement", 1675.0, 1.0e7, 0.25};  ///< REF-160 cement model (paper Table 3)
  Material wall{"steel", 7800.0, 1.0e7, 0.25};       ///< the floor and the tube
  double radius_m = 0.003;
  double radius_spread = 0.0;  ///< radii uniform in radius_m x (1 +- spread), spread in [0, 0.5)
  PairProperties particle_particle{0.5, 0.25, 0.1};  ///< Table 3: e, internal friction, mu_r pp
  PairProperties particle_floor{0.5, 0.52, 0.01};    ///< Table 3: external friction, mu_r pw (steel)
  PairProperties particle_tube{0.5, 0.0, 0.0};       ///< frictionless: the lift drags nothing up
  std::size_t particles = 1000;
  std::uint32_t seed = 1;
  /// Settled column height over tube diameter (expected at a packing of 0.6); sets the tube radius.
  double column_aspect = 1.0;
  double lift_speed_m_s = 0.05;
  double rayleigh_fraction = 0.2;  ///< timestep as a fraction of the Rayleigh time (paper: 0.2)
  /// A phase has settled when the rms particle speed is below this, m/s.
  double settle_speed_m_s = 0.005;
  double min_settle_s = 0.15;  ///< each settling phase lasts at least this, s
  double max_settle_s = 1.0;   ///< and at most this, s
  int threads = 1;             ///< OpenMP threads (results are deterministic per count)
  /// Called with a line of progress per phase (may be empty).
  std::function<void(const std::string&)> log;
};

struct HeapTestResult {
  double angle_deg = 0.0;       ///< from a line fitted to the surface profile (see run_heap_test)
  double angle_cone_deg = 0.0;  ///< atan(height / base radius)
  double height_m = 0.0;        ///< top of the heap above the floor
  double base_radius_m = 0.0;   ///< radius where the profile falls below one particle diameter
  double tube_radius_m = 0.0;
  double column_height_m = 0.0;     ///< settled fill height in the tube before the lift
  double bulk_density_kg_m3 = 0.0;  ///< in the tube before the lift, lower half of the column
  double simulated_s = 0.0;
  std::uint64_t steps = 0;
  std::size_t fit_points = 0;                     ///< profile rings in the fit
  /// No heap: the bed is lower than 2 mean diameters or its base narrower than 3; both angles 0.
  bool spread_flat = false;
  std::vector<std::pair<double, double>> profile;  ///< (radius, surface height), m
};

/// Runs the heap test. Tube radius from the particle count and column_aspect; random placement
/// at a packing of 0.3 up to the needed height (seeded mt19937); settle; lift the tube at
/// lift_speed_m_s until its lower edge clears the column, then switch it off; settle.
/// Profile: rings one mean diameter wide about the tube axis, each cut into 8 sectors (the
/// centre disk is one); a sector's height is its highest sphere top, a ring's the median of its
/// sectors. Angle: least-squares line through the rings whose height lies within 20-80 % of the
/// heap height (the rounded top and the toe left out); fewer than 2 such rings: the cone angle.
/// Throws std::invalid_argument on a bad config, std::runtime_error when placement fails or the
/// run goes unstable. Cost: about particles x 5e4 steps (1000 spheres: ~10 s on one core).
HeapTestResult run_heap_test(const HeapTestConfig& cfg);

/// The surface profile and angle of a set of spheres on the floor z = 0 about the z axis, as
/// run_heap_test measures it (ring width ring_m). Fills angle_deg, angle_cone_deg, height_m,
/// base_radius_m, fit_points and profile of the result. O(n + rings).
HeapTestResult measure_heap(const std::vector<Vec3>& centres, const std::vector<double>& radii, double ring_m);

}  // namespace auger::dem
