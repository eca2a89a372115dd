// System::touches_wall(): whether a sphere would touch a wall or mesh, the probe that inlets
// and insert() use before and during a run (the force loop's detection is core/wall_detection.hpp).
#include <algorithm>
#include <vector>

#include "core/engine_state.hpp"
#include "core/system_regions.hpp"

namespace auger::dem {

bool System::touches_wall(const Vec3& x, double r) const {
  const Impl& m = *impl_;
  for (const PlaneWall& pl : m.planes)
    if (dot(x - pl.point, pl.normal) < r) return true;
  for (const CylinderWall& cy : m.cylinders) {
    Vec3 d = x - cy.point;
    d -= dot(d, cy.axis) * cy.axis;
    const double rl = norm(d);
    if (cy.inside ? rl + r > cy.radius_m : rl - r < cy.radius_m) return true;
  }
  if (m.meshes.empty()) return false;
  // Before the first step the meshes have no bins yet: build probe bins on demand.
  std::vector<MeshBins>& probe = regions_->probe_bins;
  if (!initialized_ && (probe.size() != m.meshes.size() || regions_->probe_margin_m < r)) {
    regions_->probe_margin_m = std::max(r, 2.0 * regions_->probe_margin_m);
    probe.clear();
    for (const auto& ms : m.meshes)
      probe.emplace_back(ms->def.mesh, regions_->probe_margin_m, std::max(regions_->probe_margin_m, 1e-3));
  }
  const int pa = cfg_.periodic.axis;
  const double L = pa >= 0 ? cfg_.periodic.hi_m - cfg_.periodic.lo_m : 0.0;
  for (std::size_t k = 0; k < m.meshes.size(); ++k) {
    const engine::MeshState& ms = *m.meshes[k];
    const MeshBins& bins = initialized_ ? ms.bins : probe[k];
    const RotatingMesh& rm = ms.def;
    const Vec3 pm = Rot3::about(rm.axis_dir, ms.angle).apply_inverse(x - rm.axis_point) + rm.axis_point;
    for (int sh = pa >= 0 ? -1 : 0; sh <= (pa >= 0 ? 1 : 0); ++sh) {
      Vec3 q = pm;
      if (pa >= 0) q.at(pa) -= sh * L;
      const TriangleIndex *b, *e;
      bins.query(q, b, e);
      for (; b != e; ++b) {
        const std::uint32_t* tv = &rm.mesh.triangles[3 * *b];
        Feature ft;
        const Vec3 cp = closest_point_on_triangle(q, rm.mesh.vertices[tv[0]], rm.mesh.vertices[tv[1]],
                                                  rm.mesh.vertices[tv[2]], ft);
        if (norm2(q - cp) < r * r) return true;
      }
    }
  }
  return false;
}

}  // namespace auger::dem
