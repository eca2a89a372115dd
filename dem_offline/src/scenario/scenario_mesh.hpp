#pragma once
// A [[mesh]] table (or a conveyor kind's geometry) to a RotatingMesh: an STL file or one of the
// generators of screw_geometry.hpp with its parameters in mm and degrees, as `auger-dem mesh`
// takes them, plus rotation and an optional transform. Private to dem_offline/src.
#include <string>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/walls/walls.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

/// Builds the mesh of a [[mesh]] table. Keys (lengths mm, angles deg):
///   name, material, stl + scale (file units to m; relative paths from the scenario's folder)
///   or generator = "screw" | "trough" | "tube" | "hopper" with that generator's keys;
///   translate_mm = [x, y, z], rotate_y_deg (about the y axis through the origin, after the
///   translation: an inclined conveyor); axis_point_mm, axis_dir, speed_rpm (turning, right-handed
///   about axis_dir). The axis turns with rotate_y_deg.
RotatingMesh mesh_from_toml(const tomlkeys::Keys& k, const std::string& scenario_dir, MaterialIndex material);

/// Turns every vertex of `mesh` by angle_rad about the y axis through the origin.
void rotate_mesh_about_y(TriangleMesh& mesh, double angle_rad);

/// The folder of a file path ("" for none), with a trailing '/'.
std::string folder_of(const std::string& path);

}  // namespace auger::dem
