#pragma once
/// Calibration of the sphere model against bulk tests: a container fill (bulk density) and the
/// lifted-cylinder heap test (angle of repose, heap_test.hpp). The search varies the
/// particle-particle rolling resistance mu_r (and, when the target lies outside what mu_r can
/// give, the sliding friction mu) until the heap's angle matches the measured one; the bulk
/// density is then matched with the particle density, the one parameter it scales with.
/// Practice followed: rolling friction sets the static angle of repose, friction and rolling
/// friction only move the porosity a little (reference/screw-conveyor-methods.md, section 8.1).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "auger/dem/calibration/heap_test.hpp"
#include "auger/dem/contact/material.hpp"

namespace auger::dem {

// ---------------------------------------------------------------------------------------------
// Container fill: bulk density

struct ContainerFillConfig {
  Material particle{"cement", 1675.0, 1.0e7, 0.25};  ///< REF-160 cement model (paper Table 3)
  Material wall{"steel", 7800.0, 1.0e7, 0.25};       ///< container floor and side
  double radius_m = 0.003;
  PairProperties particle_particle{0.5, 0.25, 0.1};  ///< Table 3
  PairProperties particle_wall{0.5, 0.52, 0.01};     ///< Table 3 (steel)
  std::size_t particles = 1500;
  /// Settled fill height over container diameter (expected at a packing of 0.6); sets the radius.
  double aspect = 1.0;
  std::size_t layers = 4;        ///< the particles are poured in this many layers
  double layer_packing = 0.25;   ///< random placement packing of a layer before it falls
  std::uint64_t seed = 1;
  /// The measuring core keeps this many mean diameters from the side wall, the floor and the
  /// free surface: a wall orders the packing over a few diameters.
  double clearance_diameters = 2.0;
  double rayleigh_fraction = 0.2;
  double settle_speed_m_s = 0.005;  ///< settled when the rms speed is below this, m/s
  double min_settle_s = 0.15;       ///< the final settling lasts at least this, s
  double max_settle_s = 1.0;        ///< and at most this, s
  int threads = 1;
  std::function<void(const std::string&)> log;
};

struct ContainerFillResult {
  double container_radius_m = 0.0;
  double fill_height_m = 0.0;       ///< mean over columns one diameter wide of the highest sphere top
  std::size_t particles = 0;        ///< present at the end
  double total_mass_kg = 0.0;       ///< sum of the masses present
  double inserted_mass_kg = 0.0;    ///< from the system's mass ledger
  double core_radius_m = 0.0;       ///< the measuring core: r < core_radius_m,
  double core_z_lo_m = 0.0;         ///< z in [core_z_lo_m, core_z_hi_m)
  double core_z_hi_m = 0.0;
  double core_mass_kg = 0.0;        ///< mass of the spheres whose centre lies in the core
  double bulk_density_kg_m3 = 0.0;  ///< core_mass / core volume (away from walls and surface)
  double solid_fraction = 0.0;      ///< bulk_density / particle density
  double overall_bulk_density_kg_m3 = 0.0;  ///< total mass / (pi R^2 fill height): walls included
  double slab_m = 0.0;                      ///< thickness of the slabs of slab_mass_kg, m
  std::vector<double> slab_mass_kg;         ///< mass by centre height, slabs from z = 0 up
  double simulated_s = 0.0;
  std::uint64_t steps = 0;
};

/// Pours spheres into a vertical cylinder on a floor and measures the bulk density. Container
/// radius from the count and `aspect`; the spheres are inserted in `layers` layers
/// (System::insert, random positions at `layer_packing`, at rest) each just above the bed, each
/// falling and settling (0.05-0.4 s) before the next; then the bed settles. Bulk density:
/// mass of the spheres whose centre lies in the core over the core's volume (counting centres is
/// unbiased for a packing that is uniform across the core's boundary). Throws
/// std::invalid_argument on a bad config or a container too small for a core,
/// std::runtime_error when the spheres do not fit or the run goes unstable.
/// Cost: about particles x 2e4 steps.
ContainerFillResult run_container_fill(const ContainerFillConfig& cfg);

// ---------------------------------------------------------------------------------------------
// Search for the angle of repose

/// One evaluation of the heap test at (mu, mu_r), averaged over seeds.
struct HeapEvaluation {
  double friction = 0.0;          ///< particle-particle sliding friction mu
  double rolling_friction = 0.0;  ///< particle-particle rolling resistance mu_r
  double angle_deg = 0.0;         ///< the angle the search matches (line fit or cone, see below)
  double angle_line_deg = 0.0;    ///< mean over seeds of HeapTestResult::angle_deg
  double angle_cone_deg = 0.0;    ///< mean over seeds of HeapTestResult::angle_cone_deg
  double bulk_density_kg_m3 = 0.0;  ///< mean over seeds, in the heap test's tube before the lift
  std::vector<double> seed_angles_deg;  ///< the matched angle of each seed
  /// Seeds whose bed spread flat (heap lower than 2 diameters or base radius under 3): no
  /// flank to measure, both angles counted as 0.
  std::size_t collapsed = 0;
  double wall_s = 0.0;            ///< wall-clock time of the evaluation
  std::string stage;              ///< "grid", "rolling", "friction" or "" (outside a search)
};

/// Evaluates the heap test at (mu, mu_r). The search only reads angle_deg.
using HeapEvaluator = std::function<HeapEvaluation(double friction, double rolling_friction)>;

struct SearchOptions {
  double target_deg = 35.9;     ///< measured angle of repose (paper Table 2)
  double tolerance_deg = 1.0;   ///< stop when |angle - target| <= this
  double friction_start = 0.5;  ///< mu held while mu_r is searched
  double friction_min = 0.1;
  double friction_max = 1.0;
  double rolling_min = 0.0;
  double rolling_max = 0.5;
  std::size_t grid = 3;         ///< coarse grid over [rolling_min, rolling_max], >= 2 points
  std::size_t max_evaluations = 8;
  /// A bracket narrower than this (in mu or mu_r) ends the search: the noise of the test
  /// is larger than what is left to resolve.
  double min_bracket = 0.005;
};

struct SearchResult {
  std::vector<HeapEvaluation> evaluations;  ///< in the order they were made
  std::size_t best = 0;          ///< index of the evaluation closest to the target
  bool converged = false;        ///< best is within the tolerance
  std::string stop_reason;       ///< why the search ended, in words
};

/// Searches (mu, mu_r) for angle = target. (1) mu = friction_start, a coarse grid of `grid`
/// mu_r values from rolling_min to rolling_max (in order; it stops early at a hit). (2) If two
/// neighbouring grid points bracket the target, Illinois false position in mu_r inside the
/// bracket (Dowell and Jarratt 1971). (3) If none does, the target is out of mu_r's reach at
/// this mu: mu_r is held at the grid point closest to the target and mu is moved to its bound
/// on the side that helps (friction_max when the angles are too low), then false position in
/// mu if that brackets it. Every point lies within the bounds; at most max_evaluations calls to
/// `eval`; `progress` (may be empty) is called after each. Ends at a hit, a spent budget, a
/// bracket narrower than min_bracket, or a target that the bounds cannot reach (stop_reason
/// says which). Throws std::invalid_argument on bad options (bounds in the wrong order,
/// friction_start outside them, grid < 2, max_evaluations < 1, tolerance <= 0).
SearchResult search_angle(const SearchOptions& opt, const HeapEvaluator& eval,
                          const std::function<void(const HeapEvaluation&, std::size_t index)>& progress = {});

// ---------------------------------------------------------------------------------------------
// Whole calibration

/// Which heap angle is matched: the line fit of the flank or the cone angle atan(H / R_b).
/// With about 1000 spheres the heap is 3-4 layers high and the line fit has few rings (it
/// reads low: 8 deg against the cone's 16 deg for Table 3, while a 6000-sphere heap gives 14.5
/// and 15.2, docs/dem.md), so the cone angle is the default there.
enum class AngleMeasure { kCone, kLine };

struct CalibrationConfig {
  double target_angle_deg = 35.9;         ///< paper Table 2
  double target_bulk_density_kg_m3 = 1050.0;  ///< paper Table 2
  double wall_friction = 0.52;            ///< particle-wall mu (Table 2 "external friction")
  double wall_rolling_friction = 0.01;    ///< particle-wall mu_r (Table 3)
  /// The heap test as it is run at each evaluation: particle count, radius, material, protocol,
  /// threads. Its particle_particle friction values are replaced by the search; its floor pair
  /// by `floor_bed` and the wall values.
  HeapTestConfig heap;
  /// The heap stands on a bed of the particle material (the floor gets the particle-particle
  /// pair) rather than on steel: on steel (mu_r 0.01) the spheres roll away (docs/dem.md).
  bool floor_bed = true;
  AngleMeasure angle = AngleMeasure::kCone;
  std::size_t seeds = 1;                  ///< heap runs per evaluation (seeds heap.seed + k)
  std::size_t budget = 8;                 ///< heap runs for the search (evaluations x seeds)
  SearchOptions search;                   ///< target_deg and max_evaluations are set from the above
  bool evaluate_table3 = true;            ///< also run the paper's Table 3 values (mu 0.25, mu_r 0.1)
  /// Container fill for the bulk density (particles 0: none); its friction values are set to
  /// the fitted and the Table 3 ones, its wall pair from wall_friction / wall_rolling_friction.
  ContainerFillConfig fill;
  std::function<void(const std::string&)> log;  ///< progress lines (may be empty)
};

struct CalibrationReport {
  CalibrationConfig config;            ///< as run (log dropped)
  SearchResult search;
  HeapEvaluation fitted;               ///< the best evaluation of the search
  double angle_residual_deg = 0.0;     ///< fitted angle - target
  bool has_table3 = false;
  HeapEvaluation table3;               ///< mu 0.25, mu_r 0.1 (Table 3)
  bool has_fill = false;
  ContainerFillResult fill_fitted;     ///< container fill with the fitted mu, mu_r
  ContainerFillResult fill_table3;     ///< and with Table 3's (when evaluate_table3)
  /// Bulk density of the fitted model at the configured particle density (container core)
  /// minus the target, kg/m3.
  double bulk_residual_kg_m3 = 0.0;
  /// The particle density that makes the fitted model's container bulk density equal the
  /// target: rho_p x target / simulated (bulk density scales with rho_p at a given packing;
  /// the slightly larger overlaps of heavier spheres are neglected), kg/m3.
  double fitted_particle_density_kg_m3 = 0.0;
  double fitted_solid_fraction = 0.0;  ///< of the fitted model's container core
  std::size_t heap_runs = 0;           ///< all heap runs, the Table 3 ones included
  double wall_s = 0.0;
};

/// Runs one heap evaluation at (mu, mu_r) as the calibration does (seeds, floor, wall pair,
/// angle measure).
HeapEvaluation evaluate_heap(const CalibrationConfig& cfg, double friction, double rolling_friction);

/// The whole calibration: the search (budget / seeds evaluations), the Table 3 evaluation, the
/// container fills and the residuals. Progress goes to cfg.log. Throws as search_angle,
/// run_heap_test and run_container_fill.
CalibrationReport run_calibration(const CalibrationConfig& cfg);

/// The report as one JSON object (targets, options, every evaluation, fitted values, residuals,
/// Table 3 values, fills).
void write_calibration_json(const CalibrationReport& r, std::ostream& out);

/// The report in Markdown: targets, every evaluation, fitted values, what is left of the
/// mismatch, Table 3's figures; `plot_png` (may be empty) is linked as an image.
void write_calibration_markdown(const CalibrationReport& r, std::ostream& out, const std::string& plot_png);

/// PNG plot of the evaluations: angle against mu_r, one point set per mu, the target as a
/// line, Table 3 marked. Throws std::runtime_error when gnuplot is missing or fails.
void plot_calibration(const CalibrationReport& r, const std::string& png_path);

}  // namespace auger::dem
