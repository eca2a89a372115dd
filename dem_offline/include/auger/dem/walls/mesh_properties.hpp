#pragma once
/// Whole-mesh measures: enclosed volume, surface area, and the edges that keep a mesh from being
/// closed. For checks of generated and imported meshes.
#include <cstddef>

#include "auger/dem/walls/mesh.hpp"

namespace auger::dem {

/// Volume enclosed by a closed mesh with outward normals, m3 (divergence theorem; negative when
/// the normals point inward). open_axis (0..2) allows a mesh that is open only where planes
/// normal to that axis cut it (a periodic screw's two cuts, a trough's open top, a hopper's
/// openings): the integrand then has no component along that axis, so the missing planar faces
/// add nothing. O(triangles).
double enclosed_volume(const TriangleMesh& mesh, int open_axis = -1);

/// Total area of the triangles, m2.
double surface_area(const TriangleMesh& mesh);

/// Number of edges not shared by exactly two triangles, matched by TriangleMesh::topology (so a
/// mesh welded with a period counts its periodic cuts as joined); 0 for a closed manifold
/// surface. O(triangles log triangles).
std::size_t open_edge_count(const TriangleMesh& mesh);

}  // namespace auger::dem
