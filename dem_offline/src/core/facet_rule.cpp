// LIGGGHTS 3.8's per-facet contact rule computed for a mesh (core/facet_rule.hpp): which face,
// edges and corners of each triangle make contacts. Only for the cross-code check (kPerFacet).
#include "core/facet_rule.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace auger::dem::engine {

bool coplanar_normals(const Vec3& a, const Vec3& b) { return std::fabs(dot(a, b)) >= 1.0 - 1e-5; }

std::vector<std::uint8_t> per_facet_active_features(const TriangleMesh& mesh) {
  const std::size_t nt = mesh.triangle_count();
  auto topo = [&](std::size_t t, int k) { return mesh.topology[mesh.triangles[3 * t + static_cast<std::size_t>(k)]]; };
  std::vector<Vec3> normal(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3& a = mesh.vertices[mesh.triangles[3 * t]];
    const Vec3 n = cross(mesh.vertices[mesh.triangles[3 * t + 1]] - a, mesh.vertices[mesh.triangles[3 * t + 2]] - a);
    const double l = norm(n);
    normal[t] = l > 0 ? n * (1.0 / l) : Vec3{};
  }
  // Edges: (lower, higher topology id) -> the (triangle, edge) pairs that have it.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::size_t, int>>> edges;
  for (std::size_t t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = topo(t, e), b = topo(t, (e + 1) % 3);
      edges[{std::min(a, b), std::max(a, b)}].emplace_back(t, e);
    }
  std::vector<std::uint8_t> bits(nt, feature_bit(Feature::kFace));
  const Feature edge_feature[3] = {Feature::kEdge01, Feature::kEdge12, Feature::kEdge20};
  for (const auto& [key, owners] : edges) {
    if (owners.size() == 1) {
      bits[owners[0].first] |= feature_bit(edge_feature[owners[0].second]);
      continue;
    }
    // The highest triangle owns the edge, unless all around it are coplanar.
    const auto top = *std::max_element(owners.begin(), owners.end());
    bool flat = true;
    for (const auto& o : owners) flat = flat && coplanar_normals(normal[o.first], normal[top.first]);
    if (!flat) bits[top.first] |= feature_bit(edge_feature[top.second]);
  }
  // Corners: the highest triangle around a vertex owns it, if an edge around it is active.
  std::map<std::uint32_t, std::vector<std::pair<std::size_t, int>>> corners;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) corners[topo(t, k)].emplace_back(t, k);
  const Feature corner_feature[3] = {Feature::kVertex0, Feature::kVertex1, Feature::kVertex2};
  const std::uint8_t edge_bits = feature_bit(Feature::kEdge01) | feature_bit(Feature::kEdge12) | feature_bit(Feature::kEdge20);
  for (const auto& [v, around] : corners) {
    bool any_edge = false;
    for (const auto& a : around) {
      // Of this triangle's edges, the two that meet at corner k: k-1 -> k and k -> k+1.
      const int k = a.second;
      const std::uint8_t at_corner = feature_bit(edge_feature[k]) | feature_bit(edge_feature[(k + 2) % 3]);
      any_edge = any_edge || (bits[a.first] & edge_bits & at_corner) != 0;
    }
    if (!any_edge) continue;
    const auto top = *std::max_element(around.begin(), around.end());
    bits[top.first] |= feature_bit(corner_feature[top.second]);
  }
  return bits;
}

}  // namespace auger::dem::engine
