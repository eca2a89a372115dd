#pragma once
/// The DEM system: particles, contacts, walls, periodic boundary and the integrator.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/particles.hpp"
#include "auger/dem/regions/regions.hpp"
#include "auger/dem/core/vec3.hpp"
#include "auger/dem/walls/walls.hpp"

namespace auger::dem {

class ByteWriter;
class ByteReader;

/// A periodic boundary along one coordinate axis: x_axis in [lo, hi) wraps.
struct Periodic {
  int axis = -1;  ///< 0, 1, 2, or -1 for none
  double lo_m = 0.0;
  double hi_m = 0.0;
};

struct SystemConfig {
  Vec3 gravity_m_s2{0.0, 0.0, -9.81};
  double dt_s = 0.0;               ///< timestep; 0: rayleigh_fraction x the smallest Rayleigh time
  double rayleigh_fraction = 0.2;  ///< used when dt_s is 0
  /// dt larger than this fraction of the Rayleigh time is rejected as unstable.
  double max_rayleigh_fraction = 0.5;
  double skin_m = 0.0;             ///< neighbour-list skin; 0: 0.25 x the largest radius
  Periodic periodic;
  bool track_energy = false;       ///< sum dissipation and elastic energy every step (slower)
  int threads = 0;                 ///< OpenMP threads; 0: the OpenMP default, one per 2000 particles at most
  /// An overlap above this fraction of the effective radius stops the run as unstable.
  double max_overlap_fraction = 0.3;
  /// The largest radius the lists are built for (m); 0: the largest present or due from an
  /// inlet at initialize(). Particles added later may not be larger.
  double max_radius_m = 0.0;
  /// Which touches of a sphere with a triangle mesh count. kNearest: one contact per touch of
  /// the surface (the nearest feature; neighbours of the same smooth or convex surface and
  /// shared edges and corners once). kPerFacet: LIGGGHTS 3.8's rule, one contact per triangle
  /// whose face or owned edge or corner the sphere touches: near a convex edge a sphere then
  /// touches one face and the other's edge, up to twice the force of its overlap (the
  /// cross-code check, docs/study/crosscheck.md; not for production runs).
  enum class MeshContacts : std::uint8_t { kNearest, kPerFacet } mesh_contacts = MeshContacts::kNearest;
};

/// Energy bookkeeping (valid when SystemConfig::track_energy is on).
struct EnergyLedger {
  double dissipated_J = 0.0;  ///< cumulative: dashpots, friction slip, rolling resistance, less the
                              ///< tangential spring's stiffness change (hertz_mindlin.hpp)
  double elastic_J = 0.0;     ///< stored in the contact springs at the last step
  double wall_work_J = 0.0;   ///< cumulative work of moving walls on the particles
};

/// A DEM system. Build it (materials, particles, walls), then step(). Deterministic for a given
/// thread count. Not copyable; one system per run.
class System {
 public:
  System(MaterialTable materials, SystemConfig config);
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  /// Adds a sphere; returns its id (ids are never reused). Radius m, velocity m/s. Throws on
  /// radius <= 0 or a material without a density. During a run the neighbour lists are rebuilt
  /// before the next step; the sphere should not overlap others (its first half-step feels
  /// gravity only) and may not be larger than the radius the lists were built for.
  std::uint32_t add_particle(const Vec3& x, const Vec3& v, double radius_m, MaterialIndex material,
                             const Vec3& w = Vec3{});
  /// Inserts spheres at random free positions (InsertSpec, regions.hpp), before or during a run.
  /// O(inserted x attempts) plus one pass over the particles. Throws std::invalid_argument on a
  /// bad spec (no target, region too small for the spheres).
  InsertReport insert(const InsertSpec& spec);

  /// Inlets, outlets and flow planes (regions.hpp), processed by step(); each returns its index.
  /// Allowed before and during a run; a system without any costs nothing per step.
  std::size_t add_inlet(Inlet inlet);
  std::size_t add_outlet(Outlet outlet);
  std::size_t add_flow_plane(FlowPlane plane);
  /// Hands an inlet extra mass to insert (kg), e.g. what an outlet removed (closed loop).
  void feed_inlet(std::size_t inlet, double mass_kg);
  std::size_t inlet_count() const;
  std::size_t outlet_count() const;
  std::size_t flow_plane_count() const;
  const Tally& inlet_tally(std::size_t inlet) const;
  const Tally& outlet_tally(std::size_t outlet) const;
  const Tally& flow_plane_tally(std::size_t plane) const;
  /// The particles an outlet with keep_removed has removed since the last call.
  std::vector<RemovedParticle> take_removed(std::size_t outlet);
  /// Starts a new interval for the interval parts of every tally.
  void begin_interval();
  /// Simulated time at the last begin_interval() (0 before), s.
  double interval_start_s() const;
  /// Mass and count added and removed since the start.
  const MassLedger& mass_ledger() const;
  /// The largest radius the lists are built for, m (0 before initialize()).
  double max_radius_m() const;
  /// Whether a sphere of radius r (m) at x would touch a wall or mesh in their current pose
  /// (a plane: on or behind it within r). A centre deep inside a thick mesh is not detected:
  /// use InsertSpec::reject for that. O(walls + triangles in one bin).
  bool touches_wall(const Vec3& x, double r_m) const;

  /// Writes the full dynamic state to a checkpoint file (checkpoint.hpp): particles, contact
  /// histories, mesh angles and speeds, time, step count, inlet RNG states, tallies and the
  /// ledgers, and `user` bytes (e.g. a runner's own state). Initializes the system first.
  /// Throws std::runtime_error on I/O failure.
  void write_checkpoint(const std::string& path, const std::string& user = {});
  /// Restores a checkpoint into a system built with the same materials, config, walls, meshes,
  /// inlets, outlets and planes, before its first step; particles added so far are replaced.
  /// The run then continues bit-identically to the one that wrote it (same thread count).
  /// Returns the `user` bytes. Throws std::runtime_error naming the file and what is wrong.
  std::string restore_checkpoint(const std::string& path);
  /// Walls; each returns its wall index (for wall_load()). Allowed only before the first step.
  std::size_t add_plane(PlaneWall wall);
  std::size_t add_cylinder(CylinderWall wall);
  std::size_t add_mesh(RotatingMesh mesh);

  /// Checks the setup, fixes the timestep and builds the lists. Called by the first step().
  /// Throws std::runtime_error when the timestep is unstable or a material pair is missing.
  void initialize();
  /// Advances n steps (velocity Verlet for translation and rotation).
  /// Throws std::runtime_error when an overlap shows the run has gone unstable.
  void step(std::uint64_t n = 1);
  /// Sets a rotating mesh's angular speed (rad/s) from now on.
  void set_mesh_omega(std::size_t wall, double omega_rad_s);
  /// Switches a wall off (no contacts, no load) or on again, from the next force evaluation;
  /// allowed at any time. Its contacts' histories are dropped when it is off.
  void set_wall_enabled(std::size_t wall, bool enabled);
  bool wall_enabled(std::size_t wall) const;
  /// A cylinder acts only on particles whose centre lies at axial_m or beyond along its axis,
  /// measured from its point (m; default -infinity): moving it up lifts the tube off a heap.
  /// Allowed at any time. Throws std::invalid_argument when the wall is not a cylinder.
  void set_cylinder_start(std::size_t wall, double axial_m);

  double time_s() const { return time_; }
  double dt_s() const { return dt_; }
  std::uint64_t steps() const { return steps_; }
  /// The smallest Rayleigh time over the particles, s.
  double rayleigh_time_s() const;
  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  const MaterialTable& materials() const { return materials_; }
  const SystemConfig& config() const { return cfg_; }
  std::size_t wall_count() const;
  const WallLoad& wall_load(std::size_t wall) const;
  /// From the next force evaluation on, keep each contact of this wall (wall_contact_record());
  /// a negative wall stops. A diagnosis: it costs a branch per wall contact when off.
  void record_wall_contacts(std::int64_t wall);
  /// The recorded contacts of the last force evaluation, in particle order.
  const std::vector<WallContactRecord>& wall_contact_record() const;
  const std::string& wall_name(std::size_t wall) const;
  /// The current turn of a rotating mesh, rad.
  double mesh_angle_rad(std::size_t wall) const;
  const RotatingMesh& mesh(std::size_t wall) const;
  /// A wall as it was added, for writers of other codes' input: exactly one of the pointers
  /// is set. cylinder_start_m: see set_cylinder_start (-infinity when never set).
  struct WallView {
    const PlaneWall* plane = nullptr;
    const CylinderWall* cylinder = nullptr;
    const RotatingMesh* mesh = nullptr;
    double cylinder_start_m = 0.0;
    bool enabled = true;
  };
  WallView wall_view(std::size_t wall) const;

  double kinetic_energy_J() const;
  /// Mass-weighted root-mean-square particle speed, m/s (0 without particles): how far from rest.
  double rms_speed_m_s() const;
  /// -sum m g . x, J (zero at the origin).
  double potential_energy_J() const;
  const EnergyLedger& energy() const { return ledger_; }
  /// Contacts with overlap at the last force evaluation (pairs and walls).
  std::size_t contact_count() const { return contacts_; }
  /// sum m v_axis, kg m/s.
  double momentum(int axis) const;
  std::uint64_t rebuilds() const { return rebuilds_; }
  /// Bytes of all per-particle state (particles, lists, histories) divided by the count.
  double bytes_per_particle() const;
  int threads() const;

 private:
  struct Impl;
  struct Regions;
  MaterialTable materials_;
  SystemConfig cfg_;
  Particles p_;
  EnergyLedger ledger_;
  double time_ = 0.0;
  double dt_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  std::size_t contacts_ = 0;
  bool initialized_ = false;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<Regions> regions_;
  std::uint32_t next_id_ = 0;
  bool pending_rebuild_ = false;  // particles added since the last list build
  bool regions_active_ = false;   // any inlet, outlet or plane

  // The engine core is split by job over src/core/ (its engine_state.hpp holds Impl).
  // Neighbour list and history carry-over (core/neighbor_list.cpp).
  void rebuild();
  // Forces and torques of gravity, pairs and walls (core/forces.cpp).
  void compute_forces();
  // The contact loop, compiled once per combination of non-default laws in use and of energy
  // bookkeeping on or off.
  template <bool kFullRolling, bool kCohesion, bool kEnergy>
  void compute_forces_with();
  // Set-up of initialize() without the first list build and force evaluation.
  void setup();
  // Keeps the per-particle engine state in step with appended particles (core/particle_set.cpp).
  void grow_engine_state(std::size_t old_n);
  // Removes the particles marked non-zero, keeping lists and histories of the others.
  void remove_marked(const std::vector<char>& gone);
  // Step hooks for regions (system_regions.cpp).
  void regions_before_drift();
  void regions_after_drift();
  void regions_end_of_step();
  // The engine's part of a checkpoint (core/engine_checkpoint.cpp).
  void save_engine(ByteWriter& w) const;
  void load_engine(ByteReader& r);
  void save_regions(ByteWriter& w) const;
  void load_regions(ByteReader& r);
};

}  // namespace auger::dem
