#pragma once
/// General TOML scenarios (`[case] kind = "general"`): materials, pairs, walls, meshes,
/// insertions, inlets, outlets and flow planes named in the file, run for a warm-up and a
/// measurement. The keys, with units, are listed in docs/dem.md ("General scenarios").
#include <array>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "auger/dem/measure/measure.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

/// Values from the command line that replace the file's (negative or empty: keep the file's).
struct ScenarioOverrides {
  double measure_s = -1.0;
  double warmup_s = -1.0;
  double speed_rpm = -1e300;  ///< below -1e299: keep
  int threads = -1;
  std::string csv;
  std::string checkpoint;
  double checkpoint_every_s = -1.0;
  double stop_at_s = -1.0;  ///< stop with a checkpoint at this simulated time (ref160, periodic_section)
  std::string restart;
  std::string contacts;                    ///< the screw's contacts file (ref160, periodic_section)
  std::uint64_t contacts_every_steps = 2000;
  std::string mesh_contacts;               ///< "nearest" or "per_facet" (SystemConfig::MeshContacts); empty: keep
};

/// A parsed general scenario: everything needed to build the system, and how to run it.
struct GeneralScenario {
  std::string source;
  MaterialTable materials;
  SystemConfig config;
  std::vector<PlaneWall> planes;
  std::vector<CylinderWall> cylinders;
  std::vector<RotatingMesh> meshes;
  std::vector<InsertSpec> inserts;  ///< done in order before the first step
  std::vector<Inlet> inlets;
  std::vector<int> inlet_feed_outlet;  ///< per inlet: the outlet whose removed mass it gets back, -1: none
  std::vector<Outlet> outlets;
  std::vector<FlowPlane> flow_planes;
  std::vector<std::string> torque_walls;  ///< wall names whose axial torque and power are recorded
  /// Wall names whose force is recorded; for a plane also its normal and tangential load and
  /// their ratio (a bed sliding on the plane: the bulk wall friction).
  std::vector<std::string> force_walls;
  // Fill profile (fill_bins 0: none).
  Vec3 fill_origin_m, fill_axis{1, 0, 0};
  double fill_length_m = 0.0, fill_period_m = 0.0, fill_area_m2 = 0.0;
  std::size_t fill_bins = 0;
  std::uint64_t fill_every_steps = 100;
  // Run and output.
  double warmup_s = 0.0, measure_s = 1.0;
  std::uint64_t sample_every_steps = 100;
  std::size_t batches = 8;
  std::string csv;
  double progress_every_s = 10.0;
  double vtk_every_s = 0.0;
  std::string vtk_prefix = "snapshot";
  std::string checkpoint;
  double checkpoint_every_s = 0.0;
};

/// Parses a general scenario. Throws std::runtime_error "file:line: [section] key what" on an
/// unknown key, a missing required key, a wrong type or a bad value.
GeneralScenario load_general_scenario(const std::string& path);

/// The system of a scenario, walls in file order (planes, cylinders, meshes), insertions done.
struct GeneralSystem {
  std::unique_ptr<System> system;
  std::vector<std::size_t> torque_walls;  ///< wall indices of GeneralScenario::torque_walls
  std::vector<std::size_t> force_walls;   ///< wall indices of GeneralScenario::force_walls
  std::vector<InsertReport> inserted;
};
GeneralSystem build_general_system(const GeneralScenario& sc);

/// What a general run measured over the measurement window.
struct GeneralRunSummary {
  std::size_t particles_start = 0, particles_end = 0;
  std::uint64_t steps = 0;
  double simulated_s = 0.0, wall_s = 0.0;
  double rms_speed_end_m_s = 0.0;
  MassLedger ledger;
  std::vector<SeriesStats> torque_N_m, power_W;  ///< per torque wall
  std::vector<SeriesStats> plane_flow_kg_s;      ///< per flow plane
  /// Per force wall: the particles' force on it (x, y, z), N.
  std::vector<std::array<SeriesStats, 3>> force_N;
  /// Per force wall that is a plane (NaN mean otherwise): the load along its normal (towards the
  /// wall, > 0 when pressed), the tangential load |F - N n|, and tangential over normal as a
  /// ratio of means.
  std::vector<SeriesStats> normal_N, tangential_N, tangential_over_normal;
  std::vector<double> outlet_mass_kg;            ///< removed per outlet over the whole run
  std::vector<double> fill_fraction;             ///< per bin (fill_bins > 0)
  std::vector<std::string> files;                ///< files written
};

/// Builds and runs: warm-up, then measurement; CSV columns t_s, phase, particles, kinetic_J,
/// rms_speed_m_s, contacts, then torque_<wall>_N_m and power_<wall>_W per torque wall,
/// fx_<wall>_N, fy_<wall>_N, fz_<wall>_N per force wall and Q_<plane>_kg_s per flow plane
/// (means over each sample interval). With o.restart the system
/// state continues from that checkpoint (the statistics start afresh).
GeneralRunSummary run_general_scenario(const GeneralScenario& sc, const ScenarioOverrides& o, std::ostream& progress);

}  // namespace auger::dem
