#pragma once
/// Screw-conveyor scenarios built from geometry numbers: a periodic section of a screw in a
/// tube or U-trough (`kind = "periodic_section"`), and the paper's closed loop of Fig. 11, a
/// screw in a trough fed by a hopper whose outlet mass goes back into the hopper
/// (`kind = "hopper_conveyor"`). Axis x, conveying toward +x for a right-handed screw at
/// speed_rpm > 0 (turning about -x, as REF-160). Keys and units: docs/dem.md.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/measure/measure.hpp"
#include "auger/dem/regions/regions.hpp"
#include "auger/dem/walls/screw_geometry.hpp"
#include "auger/dem/measure/steady_state.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

/// Particles and walls; the defaults are the paper's cement model (REF-160, Table 3).
struct ConveyorMaterial {
  Material particle{"cement", 1675.0, 1.0e7, 0.25};
  Material wall{"steel", 7800.0, 1.0e7, 0.25};
  PairProperties particle_particle{0.5, 0.25, 0.1};
  PairProperties particle_wall{0.5, 0.52, 0.01};  ///< the screw (and every wall without its own pair)
  /// The trough, tube, hopper and end plate, when they differ from the screw (another wall
  /// material of the same elastic constants); unset: particle_wall.
  std::optional<PairProperties> particle_trough;
  SizeDistribution sizes = SizeDistribution::fixed(0.003);
  /// Bulk density over the free volume that a fill of 1.0 means (REF-160 start state), kg/m3.
  double bulk_density_kg_m3 = 904.0;
};

struct ConveyorGeometry {
  double D_m = 0.160, d_m = 0.070, s_m = 0.075;  ///< flight outer, shaft diameter, pitch
  double thickness_m = 0.005;                    ///< flight thickness along the axis
  Hand hand = Hand::kRight;
  enum class Trough : std::uint8_t { kTube, kUTrough } trough = Trough::kTube;
  double clearance_m = 0.005;       ///< trough radius = D/2 + clearance
  double side_height_m = -1.0;      ///< U-trough side walls above the axis; < 0: the trough radius
  double inclination_deg = 0.0;     ///< conveying uphill toward +x (gravity tilted)
  int segments_per_turn = 90;
  int radial_divisions = 9;
  double trough_radius_m() const { return 0.5 * D_m + clearance_m; }
  double side_height() const { return side_height_m < 0 ? trough_radius_m() : side_height_m; }
};

/// How the material is poured in: in layers into the free space above what is there, each
/// settling under gravity with the screw at rest until the rms speed is below settle_speed.
struct PourOptions {
  double settle_speed_m_s = 0.05;
  double min_settle_s = 0.03, max_settle_s = 0.6;  ///< per layer
  int max_layers = 40;
  std::uint64_t seed = 1;
  double drop_speed_m_s = 0.3;  ///< downward speed of inserted spheres
  /// Stop once a layer adds less than this fraction of the mass asked for (the region is as
  /// full as pouring gets; the rest can go elsewhere); 0: pour until max_layers.
  double min_layer_fraction = 0.0;
};

/// What a run writes beside the numbers (empty prefix: nothing).
struct ConveyorOutputs {
  std::string prefix;        ///< files <prefix>.csv, <prefix>_fill.csv, <prefix>_velocity.csv, *.png
  bool png = true;           ///< PNGs through gnuplot when it is on the PATH
  std::size_t fill_bins = 15;
  std::size_t velocity_ny = 24, velocity_nz = 24;
  double velocity_x_lo_m = 0.0, velocity_x_hi_m = -1.0;  ///< slice; hi < lo: one pitch from the middle of the screw
  std::string contacts;                  ///< the screw's wall contacts (WallContactDump); empty: none
  std::uint64_t contacts_every_steps = 2000;
  /// Checkpoint file (periodic section only): written every checkpoint_every_s of simulated
  /// time (0: only when the run ends) so that `restart` can continue the run. Empty: none.
  std::string checkpoint;
  double checkpoint_every_s = 0.0;
  double stop_at_s = std::numeric_limits<double>::infinity();  ///< SectionRunOptions's
};

struct PeriodicSectionSpec {
  ConveyorGeometry geometry;
  int pitches = 3;
  ConveyorMaterial material;
  double fill = 1.0;  ///< fraction of the free volume x bulk density to pour in
  double speed_rpm = 50.0;
  SystemConfig::MeshContacts mesh_contacts = SystemConfig::MeshContacts::kNearest;  ///< [case] mesh_contacts
  PourOptions pour;
  int threads = 0;
  double dt_s = 0.0;  ///< 0: rayleigh_fraction x the Rayleigh time
  double rayleigh_fraction = 0.2;
  double max_overlap_fraction = 0.3;  ///< SystemConfig's: a deeper overlap stops the run
  std::uint64_t sample_every_steps = 10;
  SteadyStateOptions steady;  ///< channels flow, torque, power
  ConveyorOutputs outputs;
  /// A checkpoint of this scenario to continue from (no pour; the series CSV is cut back to
  /// what it held then and appended to). Empty: a new run.
  std::string restart;
};

/// Free volume of a periodic section: the trough's cross-section (polygonal bottom as meshed,
/// up to the side walls for a U-trough) x the section length, minus the screw's enclosed
/// volume, m3. O(screw triangles).
double section_free_volume_m3(const ConveyorGeometry& g, int pitches);

/// A built conveyor: the system and what the runners need to know about it.
struct ConveyorSystem {
  std::unique_ptr<System> system;
  std::size_t screw_wall = 0;
  double section_length_m = 0.0;  ///< periodic length (section) or screw length (hopper conveyor)
  double free_volume_m3 = 0.0;    ///< of the section, or of the trough along the screw
  double target_mass_kg = 0.0;    ///< what the pour puts in
  double omega_rad_s = 0.0;       ///< the screw speed the run uses (the pour keeps it at rest)
};

/// Builds the periodic section with the screw at rest and no particles. Throws
/// std::invalid_argument on bad geometry (e.g. pitches < 1, D <= d).
ConveyorSystem make_periodic_section(const PeriodicSectionSpec& spec);

/// What the pour did.
struct PourReport {
  double mass_kg = 0.0;
  std::size_t particles = 0;
  int layers = 0;
  double simulated_s = 0.0;
  bool complete = false;  ///< the target mass went in
};

/// Pours `mass_kg` into `region` (the whole free cross-section, say) in layers (PourOptions),
/// `reject` keeping spheres out of solid parts that are not walls. Steps the system.
PourReport pour_in_layers(System& sys, const Region& region, double mass_kg, const SizeDistribution& sizes,
                          MaterialIndex material, const PourOptions& o,
                          const std::function<bool(const Vec3&, double)>& reject, std::ostream& progress);

/// What a conveyor run measured at steady state (power of the section or of the screw length).
struct ConveyorResult {
  SteadyStateResult steady;  ///< channels: flow kg/s, torque N m, power W
  PourReport pour;
  double free_volume_m3 = 0.0;
  double target_mass_kg = 0.0;
  double fill_measured = 0.0;  ///< mass present / (bulk density x free volume), end of run
  double section_length_m = 0.0;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double wall_s = 0.0;
  // hopper_conveyor only.
  double loop_mass_kg = 0.0;        ///< mass put in at the start
  double present_kg = 0.0;          ///< in the system at the end
  double in_transit_kg = 0.0;       ///< removed at the outlet, not yet back in the hopper
  double max_loop_error_kg = 0.0;   ///< max over the run of |present + in transit - loop mass|
  double outlet_mass_kg = 0.0;      ///< removed at the outlet over the run
  double returned_mass_kg = 0.0;    ///< inserted back into the hopper over the run
  double hopper_level = 0.0;        ///< mass in the hopper / (hopper volume x bulk density), end of run
  std::vector<double> plane_x_m;
  std::vector<SeriesStats> plane_flow_kg_s;
  std::vector<std::string> files;
};

/// Builds the section and pours the material in with the screw at rest, then sets the screw
/// speed for the run (not yet stepped): where run_periodic_section starts turning, and what
/// `auger-dem export liggghts` writes.
ConveyorSystem prepare_periodic_section(const PeriodicSectionSpec& spec, PourReport& pour, std::ostream& progress);

/// Builds, pours, turns the screw and runs to steady state (run_section_to_steady_state),
/// writing the outputs. Throws on a case it cannot build.
ConveyorResult run_periodic_section(const PeriodicSectionSpec& spec, std::ostream& progress);

/// One speed of a speed schedule.
struct SpeedStep {
  double duration_s = 0.0;
  double rpm = 0.0;
};

struct HopperConveyorSpec {
  ConveyorGeometry geometry{0.160, 0.070, 0.075, 0.005, Hand::kRight, ConveyorGeometry::Trough::kUTrough};
  double turns = 10.0;              ///< screw length in pitches
  SystemConfig::MeshContacts mesh_contacts = SystemConfig::MeshContacts::kNearest;  ///< [case] mesh_contacts
  /// Beyond the paper's screw: the pitch at the discharge end (linear in the flight angle from
  /// geometry.s_m) and the outer diameter there (tapered flight); <= 0: as at the inlet end.
  double pitch_end_m = 0.0, outer_diameter_end_m = 0.0;
  double total_mass_kg = 150.0;     ///< material in hopper and trough (paper, Fig. 11) ...
  double scale = 1.0;               ///< ... times this
  ConveyorMaterial material;
  double speed_rpm = 50.0;
  /// Speed steps run in order in place of the one speed run to steady state: the plant's
  /// record (outputs.prefix + "_measured.csv", the measured-data CSV of the diagnosis). The
  /// run begins at the first step's speed when the pour has settled.
  std::vector<SpeedStep> schedule;
  // Hopper over the inlet end: bottom opening hopper_pitches x trough width, top opening and height.
  double hopper_pitches = 2.0;
  double hopper_top_x_m = 0.0, hopper_top_y_m = 0.0;  ///< 0: twice the bottom opening
  double hopper_height_m = 0.0;                       ///< 0: the trough width
  double discharge_m = -1.0;  ///< trough beyond the flight's end before the open end; < 0: half a pitch
  std::size_t planes = 3;     ///< flow planes evenly along the screw
  std::uint64_t feed_every_steps = 100;
  PourOptions pour;
  int threads = 0;
  double dt_s = 0.0;
  double rayleigh_fraction = 0.2;
  double max_overlap_fraction = 0.3;  ///< SystemConfig's: a deeper overlap stops the run
  std::uint64_t sample_every_steps = 10;
  SteadyStateOptions steady;  ///< channels outlet flow, torque, power
  ConveyorOutputs outputs;
};

/// The closed loop: pours total_mass x scale into trough and hopper, turns the screw, removes
/// what passes the open discharge end (and anything that falls outside the trough), feeds
/// that mass back into the hopper top, and runs to steady state on the outlet flow and the
/// torque. ConveyorResult::steady's flow channel is the outlet flow. With a schedule it runs
/// the schedule instead and ConveyorResult::steady stays empty.
ConveyorResult run_hopper_conveyor(const HopperConveyorSpec& spec, std::ostream& progress);

}  // namespace auger::dem
