#pragma once
// Private to the engine core: LIGGGHTS 3.8's rule for which features of a mesh triangle make
// contacts (SystemConfig::MeshContacts::kPerFacet), as a bit set per triangle: bit 0 the face,
// bits 1-3 its edges 01, 12, 20, bits 4-6 its corners 0, 1, 2. An edge shared by two triangles
// that are not coplanar belongs to the one of higher index, a coplanar one to neither; a
// corner belongs to the triangle of highest index around it, and to none where no edge around
// it is active (a flat region). Used for the cross-code check only: a sphere near a convex
// edge then touches the face of one triangle and the edge of the other (docs/dem.md).
#include <cstdint>
#include <vector>

#include "auger/dem/walls/mesh.hpp"

namespace auger::dem::engine {

std::vector<std::uint8_t> per_facet_active_features(const TriangleMesh& mesh);

/// The bit of a feature in per_facet_active_features.
inline std::uint8_t feature_bit(Feature f) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(f)); }

/// Two triangles' normals as LIGGGHTS calls them coplanar (|cos| >= 1 - 1e-5).
bool coplanar_normals(const Vec3& a, const Vec3& b);

}  // namespace auger::dem::engine
