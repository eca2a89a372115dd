#pragma once
/// Parametric meshes for conveyor geometry (SI, m): the screw (shaft, flights, rim), a U-trough,
/// a tube and a rectangular hopper. The axis of screw, trough and tube is x; angles theta are
/// measured from +y toward +z, a point at radius r being (x, r cos theta, r sin theta).
///
/// Every generator checks its parameters and throws std::invalid_argument naming the parameter
/// and its value. The meshes come welded (TriangleMesh::weld), ready for RotatingMesh.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

/// Limits of the generated meshes (docs/dem.md): any count or division (segments_per_turn,
/// radial_divisions, rim_divisions, elements along an edge) at most kMaxMeshDivisions, and a
/// mesh at most kMaxMeshTriangles triangles (about 300 MB); beyond, std::invalid_argument.
constexpr int kMaxMeshDivisions = 100000;
constexpr std::size_t kMaxMeshTriangles = 4000000;


enum class Hand : std::uint8_t { kRight, kLeft };

/// One stretch of flight. Right hand: mid-surface x = x0 + s theta / (2 pi) (x grows with theta);
/// left hand: x grows as theta falls.
struct ScrewSegment {
  double pitch_m = 0.075;       ///< pitch at the start of the segment
  double pitch_end_m = 0.0;     ///< pitch at its end, linear in the flight angle; <= 0: pitch_m
  double turns = 1.0;           ///< flight turns (> 0); ignored when length_m > 0
  double length_m = 0.0;        ///< > 0: axial length of the segment; turns = length / mean pitch
  Hand hand = Hand::kRight;
  /// Axial gap from the end of the previous segment's flight to the start of this one. 0 (or for
  /// the first segment, anything): the flight goes on (same hand needed). > thickness: a new
  /// flight starts, at the angle where the previous one ended (a reversed or interrupted flight).
  double gap_before_m = 0.0;
};

/// A screw on the x axis. The flight starts at x_start_m (mid-surface) and theta start_angle_rad.
struct ScrewParams {
  double outer_diameter_m = 0.160;
  double outer_diameter_end_m = 0.0;  ///< > 0: tapered, diameter linear in x from the flight's first row to its last
  double shaft_diameter_m = 0.070;
  double thickness_m = 0.005;         ///< flight thickness measured along the axis
  std::vector<ScrewSegment> segments{ScrewSegment{0.075, 0.0, 3.0, 0.0, Hand::kRight, 0.0}};
  double start_angle_rad = 0.0;
  double x_start_m = 0.0;
  int segments_per_turn = 90;         ///< angular resolution: 90 is 4 degree steps
  int radial_divisions = 9;           ///< flight faces, shaft to rim
  int rim_divisions = 2;              ///< rim, across the thickness
  double axial_spacing_m = 0.0;       ///< shaft, along x; 0: the radial division spacing
  double shaft_overhang_m = -1.0;     ///< shaft beyond the flight at each end; < 0: thickness_m
  /// No end caps and no flight ends: the screw is cut at x_start_m and x_start_m + turns x pitch,
  /// and the vertices of both cuts match by that period (REF-160). Needs one flight of constant
  /// pitch, whole turns and no taper.
  bool periodic = false;
};

/// A screw of one constant-pitch flight (convenience for the common case).
ScrewParams constant_pitch_screw(double outer_diameter_m, double shaft_diameter_m, double pitch_m,
                                 double thickness_m, double turns, Hand hand = Hand::kRight);

/// The screw as one closed surface (shaft, both flight faces, rim, flight ends and shaft end caps),
/// outward normals; periodic: open only at the two matching cuts, welded with that period.
/// The enclosed volume is (sin d / d) x (shaft + flight volume) for angular step d: the surface is
/// the inscribed polygonal one. O(triangles).
TriangleMesh make_screw(const ScrewParams& params);

/// A U-trough along x: the half-cylinder z <= 0 of radius_m about the x axis and vertical side
/// walls at y = +-radius_m up to z = side_height_m; open on top. Normals point out of the space it
/// holds. The bottom is the inscribed polygon of segments_per_turn / 2 sides.
struct TroughParams {
  double radius_m = 0.085;
  double side_height_m = 0.085;  ///< >= 0
  double length_m = 1.0;
  double x_start_m = 0.0;
  bool end_plates = true;        ///< plates at both ends, up to the top of the walls
  int segments_per_turn = 90;    ///< even; the bottom gets half of them
  double axial_spacing_m = 0.0;  ///< element length along x and up the walls; 0: one bottom segment's chord
};
TriangleMesh make_trough(const TroughParams& params);

/// A tube (cylinder) about the x axis from x_start_m to x_start_m + length_m; normals point away
/// from the axis. The polygon is inscribed in radius_m (vertices on it), or with circumscribed its
/// flat faces are tangent to it (vertices at radius_m / cos(pi / segments_per_turn)), so that a
/// particle inside meets the wall at radius_m as on CylinderWall.
struct TubeParams {
  double radius_m = 0.085;
  double length_m = 0.225;
  double x_start_m = 0.0;
  bool end_caps = false;
  bool circumscribed = false;
  int segments_per_turn = 90;
  double axial_spacing_m = 0.0;  ///< 0: one segment's chord
};
TriangleMesh make_tube(const TubeParams& params);

/// A hopper: the four walls of a rectangular frustum with a vertical axis, open at top and bottom.
/// position is the centre of the bottom opening; the top opening is height_m above it. Normals
/// point out of the space it holds.
struct HopperParams {
  double top_x_m = 0.4, top_y_m = 0.4;        ///< top opening, along x and y
  double bottom_x_m = 0.1, bottom_y_m = 0.1;  ///< bottom opening
  double height_m = 0.3;
  Vec3 position;
  double element_size_m = 0.0;  ///< target triangle edge; 0: the largest size / 16
};
TriangleMesh make_hopper(const HopperParams& params);

}  // namespace auger::dem
