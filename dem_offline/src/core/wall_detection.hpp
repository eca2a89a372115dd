#pragma once
// Private to the engine core: wall and mesh contact detection of a particle, planes, cylinders
// and turning meshes (candidate lists, exact hits, one contact per touch). Inline: the wall pass
// of the force loop (core/forces.cpp) inlines it whole, as a call per particle costs about 40
// instructions more per particle and step (callgrind). The probe System::touches_wall() is in
// core/wall_probe.cpp.
#include <cmath>
#include <vector>

#include "core/engine_state.hpp"
#include "core/facet_rule.hpp"

namespace auger::dem::engine {

namespace wall_detail {

struct ContactList {
  WallContact* wc;
  int n = 0;
  void push(const WallContact& c) {
    if (n < kMaxWallContacts) wc[n++] = c;
  }
};

inline void detect_plane(const PlaneWall& pl, std::uint32_t w, const Vec3& x, double r, ContactList& out) {
  const double dist = dot(x - pl.point, pl.normal);
  if (dist < r && dist > -r) out.push({w, r - dist, pl.normal, {}, {}, {}, {}});
}

inline void detect_cylinder(const CylinderWall& cy, double start, std::uint32_t w, const Vec3& x, double r, ContactList& out) {
  Vec3 d = x - cy.point;
  const double along = dot(d, cy.axis);
  if (along < start) return;
  d -= along * cy.axis;
  // Most particles are clear of the tube: decided without the square root, with a margin that
  // leaves every case near contact to the exact test below (the same result, bit for bit).
  const double r2 = norm2(d);
  const double clear = cy.inside ? cy.radius_m - r : r + cy.radius_m;
  if (cy.inside && clear > 0.0 && r2 < clear * clear * (1.0 - 1e-9)) return;
  if (!cy.inside && r2 > clear * clear * (1.0 + 1e-9)) return;
  const double rl = std::sqrt(r2);
  if (!(rl > 0.0)) return;
  const double ov = cy.inside ? rl + r - cy.radius_m : cy.radius_m + r - rl;
  if (ov > 0.0) out.push({w, ov, d * ((cy.inside ? -1.0 : 1.0) / rl), {}, {}, {}, {}});
}

// The triangles within r + skin of pm (mesh frame), with their periodic shift, when the
// particle has moved a quarter skin since the last candidate build.
inline void refresh_candidates(MeshState& ms, std::size_t i, const Vec3 pm, double r, double skin, const PeriodicFrame pf) {
  if (!(norm2(pm - ms.build_pos[i]) > 0.25 * skin * skin)) return;
  const RotatingMesh& rm = ms.def;
  auto& cand = ms.cand[i];
  cand.clear();
  const int pa = pf.pa;
  const double L = pf.L;
  const int smin = pa >= 0 ? -1 : 0, smax = pa >= 0 ? 1 : 0;
  for (int sh = smin; sh <= smax; ++sh) {
    Vec3 q = pm;
    if (pa >= 0) q.at(pa) -= sh * L;
    const TriangleIndex *b, *e;
    ms.bins.query(q, b, e);
    const double lim = r + skin;
    for (; b != e; ++b) {
      const std::uint32_t* tv = &rm.mesh.triangles[3 * *b];
      Feature ft;
      const Vec3 cp = closest_point_on_triangle(q, rm.mesh.vertices[tv[0]], rm.mesh.vertices[tv[1]],
                                                rm.mesh.vertices[tv[2]], ft);
      const double d2 = norm2(q - cp);
      if (d2 < lim * lim)
        cand.emplace_back(*b | (static_cast<std::uint32_t>(sh + 1) << 30), static_cast<float>(std::sqrt(d2)));
    }
  }
  ms.build_pos[i] = pm;
}

// The exact touches among the candidates, nearest first (ties by triangle). Returns the count.
inline int exact_hits(const MeshState& ms, std::size_t i, const Vec3 pm, double r, const PeriodicFrame pf, Hit* hits) {
  const RotatingMesh& rm = ms.def;
  const int pa = pf.pa;
  const double L = pf.L;
  int nh = 0;
  if (ms.cand[i].empty()) return 0;  // most particles: no triangle within reach
  // A triangle is at least its build distance minus the particle's move since away.
  const double moved = std::sqrt(norm2(pm - ms.build_pos[i])) + 1e-6 * r;  // float rounding
  for (const auto& cd : ms.cand[i]) {
    if (static_cast<double>(cd.second) - moved >= r) continue;
    const std::uint32_t c = cd.first;
    const std::uint32_t tri = c & 0x3fffffffu;
    const int sh = static_cast<int>(c >> 30) - 1;
    Vec3 q = pm;
    if (pa >= 0) q.at(pa) -= sh * L;
    const std::uint32_t* tv = &rm.mesh.triangles[3 * tri];
    Feature ft;
    const Vec3 cp = closest_point_on_triangle(q, rm.mesh.vertices[tv[0]], rm.mesh.vertices[tv[1]],
                                              rm.mesh.vertices[tv[2]], ft);
    const Vec3 dv = q - cp;
    const double d2 = norm2(dv);
    if (d2 >= r * r || d2 <= 0.0) continue;
    const double d = std::sqrt(d2);
    Hit h{d, cp, dv * (1.0 / d), tri, ft};
    if (nh < kMaxWallContacts) {
      int k = nh++;
      while (k > 0 && (hits[k - 1].d > h.d || (hits[k - 1].d == h.d && hits[k - 1].tri > h.tri))) {
        hits[k] = hits[k - 1];
        --k;
      }
      hits[k] = h;
    }
  }
  return nh;
}

// Whether hit h repeats a touch already accepted: the same point, or a point on or behind an
// accepted contact's tangent plane (a neighbour of the same smooth or convex surface), or an
// edge or vertex that an accepted triangle shares.
inline bool repeats_touch(const TriangleMesh& mesh, const Hit* hits, const int* accepted, int na, const Hit& ht, double r) {
  const std::vector<std::uint32_t>& topo = mesh.topology;
  const std::uint32_t* tv = &mesh.triangles[3 * ht.tri];
  std::uint32_t fv[2];
  int nfv = 0;
  switch (ht.f) {
    case Feature::kFace: break;
    case Feature::kEdge01: fv[0] = topo[tv[0]]; fv[1] = topo[tv[1]]; nfv = 2; break;
    case Feature::kEdge12: fv[0] = topo[tv[1]]; fv[1] = topo[tv[2]]; nfv = 2; break;
    case Feature::kEdge20: fv[0] = topo[tv[2]]; fv[1] = topo[tv[0]]; nfv = 2; break;
    case Feature::kVertex0: fv[0] = topo[tv[0]]; nfv = 1; break;
    case Feature::kVertex1: fv[0] = topo[tv[1]]; nfv = 1; break;
    case Feature::kVertex2: fv[0] = topo[tv[2]]; nfv = 1; break;
  }
  bool keep = true;
  for (int a = 0; a < na && keep; ++a) {
    const Hit& o = hits[accepted[a]];
    if (dot(ht.q - o.q, o.n) <= 1e-9 * r) keep = false;
    if (nfv > 0) {
      const std::uint32_t* ov = &mesh.triangles[3 * o.tri];
      int shared = 0;
      for (int q = 0; q < nfv; ++q)
        shared += (topo[ov[0]] == fv[q]) + (topo[ov[1]] == fv[q]) + (topo[ov[2]] == fv[q]);
      if (shared >= nfv) keep = false;
    }
  }
  return !keep;
}

// LIGGGHTS 3.8's rule (MeshContacts::kPerFacet): hit h counts when its feature is active in
// its triangle, and a face hit only once among coplanar neighbours.
inline bool per_facet_keeps(const MeshState& ms, const Hit* hits, const int* accepted, int na, const Hit& ht) {
  if (!(ms.facet_bits[ht.tri] & feature_bit(ht.f))) return false;
  if (ht.f != Feature::kFace) return true;
  const TriangleMesh& mesh = ms.def.mesh;
  const std::uint32_t* tv = &mesh.triangles[3 * ht.tri];
  for (int a = 0; a < na; ++a) {
    const Hit& o = hits[accepted[a]];
    if (o.f != Feature::kFace || !coplanar_normals(o.n, ht.n)) continue;
    const std::uint32_t* ov = &mesh.triangles[3 * o.tri];
    int shared = 0;
    for (int q = 0; q < 3; ++q)
      for (int k = 0; k < 3; ++k) shared += mesh.topology[tv[q]] == mesh.topology[ov[k]];
    if (shared >= 2) return false;
  }
  return true;
}

// Exact contacts with a turning mesh, nearest first, without those that repeat a touch
// already counted; each as a world-frame contact with the mesh's velocity at its point.
inline void detect_mesh(MeshState& ms, std::uint32_t w, std::size_t i, const Vec3 x, double r, double skin,
                 const PeriodicFrame pf, Hit* hits, ContactList& out) {
  const RotatingMesh& rm = ms.def;
  const Vec3 pm = ms.rot.apply_inverse(x - rm.axis_point) + rm.axis_point;
  refresh_candidates(ms, i, pm, r, skin, pf);
  const int nh = exact_hits(ms, i, pm, r, pf, hits);
  int accepted[kMaxWallContacts];
  int na = 0;
  for (int h = 0; h < nh; ++h) {
    const Hit& ht = hits[h];
    if (ms.facet_bits.empty() ? repeats_touch(rm.mesh, hits, accepted, na, ht, r)
                              : !per_facet_keeps(ms, hits, accepted, na, ht))
      continue;
    accepted[na++] = h;
    const Vec3 nw = ms.rot.apply(ht.n);
    const Vec3 u = rm.axis_dir;
    const Vec3 cpt = x - nw * (r - 0.5 * (r - ht.d));
    const Vec3 lever = cpt - rm.axis_point;
    out.push({w, r - ht.d, nw, cross(rm.omega_rad_s * u, lever), rm.omega_rad_s * u, lever, u});
  }
}

}  // namespace wall_detail

/// Finds the wall contacts of particle i (x, radius r) with every enabled wall: planes,
/// cylinders, and the meshes in their current pose (MeshState::rot), refreshing the particle's
/// mesh candidates when it has moved a quarter skin. Writes at most kMaxWallContacts into wc;
/// `hits` is scratch of that size. Returns the count. O(walls + candidates).
inline int detect_wall_contacts(EngineState& m, std::size_t i, const Vec3& x_i, double r, const PeriodicFrame& pf,
                                WallContact* wc, Hit* hits) {
  const Vec3 x = x_i;  // a copy: the contacts written below cannot alias it
  using namespace wall_detail;
  ContactList out{wc};
  const std::size_t nwalls = m.walls.size();
  for (std::size_t w = 0; w < nwalls; ++w) {
    const WallDef& def = m.walls[w];
    if (!def.enabled) continue;
    const auto wi = static_cast<std::uint32_t>(w);
    if (def.kind == WallKind::kPlane)
      detect_plane(m.planes[def.index], wi, x, r, out);
    else if (def.kind == WallKind::kCylinder)
      detect_cylinder(m.cylinders[def.index], m.cylinder_start[def.index], wi, x, r, out);
    else
      detect_mesh(*m.meshes[def.index], wi, i, x, r, m.skin, pf, hits, out);
  }
  return out.n;
}

}  // namespace auger::dem::engine
