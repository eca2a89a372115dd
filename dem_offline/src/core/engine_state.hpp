#pragma once
// Private to the engine core: System::Impl (walls and meshes, the pair table, the neighbour
// list, the contact histories and the thread buffers) and the small types and functions the
// core files share. Which file does what:
//   system.cpp                  set-up (pair table, timestep, history layout), walls, read-outs
//   core/contact_history.hpp    the store of the laws' extra contact history, and its layout
//   core/neighbor_list.cpp      cell grid, half list, history carry-over (System::rebuild)
//   core/wall_detection.hpp     plane, cylinder and mesh contact detection (inline, per particle)
//   core/wall_probe.cpp         touches_wall(), the probe before and during a run
//   core/facet_rule.cpp         LIGGGHTS's per-facet mesh contact rule (MeshContacts::kPerFacet)
//   core/forces.cpp             the force evaluation: pairs, thread sums, wall contacts, checks
//   core/integrator.cpp         velocity Verlet (System::step)
//   core/particle_set.cpp       particles added, grown into and removed during a run
//   core/engine_checkpoint.cpp  the engine's part of a checkpoint
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/dem/core/vec3.hpp"
#include "auger/dem/walls/walls.hpp"
#include "core/contact_history.hpp"

namespace auger::dem::engine {

constexpr int kWallSlots = 4;  // wall contacts with history per particle
constexpr int kMaxWallContacts = 16;
constexpr std::size_t kMaxHistoryBlocks = 2;  // extra history per contact, blocks of 3 doubles

enum class WallKind : std::uint8_t { kPlane, kCylinder, kMesh };

struct MeshState {
  RotatingMesh def;
  MeshBins bins;
  Rot3 rot;  // mesh frame -> world, current
  double angle = 0.0;
  // Per particle: triangle | (shift + 1) << 30, and its distance at the last build (m).
  std::vector<std::vector<std::pair<std::uint32_t, float>>> cand;
  std::vector<Vec3> build_pos;  // mesh-frame position at the last candidate build
  std::vector<std::uint8_t> facet_bits;  // MeshContacts::kPerFacet: active features (core/facet_rule.hpp)
};

struct WallDef {
  WallKind kind;
  std::size_t index;  // into planes / cylinders / meshes
  std::string name;
  MaterialIndex material;
  bool enabled = true;
};

/// The history of one wall contact of a particle; its extra history is the same slot's row of
/// EngineState::wall_hist.
struct WallSlot {
  std::uint32_t key = 0;  // wall index + 1; 0: empty
  Vec3 n;
  Vec3 shear;
};

/// A wall contact found by the detection, before its force.
struct WallContact {
  std::uint32_t wall;
  double overlap;
  Vec3 n;       // from the wall toward the particle, world frame
  Vec3 v_wall;  // wall velocity at the contact point
  Vec3 w_wall;  // wall angular velocity
  Vec3 lever;   // contact point minus the wall axis point (for torque)
  Vec3 axis;    // wall axis (moving walls)
};

/// A touch of a mesh triangle, in the mesh frame.
struct Hit {
  double d;
  Vec3 q, n;
  std::uint32_t tri;
  Feature f;
};

/// What one thread sums during a force evaluation.
/// A list entry of the pair loop's screen (forces.cpp): the entry, its squared distance, the
/// wrapped offset to the other centre and the tangential history before this step.
struct PairTouch {
  std::uint32_t k;
  double r2;
  Vec3 d;
  Vec3 shear;
};

struct ThreadAcc {
  std::vector<Vec3> f, t;
  std::vector<WallLoad> loads;
  double dissipated = 0.0, elastic = 0.0;
  std::size_t contacts = 0;
  double max_overlap_ratio = 0.0;
  std::int64_t max_overlap_wall = -1;  ///< the wall of the deepest overlap; -1: a pair
  std::vector<WallContactRecord> record;  ///< the recorded wall's contacts (record_wall >= 0)
  std::vector<PairTouch> touch;           ///< the pair screen's entries, kept between steps
};

/// The periodic boundary as the contact code needs it: axis (-1: none), length, half length.
struct PeriodicFrame {
  int pa = -1;
  double L = 0.0;
  double half = 0.0;
  explicit PeriodicFrame(const Periodic& pb)
      : pa(pb.axis), L(pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0), half(0.5 * (pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0)) {}
};

inline double wrap_delta(double d, double L, double half) {
  if (d > half) return d - L;
  if (d < -half) return d + L;
  return d;
}

// Minimum image along the periodic axis pa (-1: none).
inline void wrap_axis(Vec3& d, int pa, double L, double half) {
  switch (pa) {
    case 0: d.x = wrap_delta(d.x, L, half); break;
    case 1: d.y = wrap_delta(d.y, L, half); break;
    case 2: d.z = wrap_delta(d.z, L, half); break;
    default: break;
  }
}

/// The engine state behind System (System::Impl is this).
struct EngineState {
  std::vector<PlaneWall> planes;
  std::vector<CylinderWall> cylinders;
  std::vector<std::unique_ptr<MeshState>> meshes;
  std::vector<WallDef> walls;
  std::vector<WallLoad> loads;
  std::vector<PairCoefficients> pair;  // nmat x nmat
  std::size_t nmat = 0;
  bool any_full_rolling = false;  // some pair that can meet has a rolling law of the full loop (EPSD)
  bool any_cohesion = false;      // some pair that can meet is cohesive
  std::vector<double> cylinder_start;  // per cylinder: axial start of its active part, m

  // Neighbour list (half, CSR) with tangential history.
  std::vector<std::uint32_t> offset;
  std::vector<ParticleIndex> nbr;
  std::vector<Vec3> shear;
  HistoryLayout hist;       // where each law's extra history lies in a row
  HistoryStore pair_hist;   // extra history per list entry (empty when no law keeps any)
  std::vector<Vec3> x0;     // positions at the last rebuild
  double skin = 0.0;
  double r_max = 0.0;

  std::vector<WallSlot> slots;  // kWallSlots per particle
  HistoryStore wall_hist;       // extra history per wall slot (kWallSlots rows per particle)
  std::vector<ThreadAcc> acc;
  int nthreads = 1;
  std::int64_t record_wall = -1;           // System::record_wall_contacts
  std::vector<WallContactRecord> record;   // its contacts at the last force evaluation

  // scratch for rebuilds
  std::vector<std::uint32_t> cell_of, cell_start, order;
};

}  // namespace auger::dem::engine

namespace auger::dem {
struct System::Impl : engine::EngineState {};
}  // namespace auger::dem
