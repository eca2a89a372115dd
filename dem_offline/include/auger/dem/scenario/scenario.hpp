#pragma once
/// TOML scenarios for `auger-dem run`, and the benchmark of `auger-dem bench`.
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "auger/dem/measure/measure.hpp"
#include "auger/dem/scenario/ref160.hpp"

namespace auger::dem {

/// A REF-160 scenario as read from TOML (the other kinds: scenario_file.hpp).
///
///   [case]   kind = "ref160"; case_dir = "..." (optional: found as find_ref160_dir does);
///            rolling_model = "cdt" (or another rolling law of contact/registry.hpp);
///            keep_fraction = 1.0 (keep the lowest fraction of the start state's spheres)
///   [run]    speed_rpm = 50; warmup_s = 1.0; measure_s = 2.4; dt_s = 2.66e-5 (optional);
///            threads = 0; batches = 8; sample_every_steps = 10
///   [output] csv = "ref160.csv"; progress_every_s = 5.0 (wall clock);
///            vtk_every_s = 0.1; vtk_prefix = "snapshots/ref160" (ParaView snapshots, optional);
///            checkpoint = "ref160.ckpt"; checkpoint_every_s = 0.5 (simulated time; 0: only at the end)
///   [measure] planes_x_m = [0.0, 0.1125] (mass flow through planes normal to x, <csv stem>_planes.csv);
///            fill_bins = 15; fill_every_steps = 100 (fill along the axis, <csv stem>_fill.csv)
struct Scenario {
  std::string source;  ///< the file it came from, for messages
  std::string kind = "ref160";
  std::string case_dir;
  std::string rolling_model = "cdt";
  std::string mesh_contacts = "nearest";    ///< [case]: nearest or per_facet (SystemConfig::MeshContacts)
  double keep_fraction = 1.0;
  double speed_rpm = 50.0;
  double warmup_s = 1.0;
  double measure_s = 2.4;
  double dt_s = 0.0;  ///< 0: the case's own
  int threads = 0;
  std::size_t batches = 8;
  std::uint64_t sample_every_steps = 10;
  std::string csv;
  double progress_every_s = 5.0;
  double vtk_every_s = 0.0;     ///< simulated time between VTK snapshots; 0: none
  std::string vtk_prefix = "snapshot";  ///< files <prefix>_particles_<k>.vtu, <prefix>_screw_<k>.vtp
  std::string checkpoint;            ///< checkpoint file; empty: none
  double checkpoint_every_s = 0.0;   ///< simulated time between checkpoints; 0: only at the end
  /// Stop with the checkpoint at the first sample interval at or past this simulated time (a run
  /// split on purpose); RunStopped (run_stop.hpp) is thrown.
  double stop_at_s = std::numeric_limits<double>::infinity();
  std::vector<double> planes_x_m;    ///< flow planes x = const (normal +x), m
  std::size_t fill_bins = 0;         ///< bins of the fill profile over the period; 0: none
  std::uint64_t fill_every_steps = 100;
  std::string restart;
  std::string contacts;                        ///< the screw's wall contacts (WallContactDump); empty: none
  std::uint64_t contacts_every_steps = 2000;               ///< checkpoint to continue from (command line); empty: fresh start
};

/// Parses a scenario file. Throws std::runtime_error naming the file, line and key on bad
/// input (unknown keys are errors too).
Scenario load_scenario(const std::string& path);

/// The REF-160 build options a scenario asks for (case folder found when not given).
Ref160Options ref160_options(const Scenario& sc);

/// What a run measured over its measurement window.
struct RunSummary {
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  SeriesStats flow_kg_s;     ///< Q = sum m v_x / L over the section
  SeriesStats torque_N_m;    ///< axial torque of the particles on the screw (rolling included)
  SeriesStats power_W;       ///< drive power of the section
  double rolling_torque_N_m = 0.0;  ///< mean of the rolling-resistance part of torque_N_m
  double power_scaled_W = 0.0;      ///< power_W.mean scaled to the conveyor length
  std::vector<double> plane_x_m;             ///< the flow planes
  std::vector<SeriesStats> plane_flow_kg_s;  ///< mass flow through each plane over the measurement
  std::vector<double> fill_fraction;         ///< time-averaged fill per bin (empty without fill_bins)
  std::string planes_csv, fill_csv;          ///< files written (empty: none)
  std::uint64_t steps_this_run = 0;          ///< steps done by this call (less than steps on a restart)
};

/// Runs the scenario: warm-up, then measurement, writing the time series CSV (when set) and
/// progress lines (elapsed, ETA, particle-steps/s) to `progress`. With sc.restart it continues
/// the run that wrote that checkpoint (the statistics gathered before it included), appending
/// to the CSVs. Checkpoints are written every checkpoint_every_s and at the end.
RunSummary run_scenario(const Scenario& sc, std::ostream& progress);

/// Benchmark settings.
struct BenchOptions {
  std::string case_dir;
  std::uint64_t steps = 2000;
  std::uint64_t warmup_steps = 300;
  std::vector<int> threads{1, 2};
  int repeats = 3;  ///< the median of the repeats is reported
  double skin_m = 0.0;  ///< neighbour-list skin; 0: the engine default
};

struct BenchResult {
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  int threads = 1;
  double particle_steps_per_s = 0.0;  ///< median over repeats
  double bytes_per_particle = 0.0;
  std::vector<double> runs;           ///< each repeat's particle-steps/s
  /// Median particle-steps per CPU-second (process CPU time of all threads): on a shared
  /// machine this shows the speed the code would have on idle cores.
  double particle_steps_per_cpu_s = 0.0;
};

/// Runs REF-160 at 50 rpm: warm-up, then `steps` timed steps, per thread count.
std::vector<BenchResult> run_bench(const BenchOptions& o, std::ostream& progress);

}  // namespace auger::dem
