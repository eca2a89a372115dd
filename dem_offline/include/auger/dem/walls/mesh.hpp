#pragma once
/// Triangle meshes: STL import (ASCII and binary, gzip accepted), welded vertex topology,
/// closest point on a triangle with its feature (face, edge, vertex), and a uniform bin grid
/// for contact search in the mesh's own frame.
#include <cstdint>
#include <string>
#include <vector>

#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

using TriangleIndex = std::uint32_t;

/// A triangle mesh in its own frame (m). Vertices are welded: triangles that share a corner
/// share its index, which the contact uses to avoid counting one touch twice.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::uint32_t> triangles;  ///< 3 vertex indices per triangle
  /// Per vertex, the id of the surface point it is: equal for equal positions and, after
  /// weld() with a period, for periodic images. Filled by weld().
  std::vector<std::uint32_t> topology;

  std::size_t triangle_count() const { return triangles.size() / 3; }
  /// Adds a triangle by its corners (call weld() when all are in).
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c);
  /// Welds vertices again; vertices that differ by a whole period along `axis` (0..2) are
  /// given the same index (for exactly periodic meshes); period_m <= 0 disables that.
  void weld(double tol_m, int axis = -1, double period_m = 0.0);
  /// Axis-aligned bounds of all vertices.
  void bounds(Vec3& lo, Vec3& hi) const;
  /// Translates every vertex by d.
  void translate(const Vec3& d);
};

/// The largest coordinate an STL may have after scaling (m): a conveyor is metres long, and
/// the contact bins are sized from the mesh's bounds.
constexpr double kMaxStlCoordinate_m = 1.0e4;

/// Reads an STL file, ASCII or binary, plain or gzip-compressed. Coordinates are multiplied by
/// scale (e.g. 1e-3 for a file in mm). Throws std::runtime_error (IoFailure when it cannot be
/// opened, else BadInput; errors.hpp) naming the file and, for ASCII,
/// the line on a parse error; naming the file, triangle and vertex for a coordinate that is not
/// finite or beyond +-kMaxStlCoordinate_m.
TriangleMesh read_stl(const std::string& path, double scale = 1.0);
/// Parses STL bytes (see read_stl); `name` is used in error messages.
TriangleMesh parse_stl(const std::string& bytes, const std::string& name, double scale = 1.0);
/// Writes a binary STL.
void write_stl(const TriangleMesh& mesh, const std::string& path);
/// Writes an ASCII STL (9 significant digits, about 1e-9 m at 1 m): readable, 5x bigger.
void write_stl_ascii(const TriangleMesh& mesh, const std::string& path);

/// Which part of a triangle is closest to a point.
enum class Feature : std::uint8_t { kFace, kEdge01, kEdge12, kEdge20, kVertex0, kVertex1, kVertex2 };

/// The closest point on triangle (a, b, c) to p, and its feature (Ericson, Real-Time Collision
/// Detection, 2005, sec. 5.1.5). O(1).
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Feature& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) { feature = Feature::kVertex0; return a; }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) { feature = Feature::kVertex1; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    feature = Feature::kEdge01;
    return a + ab * (d1 / (d1 - d3));
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) { feature = Feature::kVertex2; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    feature = Feature::kEdge20;
    return a + ac * (d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    feature = Feature::kEdge12;
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  feature = Feature::kFace;
  return a + ab * (vb * denom) + ac * (vc * denom);
}


/// A uniform grid of bins over a mesh: each bin lists the triangles whose bounding box,
/// grown by `margin_m`, overlaps it. A query point therefore finds every triangle within
/// margin_m of it in its own bin.
class MeshBins {
 public:
  MeshBins() = default;
  /// Builds the bins, cell edge about cell_m (m), coarser where needed to keep the grid under
  /// 16e6 cells and the bin lists under 32e6 entries (bounded memory whatever the mesh).
  /// Throws std::invalid_argument for a non-finite coordinate. O(triangles x cells per triangle).
  MeshBins(const TriangleMesh& mesh, double margin_m, double cell_m);
  /// The triangles of the bin that holds p (mesh frame), or an empty range outside the grid.
  void query(const Vec3& p, const TriangleIndex*& begin, const TriangleIndex*& end) const;
  double margin() const { return margin_; }
  std::size_t bytes() const { return (start_.size() + items_.size()) * 4; }

 private:
  Vec3 lo_;
  double inv_cell_ = 1.0;
  int n_[3] = {0, 0, 0};
  double margin_ = 0.0;
  std::vector<std::uint32_t> start_;
  std::vector<TriangleIndex> items_;
};

}  // namespace auger::dem
