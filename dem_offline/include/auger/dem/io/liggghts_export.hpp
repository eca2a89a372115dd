#pragma once
/// The same case for LIGGGHTS 3.8 (`auger-dem export liggghts`): a built system written as a
/// LIGGGHTS deck, so that both codes run one case from one state and can be compared
/// (scripts/crosscheck.sh, docs/study/crosscheck.md).
#include <cstdint>
#include <string>
#include <vector>

#include "auger/dem/core/system.hpp"

namespace auger::dem {

struct LiggghtsDeckOptions {
  std::string dir;                 ///< folder to write (created when missing)
  std::size_t screw_wall = 0;      ///< the turning mesh whose force and torque the series holds
  double flow_length_m = 0.0;      ///< Q = sum m v_axis / flow_length_m (the section length)
  double run_s = 0.0;              ///< simulated time to run from the present state, s
  std::uint64_t sample_every_steps = 10;
  std::string title;               ///< one line for the deck's head
  std::uint64_t contacts_every_steps = 0;  ///< > 0: the meshes' contacts into contacts.dump this often
};

/// What was written.
struct LiggghtsDeck {
  std::string deck;                ///< path of the input script (in.auger)
  std::vector<std::string> files;  ///< every file written, the deck first
  std::uint64_t steps = 0;         ///< steps the deck runs
  int screw_mesh_index = 0;        ///< the screw's index among the meshes (contacts.dump's column 7)
  /// Where LIGGGHTS's physics differs from auger-dem's for this case, one line each (also in
  /// the deck's head): the comparison must name them.
  std::vector<std::string> differences;
};

/// Writes `in.auger`, `particles.data` (positions, radii, densities, velocities and spins as
/// they are now), one ASCII STL per mesh in its present pose, and a deck that sets the same
/// materials, pairs, contact law, walls, mesh rotation, gravity, timestep and start time, and
/// prints every sample_every_steps steps `series.csv`: t_s, Q_kg_s, torque_N_m (about the
/// screw axis, from the axis point), Tx/Ty/Tz_N_m and Fx/Fy/Fz_N (torque and force of the
/// particles on the screw). Initializes the system when it was not yet.
/// Throws std::invalid_argument naming what LIGGGHTS cannot be told: inlets, outlets, flow
/// planes, a plane not normal to x, y or z, a cylinder not along x, y or z, a cylinder with an
/// active start, a mesh turning about an axis other than x, y or z, pairs with different
/// rolling laws, EPSD rolling, cohesion, a contact law other than hertz_mindlin.
/// Throws std::runtime_error when a file cannot be written.
LiggghtsDeck write_liggghts_deck(System& sys, const LiggghtsDeckOptions& o);

}  // namespace auger::dem
