// Generated geometry against analytic values: volumes, the helicoid, pitch, taper, closure,
// periodic cuts, bad parameters, the shared REF-160 screw, and contact on a generated tube.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "skip.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/walls/mesh_properties.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/walls/screw_geometry.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

namespace {

using auger::kPi;

double radius(const Vec3& v) { return std::hypot(v.y, v.z); }

// REF-160's screw (README): D 160, d 70, s 75, t 5 mm, 4 degree steps, 9 radial divisions.
ScrewParams ref160_params(double turns) { return constant_pitch_screw(0.160, 0.070, 0.075, 0.005, turns); }

// Shaft plus flight volume of a screw of constant outer radius: pi (R^2 - r^2) t per turn,
// whatever the pitch (each half-plane through the axis cuts the flight in a t x (R - r) rectangle).
double screw_volume(double ro, double rs, double t, double turns, double shaft_length) {
  return kPi * rs * rs * shaft_length + kPi * (ro * ro - rs * rs) * t * turns;
}

std::string thrown_message(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

// Axial distance of a face vertex from the nearest face x = x0 + h s theta / 2pi +- t/2.
double helicoid_error(const Vec3& v, int hand, double s, double t) {
  const double u = v.x - hand * s * std::atan2(v.z, v.y) / (2.0 * kPi);
  const double d = u - s * std::round(u / s);
  return std::abs(std::abs(d) - 0.5 * t);
}

}  // namespace

TEST_CASE("screw: enclosed volume is shaft plus flight, within the polygon's sin(d)/d") {
  for (int n : {90, 24}) {
    for (Hand hand : {Hand::kRight, Hand::kLeft}) {
      ScrewParams p = ref160_params(2.5);
      p.segments.front().hand = hand;
      p.segments_per_turn = n;
      const TriangleMesh m = make_screw(p);
      CHECK(open_edge_count(m) == 0);
      Vec3 lo, hi;
      m.bounds(lo, hi);
      const double exact = screw_volume(0.08, 0.035, 0.005, 2.5, hi.x - lo.x);
      const double d = 2.0 * kPi / n;
      // The surface is the inscribed polygonal one: shaft and flight projections both scale by sin(d)/d.
      const double v = enclosed_volume(m);
      CAPTURE(n);
      CHECK(v == doctest::Approx(exact * std::sin(d) / d).epsilon(1e-10));
      const double rel = (exact - v) / exact;
      CHECK(rel > 0.0);
      CHECK(rel < d * d / 6.0);  // 1 - sin(d)/d < d^2 / 6
      if (n == 90 && hand == Hand::kRight)
        MESSAGE("2.5-turn screw: ", m.triangle_count(), " triangles, V = ", v, " m3, analytic ", exact,
                " m3, rel. error ", rel, " (bound d^2/6 = ", d * d / 6.0, ")");
      // A closed surface: any field of divergence 1 gives the same volume.
      CHECK(enclosed_volume(m, 0) == doctest::Approx(v).epsilon(1e-12));
    }
  }
}

TEST_CASE("screw: face vertices lie on x = h s theta / (2 pi) +- t/2, right and left hand") {
  for (Hand hand : {Hand::kRight, Hand::kLeft}) {
    const int h = hand == Hand::kRight ? 1 : -1;
    ScrewParams p = ref160_params(2.0);
    p.segments.front().hand = hand;
    const TriangleMesh m = make_screw(p);
    std::size_t faces = 0, wrong_hand_off = 0;
    double worst = 0.0;
    for (const Vec3& v : m.vertices) {
      const double r = radius(v);
      if (r < 0.035 + 1e-6 || r > 0.08 - 1e-6) continue;  // face interiors only
      ++faces;
      worst = std::max(worst, helicoid_error(v, h, 0.075, 0.005));
      if (helicoid_error(v, -h, 0.075, 0.005) > 1e-4) ++wrong_hand_off;
    }
    CHECK(faces == 2 * 8 * (2 * 90 + 1));
    CHECK(worst < 1e-12);
    CHECK(wrong_hand_off > faces / 2);  // the other hand's helicoid does not fit
  }
}

TEST_CASE("screw: REF-160 parameters reproduce the shared screw.stl.gz" * doctest::test_suite("may_skip")) {
  std::string dir;
  try {
    dir = find_ref160_dir();
  } catch (const std::runtime_error& e) {
    return auger::test::skip(std::string("no shared REF-160 case: ") + e.what());
  }
  const TriangleMesh shipped = read_stl(dir + "/screw.stl.gz");
  ScrewParams p = ref160_params(3.0);
  p.periodic = true;
  const TriangleMesh m = make_screw(p);
  CHECK(m.triangle_count() == shipped.triangle_count());
  CHECK(m.vertices.size() == shipped.vertices.size());
  CHECK(open_edge_count(m) == 0);
  // Every shipped vertex on our surface, and ours on theirs (float STL: ~1e-8 m).
  auto farthest = [](const TriangleMesh& from, const TriangleMesh& to) {
    const MeshBins bins(to, 1e-3, 4e-3);
    double worst = 0.0;
    for (const Vec3& v : from.vertices) {
      const TriangleIndex *b, *e;
      bins.query(v, b, e);
      double best = 1e300;
      for (const TriangleIndex* t = b; t != e; ++t) {
        Feature f;
        const Vec3 q = closest_point_on_triangle(v, to.vertices[to.triangles[3 * *t]], to.vertices[to.triangles[3 * *t + 1]],
                                                 to.vertices[to.triangles[3 * *t + 2]], f);
        best = std::min(best, norm(v - q));
      }
      worst = std::max(worst, best);
    }
    return worst;
  };
  const double to_ours = farthest(shipped, m), to_theirs = farthest(m, shipped);
  CHECK(to_ours < 1e-7);
  CHECK(to_theirs < 1e-7);
  const double d = 2.0 * kPi / 90;
  const double analytic = screw_volume(0.08, 0.035, 0.005, 3.0, 0.225);
  const double v = enclosed_volume(m, 0), vs = enclosed_volume(shipped, 0);
  CHECK(v == doctest::Approx(analytic * std::sin(d) / d).epsilon(1e-10));
  CHECK(vs == doctest::Approx(v).epsilon(1e-6));
  MESSAGE("REF-160: ours ", m.triangle_count(), " triangles / ", m.vertices.size(), " vertices, shipped ",
          shipped.triangle_count(), " / ", shipped.vertices.size(), "; farthest shipped vertex from our surface ", to_ours,
          " m, ours from theirs ", to_theirs, " m; volume ours ", v, " shipped ", vs, " analytic ", analytic, " m3");
}

TEST_CASE("screw: periodic cuts match by the period, and closed across them") {
  ScrewParams p = ref160_params(3.0);
  p.periodic = true;
  p.segments_per_turn = 64;  // 5.625 degrees: the cuts at +-t/2 fall between grid columns
  p.start_angle_rad = 0.3;
  p.x_start_m = 0.01;
  const TriangleMesh m = make_screw(p);
  Vec3 lo, hi;
  m.bounds(lo, hi);
  CHECK(lo.x == doctest::Approx(0.01).epsilon(1e-12));
  CHECK(hi.x == doctest::Approx(0.235).epsilon(1e-12));
  std::vector<Vec3> at0, atL;
  for (const Vec3& v : m.vertices) {
    if (std::abs(v.x - lo.x) < 1e-12) at0.push_back(v);
    if (std::abs(v.x - hi.x) < 1e-12) atL.push_back(v);
  }
  CHECK(at0.size() == atL.size());
  CHECK(at0.size() > 64);
  std::size_t unmatched = 0;
  for (const Vec3& a : at0) {
    bool found = false;
    for (const Vec3& b : atL) found = found || (std::abs(a.y - b.y) < 1e-12 && std::abs(a.z - b.z) < 1e-12);
    if (!found) ++unmatched;
  }
  CHECK(unmatched == 0);
  CHECK(open_edge_count(m) == 0);  // joined across the cuts by the periodic weld
  TriangleMesh plain = m;
  plain.topology.clear();
  CHECK(open_edge_count(plain) > 0);  // the cuts themselves are open
  // Two extra columns (the cuts) make the polygon uneven: the sin(d)/d factor is only a bound.
  const double d = 2.0 * kPi / 64, exact = screw_volume(0.08, 0.035, 0.005, 3.0, 0.225);
  const double rel = (exact - enclosed_volume(m, 0)) / exact;
  CHECK(rel > 0.0);
  CHECK(rel < d * d / 6.0);
}

TEST_CASE("screw: each segment's pitch is the flight's axial advance per turn") {
  ScrewParams p = ref160_params(1.0);
  p.segments = {ScrewSegment{0.05, 0.0, 2.0, 0.0, Hand::kRight, 0.0}, ScrewSegment{0.10, 0.0, 2.0, 0.0, Hand::kRight, 0.0}};
  const TriangleMesh m = make_screw(p);
  CHECK(open_edge_count(m) == 0);
  // Rim vertices at theta = 0 (the start angle): one column of them per turn.
  std::vector<double> xs;
  for (const Vec3& v : m.vertices)
    if (std::abs(radius(v) - 0.08) < 1e-9 && std::abs(v.z) < 1e-9 && v.y > 0) xs.push_back(v.x);
  std::sort(xs.begin(), xs.end());
  std::vector<double> mids;
  for (std::size_t i = 0; i < xs.size();) {
    std::size_t j = i;
    while (j + 1 < xs.size() && xs[j + 1] - xs[j] < 0.0051) ++j;
    mids.push_back(0.5 * (xs[i] + xs[j]));
    i = j + 1;
  }
  REQUIRE(mids.size() == 5);
  CHECK(mids[1] - mids[0] == doctest::Approx(0.05).epsilon(1e-12));
  CHECK(mids[2] - mids[1] == doctest::Approx(0.05).epsilon(1e-12));
  CHECK(mids[3] - mids[2] == doctest::Approx(0.10).epsilon(1e-12));
  CHECK(mids[4] - mids[3] == doctest::Approx(0.10).epsilon(1e-12));
  Vec3 lo, hi;
  m.bounds(lo, hi);
  CHECK(enclosed_volume(m) ==
        doctest::Approx(screw_volume(0.08, 0.035, 0.005, 4.0, hi.x - lo.x) * std::sin(2 * kPi / 90) / (2 * kPi / 90)).epsilon(1e-10));

  // Pitch linear in the flight angle, 0.05 to 0.10 over 4 turns: turn i advances its mean pitch.
  p.segments = {ScrewSegment{0.05, 0.10, 4.0, 0.0, Hand::kRight, 0.0}};
  const TriangleMesh g = make_screw(p);
  CHECK(open_edge_count(g) == 0);
  xs.clear();
  for (const Vec3& v : g.vertices)
    if (std::abs(radius(v) - 0.08) < 1e-9 && std::abs(v.z) < 1e-9 && v.y > 0) xs.push_back(v.x);
  std::sort(xs.begin(), xs.end());
  mids.clear();
  for (std::size_t i = 0; i < xs.size();) {
    std::size_t j = i;
    while (j + 1 < xs.size() && xs[j + 1] - xs[j] < 0.0051) ++j;
    mids.push_back(0.5 * (xs[i] + xs[j]));
    i = j + 1;
  }
  REQUIRE(mids.size() == 5);
  for (int i = 0; i < 4; ++i) CHECK(mids[i + 1] - mids[i] == doctest::Approx(0.05 + 0.05 * (i + 0.5) / 4.0).epsilon(1e-12));
}

TEST_CASE("screw: taper gives the outer radius at both ends") {
  ScrewParams p = ref160_params(3.0);
  p.outer_diameter_end_m = 0.12;
  const TriangleMesh m = make_screw(p);
  CHECK(open_edge_count(m) == 0);
  double xmin = 1e9, xmax = -1e9, rmax = 0.0;
  for (const Vec3& v : m.vertices)
    if (radius(v) > 0.035 + 1e-9) {
      xmin = std::min(xmin, v.x);
      xmax = std::max(xmax, v.x);
      rmax = std::max(rmax, radius(v));
    }
  double r_start = 0.0, r_end = 0.0;
  for (const Vec3& v : m.vertices) {
    if (radius(v) <= 0.035 + 1e-9) continue;
    if (v.x < xmin + 1e-12) r_start = std::max(r_start, radius(v));
    if (v.x > xmax - 1e-12) r_end = std::max(r_end, radius(v));
  }
  CHECK(r_start == doctest::Approx(0.08).epsilon(1e-12));
  CHECK(r_end == doctest::Approx(0.06).epsilon(1e-12));
  CHECK(rmax == doctest::Approx(0.08).epsilon(1e-12));
  CHECK(xmin == doctest::Approx(-0.0025).epsilon(1e-12));
  CHECK(xmax == doctest::Approx(0.225 + 0.0025).epsilon(1e-12));
}

TEST_CASE("screw: reversed, interrupted, off-grid and turned screws are closed") {
  ScrewParams rev = ref160_params(1.0);
  rev.segments = {ScrewSegment{0.075, 0.0, 2.0, 0.0, Hand::kRight, 0.0},
                  ScrewSegment{0.075, 0.0, 2.0, 0.0, Hand::kLeft, 0.03}};
  ScrewParams odd = ref160_params(2.31);  // ends between two 4-degree columns
  odd.start_angle_rad = 0.3;
  ScrewParams len = ref160_params(1.0);
  len.segments.front().length_m = 0.2;
  len.segments_per_turn = 37;
  ScrewParams gap = ref160_params(1.0);
  gap.segments = {ScrewSegment{0.075, 0.0, 1.3, 0.0, Hand::kRight, 0.0},
                  ScrewSegment{0.06, 0.0, 1.7, 0.0, Hand::kRight, 0.01}};
  for (const ScrewParams* p : {&rev, &odd, &len, &gap}) {
    const TriangleMesh m = make_screw(*p);
    CHECK(open_edge_count(m) == 0);
    Vec3 lo, hi;
    m.bounds(lo, hi);
    double turns = 0.0;
    for (const ScrewSegment& s : p->segments) turns += s.length_m > 0 ? s.length_m / s.pitch_m : s.turns;
    // Off-grid ends add columns, so the polygon factor is only bounded here.
    const double exact = screw_volume(0.08, 0.035, 0.005, turns, hi.x - lo.x);
    const double rel = (exact - enclosed_volume(m)) / exact;
    const double d = 2.0 * kPi / p->segments_per_turn;
    CHECK(rel > 0.0);
    CHECK(rel < d * d / 6.0);
  }
  // The reversed flight turns the other way: its face vertices fit the left-hand helicoid.
  const TriangleMesh m = make_screw(rev);
  std::size_t right = 0, left = 0;
  for (const Vec3& v : m.vertices) {
    if (radius(v) < 0.035 + 1e-6 || radius(v) > 0.08 - 1e-6) continue;
    if (v.x < 0.165 && helicoid_error(v, 1, 0.075, 0.005) < 1e-9) ++right;
    if (v.x > 0.165 && helicoid_error(v - Vec3{0.18, 0, 0}, -1, 0.075, 0.005) < 1e-9) ++left;
  }
  CHECK(right == 2 * 8 * (2 * 90 + 1));
  CHECK(left == 2 * 8 * (2 * 90 + 1));
}

TEST_CASE("tube: volume, closure and the circumscribed option") {
  const double r = 0.085, L = 0.3;
  TubeParams p;
  p.radius_m = r;
  p.length_m = L;
  p.end_caps = true;
  const int n = p.segments_per_turn;
  TriangleMesh m = make_tube(p);
  CHECK(open_edge_count(m) == 0);
  const double v = enclosed_volume(m);
  CHECK(v == doctest::Approx(0.5 * n * r * r * std::sin(2 * kPi / n) * L).epsilon(1e-12));
  CHECK((kPi * r * r * L - v) / (kPi * r * r * L) < std::pow(2 * kPi / n, 2) / 6.0);
  p.circumscribed = true;
  m = make_tube(p);
  CHECK(enclosed_volume(m) == doctest::Approx(n * r * r * std::tan(kPi / n) * L).epsilon(1e-12));
  p.end_caps = false;
  m = make_tube(p);
  CHECK(open_edge_count(m) == 2 * static_cast<std::size_t>(n));  // the two rims
  CHECK(enclosed_volume(m, 0) == doctest::Approx(n * r * r * std::tan(kPi / n) * L).epsilon(1e-12));
  CHECK(surface_area(m) == doctest::Approx(2 * n * r * std::tan(kPi / n) * L).epsilon(1e-12));
}

TEST_CASE("trough: the cross-section area is a half disc plus the walls") {
  TroughParams p;
  p.radius_m = 0.1;
  p.side_height_m = 0.06;
  p.length_m = 0.5;
  const TriangleMesh m = make_trough(p);
  const int half = p.segments_per_turn / 2;
  const double area = enclosed_volume(m, 2) / p.length_m;  // open only on top
  const double polygon = 0.5 * half * 0.01 * std::sin(kPi / half) + 2 * 0.1 * 0.06;
  const double analytic = 0.5 * kPi * 0.01 + 2 * 0.1 * 0.06;
  CHECK(area == doctest::Approx(polygon).epsilon(1e-12));
  CHECK((analytic - area) / analytic > 0.0);
  CHECK((analytic - area) / analytic < std::pow(kPi / half, 2) / 6.0);
  Vec3 lo, hi;
  m.bounds(lo, hi);
  // 45 bottom segments: the lowest points are the two vertices 2 degrees either side of -z.
  CHECK(lo.z == doctest::Approx(-0.1 * std::cos(kPi / (2 * half))).epsilon(1e-12));
  CHECK(hi.z == doctest::Approx(0.06).epsilon(1e-12));
  CHECK(hi.y == doctest::Approx(0.1).epsilon(1e-12));
  p.end_plates = false;
  const TriangleMesh open = make_trough(p);
  CHECK(surface_area(open) ==
        doctest::Approx((2 * half * 0.1 * std::sin(kPi / (2 * half)) + 2 * 0.06) * p.length_m).epsilon(1e-12));
}

TEST_CASE("hopper: frustum volume, wall area and placement") {
  HopperParams p;
  p.top_x_m = 0.5;
  p.top_y_m = 0.4;
  p.bottom_x_m = 0.1;
  p.bottom_y_m = 0.2;
  p.height_m = 0.3;
  p.position = {1.0, 0.0, 0.2};
  const TriangleMesh m = make_hopper(p);
  const double a_top = 0.5 * 0.4, a_bot = 0.1 * 0.2, a_mid = 0.3 * 0.3;
  // A prismatoid: V = h / 6 (A_top + A_bottom + 4 A_mid), exact.
  CHECK(enclosed_volume(m, 2) == doctest::Approx(0.3 / 6.0 * (a_top + a_bot + 4 * a_mid)).epsilon(1e-12));
  const double slant_x = std::hypot(0.3, 0.5 * (0.4 - 0.2));  // walls facing +-y
  const double slant_y = std::hypot(0.3, 0.5 * (0.5 - 0.1));
  CHECK(surface_area(m) == doctest::Approx(2 * 0.5 * (0.5 + 0.1) * slant_x + 2 * 0.5 * (0.4 + 0.2) * slant_y).epsilon(1e-12));
  Vec3 lo, hi;
  m.bounds(lo, hi);
  CHECK(lo.x == doctest::Approx(0.75).epsilon(1e-12));
  CHECK(hi.x == doctest::Approx(1.25).epsilon(1e-12));
  CHECK(lo.z == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(hi.z == doctest::Approx(0.5).epsilon(1e-12));
}

TEST_CASE("invalid parameters throw, naming the parameter and its value") {
  auto screw_msg = [](auto&& edit) {
    ScrewParams p = ref160_params(2.0);
    edit(p);
    return thrown_message([&] { make_screw(p); });
  };
  std::string msg = screw_msg([](ScrewParams& p) { p.shaft_diameter_m = 0.2; });
  CHECK(msg.find("shaft_diameter_m = 0.2") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.thickness_m = 0.08; });
  CHECK(msg.find("thickness_m = 0.08") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.outer_diameter_m = -1; });
  CHECK(msg.find("outer_diameter_m = -1") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.segments_per_turn = 0; });
  CHECK(msg.find("segments_per_turn = 0") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.radial_divisions = 0; });
  CHECK(msg.find("radial_divisions = 0") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.segments.front().pitch_m = 0; });
  CHECK(msg.find("segments[0].pitch_m = 0") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.segments.front().turns = 0; });
  CHECK(msg.find("segments[0].turns = 0") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) {
    p.segments.push_back(p.segments.front());
    p.segments.back().hand = Hand::kLeft;
  });
  CHECK(msg.find("segments[1].gap_before_m = 0") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) {
    p.periodic = true;
    p.segments.front().turns = 2.5;
  });
  CHECK(msg.find("turns = 2.5") != std::string::npos);
  msg = screw_msg([](ScrewParams& p) { p.outer_diameter_end_m = 0.05; });
  CHECK(msg.find("outer_diameter_end_m = 0.05") != std::string::npos);
  TubeParams tube;
  tube.radius_m = 0;
  CHECK(thrown_message([&] { make_tube(tube); }).find("radius_m = 0") != std::string::npos);
  TroughParams trough;
  trough.length_m = -2;
  CHECK(thrown_message([&] { make_trough(trough); }).find("length_m = -2") != std::string::npos);
  trough.length_m = 1;
  trough.segments_per_turn = 31;
  CHECK(thrown_message([&] { make_trough(trough); }).find("segments_per_turn = 31") != std::string::npos);
  HopperParams hopper;
  hopper.height_m = 0;
  CHECK(thrown_message([&] { make_hopper(hopper); }).find("height_m = 0") != std::string::npos);
}

TEST_CASE("ASCII STL round trip") {
  TubeParams p;
  p.end_caps = true;
  p.segments_per_turn = 12;
  const TriangleMesh m = make_tube(p);
  const std::string path = std::string(AUGER_BINARY_DIR) + "/test_screw_geometry_tube.stl";
  write_stl_ascii(m, path);
  const TriangleMesh back = read_stl(path);
  CHECK(back.triangle_count() == m.triangle_count());
  CHECK(back.vertices.size() == m.vertices.size());
  CHECK(enclosed_volume(back) == doctest::Approx(enclosed_volume(m)).epsilon(1e-7));
  std::remove(path.c_str());
}

TEST_CASE("a sphere resting inside a generated tube feels the analytic CylinderWall's force") {
  MaterialTable mt;
  mt.add({"cement", 1675.0, 1.0e7, 0.25});
  mt.add({"steel", 7800.0, 1.0e7, 0.25});
  mt.set_pair(0, 0, {0.5, 0.3, 0.0});
  mt.set_pair(0, 1, {0.5, 0.3, 0.0});
  mt.set_pair(1, 1, {0.5, 0.3, 0.0});
  const double R = 0.003, r = 0.085, delta = 2e-5;
  TubeParams tp;
  tp.radius_m = r;
  tp.length_m = 0.1;
  tp.circumscribed = true;  // the flat faces touch radius r
  // The bottom face's middle (theta = 3 pi / 2 is a face middle for 90 segments), off its edges along x.
  const Vec3 at{0.0503, 0.0, -(r - R + delta)};
  auto force = [&](bool mesh) {
    SystemConfig cfg;
    cfg.gravity_m_s2 = {0, 0, 0};
    System sys(mt, cfg);
    if (mesh) {
      RotatingMesh rm;
      rm.mesh = make_tube(tp);
      rm.material = 1;
      sys.add_mesh(rm);
    } else {
      sys.add_cylinder({{0, 0, 0}, {1, 0, 0}, r, true, 1, "tube"});
    }
    sys.add_particle(at, {}, R, 0);
    sys.initialize();
    return sys.wall_load(0).force_N;
  };
  const Vec3 fm = force(true), fc = force(false);
  const double hertz = 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(R) * std::pow(delta, 1.5);
  CHECK(-fc.z == doctest::Approx(hertz).epsilon(1e-9));
  CHECK(fm.z == doctest::Approx(fc.z).epsilon(1e-9));
  CHECK(std::abs(fm.x) < 1e-9 * hertz);
  CHECK(std::abs(fm.y) < 1e-9 * hertz);
}

TEST_CASE("mesh generators refuse counts that would take the machine's memory") {
  {
    ScrewParams p = ref160_params(3.0);
    p.segments_per_turn = 1000000000;
    CHECK_THROWS_WITH_AS(make_screw(p), doctest::Contains("segments_per_turn"), std::invalid_argument);
  }
  {
    ScrewParams p = ref160_params(3.0);
    p.radial_divisions = 1000000000;
    CHECK_THROWS_WITH_AS(make_screw(p), doctest::Contains("radial_divisions"), std::invalid_argument);
  }
  {
    ScrewParams p = ref160_params(3.0);
    p.segments.front().turns = 1e9;
    CHECK_THROWS_WITH_AS(make_screw(p), doctest::Contains("turns"), std::invalid_argument);
  }
  {
    // Within each limit but too many triangles in all: refused too.
    ScrewParams p = ref160_params(3.0);
    p.segments_per_turn = 30000;
    p.radial_divisions = 1000;
    CHECK_THROWS_WITH_AS(make_screw(p), doctest::Contains("triangles"), std::invalid_argument);
  }
  TubeParams t;
  t.axial_spacing_m = 1e-12;
  CHECK_THROWS_WITH_AS(make_tube(t), doctest::Contains("at most"), std::invalid_argument);
  TroughParams tr;
  tr.segments_per_turn = 2000000000;
  CHECK_THROWS_AS(make_trough(tr), std::invalid_argument);
  HopperParams h;
  h.element_size_m = 1e-9;
  CHECK_THROWS_AS(make_hopper(h), std::invalid_argument);
}
