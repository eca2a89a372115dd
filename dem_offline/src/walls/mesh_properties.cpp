// Whole-mesh measures for checking generated and imported meshes (mesh_properties.hpp): enclosed
// volume, surface area and the count of edges that keep a mesh from being closed.
#include "auger/dem/walls/mesh_properties.hpp"
#include "auger/dem/errors.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace auger::dem {

double enclosed_volume(const TriangleMesh& mesh, int open_axis) {
  if (open_axis < -1 || open_axis > 2)
    throw BadInput<std::invalid_argument>("enclosed_volume: open_axis must be -1, 0, 1 or 2");
  double v = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3& a = mesh.vertices[mesh.triangles[3 * t]];
    const Vec3& b = mesh.vertices[mesh.triangles[3 * t + 1]];
    const Vec3& c = mesh.vertices[mesh.triangles[3 * t + 2]];
    const Vec3 n = cross(b - a, c - a);  // twice the area times the unit normal
    if (open_axis < 0) {
      v += dot(a, n) / 6.0;  // F = r / 3
    } else {
      // F = (r without its open_axis part) / 2, linear: its flux is F(centroid) . n area.
      Vec3 g = (a + b + c) * (1.0 / 3.0);
      g.at(open_axis) = 0.0;
      v += dot(g, n) / 4.0;
    }
  }
  return v;
}

double surface_area(const TriangleMesh& mesh) {
  double s = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3& a = mesh.vertices[mesh.triangles[3 * t]];
    s += 0.5 * norm(cross(mesh.vertices[mesh.triangles[3 * t + 1]] - a, mesh.vertices[mesh.triangles[3 * t + 2]] - a));
  }
  return s;
}

std::size_t open_edge_count(const TriangleMesh& mesh) {
  auto id = [&](std::uint32_t v) { return mesh.topology.size() == mesh.vertices.size() ? mesh.topology[v] : v; };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = id(mesh.triangles[3 * t + k]), b = id(mesh.triangles[3 * t + (k + 1) % 3]);
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  std::size_t open = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) ++open;
    i = j;
  }
  return open;
}

}  // namespace auger::dem
