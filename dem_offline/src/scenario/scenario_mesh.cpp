// A [[mesh]] table, or a conveyor kind's geometry, made into a RotatingMesh (scenario_mesh.hpp):
// an STL file or a screw, trough, tube or hopper generator in mm and degrees, placed and turning.
#include "scenario/scenario_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/dem/errors.hpp"
#include "auger/dem/walls/screw_geometry.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

constexpr double kDeg = kPi / 180.0;

int whole(const tomlkeys::Keys& k, const char* key, int fallback) {
  return static_cast<int>(k.integer(key, fallback, 1));
}

// Generator errors (std::invalid_argument naming the parameter) get the table's file and line.
template <class F>
TriangleMesh generate(const tomlkeys::Keys& k, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    k.fail("generator", std::string(": ") + e.what(), e);
  }
}

// One stretch of flight from pitch_mm, pitch_end_mm, turns or length_mm, and hand.
ScrewSegment segment_from(const tomlkeys::Keys& k) {
  ScrewSegment seg;
  seg.pitch_m = mm_to_m(k.positive("pitch_mm", 75.0));
  seg.pitch_end_m = mm_to_m(k.number("pitch_end_mm", 0.0));
  if (k.has("length_mm") && k.has("turns")) k.fail("turns", "and length_mm: give one of them");
  seg.turns = k.positive("turns", 3.0);
  seg.length_m = mm_to_m(k.number("length_mm", 0.0));
  seg.hand = k.choice("hand", "right", {"right", "left"}) == "right" ? Hand::kRight : Hand::kLeft;
  return seg;
}

// `segments` (an array of tables, each with the keys of one stretch and gap_mm) replaces the
// single stretch's keys: flights one after another on one shaft, a gap wider than the flight
// starting a new one (flights of both hands: a reversible or centre-discharge screw).
std::vector<ScrewSegment> segments_from(const tomlkeys::Keys& k) {
  static constexpr const char* kStretch[] = {"pitch_mm", "pitch_end_mm", "turns", "length_mm", "hand"};
  const std::vector<const toml::table*> tables = k.tables("segments");
  if (tables.empty()) {
    if (k.has("segments")) k.fail("segments", "is empty: give at least one segment");
    return {segment_from(k)};
  }
  for (const char* key : kStretch)
    if (k.has(key)) k.fail(key, "and segments: give one of them (segments replaces pitch_mm, turns, hand)");
  std::vector<ScrewSegment> segments;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const tomlkeys::Keys s(*tables[i], k.file(), k.section() + " segments[" + std::to_string(i + 1) + "]");
    s.allow({"pitch_mm", "pitch_end_mm", "turns", "length_mm", "hand", "gap_mm"});
    segments.push_back(segment_from(s));
    segments.back().gap_before_m = mm_to_m(s.number("gap_mm", 0.0));
    if (segments.back().gap_before_m < 0.0) s.fail("gap_mm", "must be >= 0");
  }
  return segments;
}

TriangleMesh screw_from(const tomlkeys::Keys& k) {
  ScrewParams p;
  p.outer_diameter_m = mm_to_m(k.positive("outer_diameter_mm", 160.0));
  p.outer_diameter_end_m = mm_to_m(k.number("outer_diameter_end_mm", 0.0));
  p.shaft_diameter_m = mm_to_m(k.positive("shaft_diameter_mm", 70.0));
  p.thickness_m = mm_to_m(k.positive("thickness_mm", 5.0));
  p.segments = segments_from(k);
  p.start_angle_rad = k.number("start_angle_deg", 0.0) * kDeg;
  p.x_start_m = mm_to_m(k.number("x_start_mm", 0.0));
  p.segments_per_turn = whole(k, "segments_per_turn", 90);
  p.radial_divisions = whole(k, "radial_divisions", 9);
  p.rim_divisions = whole(k, "rim_divisions", 2);
  p.axial_spacing_m = mm_to_m(k.number("axial_spacing_mm", 0.0));
  p.shaft_overhang_m = k.has("overhang_mm") ? mm_to_m(k.number("overhang_mm")) : -1.0;
  p.periodic = k.boolean("periodic", false);
  return generate(k, [&] { return make_screw(p); });
}

TriangleMesh trough_from(const tomlkeys::Keys& k) {
  TroughParams p;
  p.radius_m = mm_to_m(k.positive("radius_mm", 85.0));
  p.side_height_m = mm_to_m(k.number("side_height_mm", 85.0));
  p.length_m = mm_to_m(k.positive("length_mm", 1000.0));
  p.x_start_m = mm_to_m(k.number("x_start_mm", 0.0));
  p.end_plates = k.boolean("end_plates", true);
  p.segments_per_turn = whole(k, "segments_per_turn", 90);
  p.axial_spacing_m = mm_to_m(k.number("axial_spacing_mm", 0.0));
  return generate(k, [&] { return make_trough(p); });
}

TriangleMesh tube_from(const tomlkeys::Keys& k) {
  TubeParams p;
  p.radius_m = mm_to_m(k.positive("radius_mm", 85.0));
  p.length_m = mm_to_m(k.positive("length_mm", 225.0));
  p.x_start_m = mm_to_m(k.number("x_start_mm", 0.0));
  p.end_caps = k.boolean("end_caps", false);
  p.circumscribed = k.boolean("circumscribed", false);
  p.segments_per_turn = whole(k, "segments_per_turn", 90);
  p.axial_spacing_m = mm_to_m(k.number("axial_spacing_mm", 0.0));
  return generate(k, [&] { return make_tube(p); });
}

TriangleMesh hopper_from(const tomlkeys::Keys& k) {
  HopperParams p;
  auto pair = [&](const char* key, double& a, double& b) {
    if (!k.has(key)) return;
    const std::vector<double> v = k.numbers(key);
    if (v.size() != 2) k.fail(key, "must be [x, y] in mm");
    a = mm_to_m(v[0]);
    b = mm_to_m(v[1]);
  };
  pair("top_mm", p.top_x_m, p.top_y_m);
  pair("bottom_mm", p.bottom_x_m, p.bottom_y_m);
  p.height_m = mm_to_m(k.positive("height_mm", 300.0));
  p.position = k.vec3("at_mm", Vec3{}) * 1e-3;
  p.element_size_m = mm_to_m(k.number("element_mm", 0.0));
  return generate(k, [&] { return make_hopper(p); });
}

}  // namespace

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

void rotate_mesh_about_y(TriangleMesh& mesh, double a) {
  const double c = std::cos(a), s = std::sin(a);
  for (Vec3& v : mesh.vertices) v = {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

RotatingMesh mesh_from_toml(const tomlkeys::Keys& k, const std::string& dir, MaterialIndex material) {
  static const std::initializer_list<const char*> common = {
      "name", "material", "stl", "scale", "generator", "translate_mm", "rotate_y_deg", "axis_point_mm", "axis_dir",
      "speed_rpm"};
  RotatingMesh rm;
  rm.material = material;
  rm.name = k.string("name", "mesh");
  if (k.has("stl") == k.has("generator")) k.fail("stl", "or generator: give exactly one of them");
  if (k.has("stl")) {
    k.allow(common);
    const std::string file = k.string("stl");
    rm.mesh = read_stl(!file.empty() && file[0] == '/' ? file : dir + file, k.positive("scale", 1.0));
  } else {
    const std::string g = k.choice("generator", "", {"screw", "trough", "tube", "hopper"});
    std::vector<const char*> known(common);
    auto add = [&](std::initializer_list<const char*> more) { known.insert(known.end(), more.begin(), more.end()); };
    if (g == "screw") {
      add({"outer_diameter_mm", "outer_diameter_end_mm", "shaft_diameter_mm", "thickness_mm", "pitch_mm",
           "pitch_end_mm", "turns", "length_mm", "hand", "segments", "start_angle_deg", "x_start_mm",
           "segments_per_turn", "radial_divisions", "rim_divisions", "axial_spacing_mm", "overhang_mm", "periodic"});
    } else if (g == "trough") {
      add({"radius_mm", "side_height_mm", "length_mm", "x_start_mm", "end_plates", "segments_per_turn",
           "axial_spacing_mm"});
    } else if (g == "tube") {
      add({"radius_mm", "length_mm", "x_start_mm", "end_caps", "circumscribed", "segments_per_turn",
           "axial_spacing_mm"});
    } else {
      add({"top_mm", "bottom_mm", "height_mm", "at_mm", "element_mm"});
    }
    const std::set<std::string> allowed(known.begin(), known.end());
    for (const auto& [name, node] : k.raw())
      if (!allowed.count(std::string(name.str())))
        throw BadInput<std::runtime_error>(k.file() + ":" + std::to_string(node.source().begin.line) + ": unknown key '" +
                                           std::string(name.str()) + "' in " + k.section() + " (generator " + g + ")");
    if (g == "screw") rm.mesh = screw_from(k);
    else if (g == "trough") rm.mesh = trough_from(k);
    else if (g == "tube") rm.mesh = tube_from(k);
    else rm.mesh = hopper_from(k);
  }
  rm.mesh.translate(k.vec3("translate_mm", Vec3{}) * 1e-3);
  rm.axis_point = k.vec3("axis_point_mm", Vec3{}) * 1e-3;
  rm.axis_dir = k.vec3("axis_dir", Vec3{1, 0, 0});
  if (norm(rm.axis_dir) == 0.0) k.fail("axis_dir", "must not be zero");
  if (const double a = k.number("rotate_y_deg", 0.0) * kDeg; a != 0.0) {
    rotate_mesh_about_y(rm.mesh, a);
    TriangleMesh pts;  // turn the axis with the mesh
    pts.vertices = {rm.axis_point, rm.axis_point + rm.axis_dir};
    rotate_mesh_about_y(pts, a);
    rm.axis_point = pts.vertices[0];
    rm.axis_dir = pts.vertices[1] - pts.vertices[0];
  }
  rm.omega_rad_s = rpm_to_rad_s(k.number("speed_rpm", 0.0));
  return rm;
}

}  // namespace auger::dem
