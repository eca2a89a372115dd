#pragma once
/// Analytic walls and meshes that turn about an axis.
#include <cstdint>
#include <string>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

/// An infinite static plane; particles live on the side its normal points to.
struct PlaneWall {
  Vec3 point;
  Vec3 normal{0, 0, 1};  ///< normalised on add
  MaterialIndex material = 0;
  std::string name = "plane";
};

/// An infinite static cylinder about an axis. inside = true: particles inside a tube;
/// false: particles outside a shaft.
struct CylinderWall {
  Vec3 point;
  Vec3 axis{1, 0, 0};  ///< normalised on add
  double radius_m = 0.1;
  bool inside = true;
  MaterialIndex material = 0;
  std::string name = "cylinder";
};

/// A triangle mesh that turns about an axis at a prescribed angular speed (0 for a static
/// mesh). The mesh is given in its own frame, which equals the world frame at t = 0; at time t
/// it is turned by omega t about axis_dir through axis_point (right-handed).
struct RotatingMesh {
  TriangleMesh mesh;
  Vec3 axis_point;
  Vec3 axis_dir{1, 0, 0};  ///< normalised on add
  double omega_rad_s = 0.0;
  MaterialIndex material = 0;
  std::string name = "mesh";
};

/// One contact of a particle with a wall in a force evaluation, as System::record_wall_contacts
/// keeps it: where the wall's load comes from (the torque split over a screw's faces, rim and
/// shaft, and the spheres pinched under its rim).
struct WallContactRecord {
  std::uint32_t particle = 0;
  Vec3 point;                       ///< contact point, world frame
  Vec3 force_on_particle_N;         ///< the wall's force on the particle
  Vec3 rolling_torque_on_particle_N_m;
  double overlap_m = 0.0;
};

/// The load of the particles on one wall over the last step.
struct WallLoad {
  Vec3 force_N;                  ///< total force of the particles on the wall
  double axial_torque_N_m = 0.0; ///< about the wall's axis (meshes and cylinders), rolling torque included
  double rolling_torque_N_m = 0.0;  ///< the part of axial_torque_N_m from rolling resistance
  double power_W = 0.0;          ///< power the wall puts into the particles (= -torque omega), W
  double work_J = 0.0;           ///< power integrated since the start, J
  std::size_t contacts = 0;
};

}  // namespace auger::dem
