#pragma once
/// Where a screw's torque comes from, in either code: the screw's wall contacts written at
/// sample steps (ours by WallContactDump, LIGGGHTS's by `compute wall/gran/local` in a dump
/// local), split by where they touch the screw (flight faces, rim, shaft), and the spheres
/// pinched between the rim and the trough counted with their forces. The cross-code check
/// (docs/study/crosscheck.md) reads both codes' contacts through this one rule.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

class System;

/// Writes the contacts of one wall every `every_steps` steps to a CSV:
/// t_s,particle,radius_m,cx,cy,cz,px,py,pz,fx,fy,fz (contact point, particle centre, the
/// wall's force on the particle; world frame, SI). Call before_step and after_step around
/// each System::step.
class WallContactDump {
 public:
  WallContactDump(const std::string& path, std::size_t wall, std::uint64_t every_steps, const System& sys);
  void before_step(System& sys);
  void after_step(System& sys);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::size_t wall_;
  std::uint64_t every_;
  bool armed_ = false;
};

/// The screw and trough as the census classifies contacts (the axis along x or any direction;
/// a U-trough's open side is +z, up).
struct CensusGeometry {
  Vec3 axis_point;
  Vec3 axis_dir{1, 0, 0};
  double rim_radius_m = 0.0;     ///< the flights' outer radius
  double shaft_radius_m = 0.0;
  double trough_radius_m = 0.0;  ///< the tube's, or the U-trough's bottom and half width
  bool u_trough = false;
  double particle_radius_m = 0.0;  ///< for files without radii (LIGGGHTS's); 0: the file gives them
  /// A contact within this distance of the rim radius is a rim contact (the rim face and its
  /// corners), within it of the shaft radius a shaft contact; the rest are flight faces.
  double band_m = 3e-4;
};

/// Mean per sample of one group of contacts.
struct CensusGroup {
  double contacts = 0.0;        ///< contacts with a force
  double spheres = 0.0;         ///< distinct particles among them (a sphere may touch twice)
  double torque_N_m = 0.0;      ///< of the contacts' forces on the screw about its axis
  double normal_N = 0.0;        ///< mean normal force of a contact in the group
  double tangential_N = 0.0;    ///< mean tangential force of a contact
  double mobilised = 0.0;       ///< mean |F_t| / |F_n| of a contact (at the friction coefficient: sliding)
};

struct ContactCensus {
  std::size_t samples = 0;
  double from_s = 0.0, to_s = 0.0;
  CensusGroup flight, rim, shaft, all;
  CensusGroup pinched;  ///< rim contacts of spheres that also overlap the trough
};

/// Reads a contact file (our CSV, or a LIGGGHTS dump local with columns contact point,
/// particle position, mesh index, triangle, atom id, force: `compute wall/gran/local pos id
/// force`; t0_s plus its step times dt_s gives the time, and only mesh `mesh_index` is counted) and
/// averages over the samples at t >= from_s. Throws std::runtime_error naming the file and
/// line of a malformed row, or when no sample lies in the window.
ContactCensus census_of_contacts(const std::string& path, const CensusGeometry& g, double from_s, double dt_s = 0.0,
                                 int mesh_index = 0, double t0_s = 0.0);

}  // namespace auger::dem
