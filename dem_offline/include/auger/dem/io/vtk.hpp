#pragma once
/// VTK XML snapshots for ParaView: particles as .vtu points, meshes as .vtp polygons (ASCII).
#include <string>

#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

/// Writes the particles (points with radius, id, velocity, angular velocity) to a .vtu file.
/// Throws std::runtime_error naming the file when it cannot be written.
void write_particles_vtu(const System& sys, const std::string& path);

/// Writes a mesh to a .vtp file, turned by angle_rad about axis_dir through axis_point (its pose
/// at that time). Throws std::runtime_error naming the file when it cannot be written.
void write_mesh_vtp(const TriangleMesh& mesh, const std::string& path, const Vec3& axis_point = {},
                    const Vec3& axis_dir = {1, 0, 0}, double angle_rad = 0.0);

}  // namespace auger::dem
