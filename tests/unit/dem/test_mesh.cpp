// Triangle meshes (mesh.hpp): closest point and feature, STL read and written in both forms and
// its errors, the contact bins, the periodic weld and the refusal of absurd coordinates.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <fstream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "auger/dem/walls/mesh.hpp"

using namespace auger::dem;

TEST_CASE("closest point on a triangle and its feature") {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  Feature f;
  Vec3 q = closest_point_on_triangle({0.2, 0.2, 1}, a, b, c, f);
  CHECK(f == Feature::kFace);
  CHECK(norm(q - Vec3{0.2, 0.2, 0}) < 1e-15);
  q = closest_point_on_triangle({0.5, -1, 0.3}, a, b, c, f);
  CHECK(f == Feature::kEdge01);
  CHECK(norm(q - Vec3{0.5, 0, 0}) < 1e-15);
  q = closest_point_on_triangle({1, 1, 0}, a, b, c, f);
  CHECK(f == Feature::kEdge12);
  CHECK(norm(q - Vec3{0.5, 0.5, 0}) < 1e-15);
  q = closest_point_on_triangle({-1, 0.5, 0}, a, b, c, f);
  CHECK(f == Feature::kEdge20);
  closest_point_on_triangle({-1, -1, 0}, a, b, c, f);
  CHECK(f == Feature::kVertex0);
  closest_point_on_triangle({2, -0.1, 0}, a, b, c, f);
  CHECK(f == Feature::kVertex1);
  closest_point_on_triangle({-0.1, 2, 0}, a, b, c, f);
  CHECK(f == Feature::kVertex2);
}

TEST_CASE("closest point agrees with a brute-force search") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)}, p{u(rng), u(rng), u(rng)};
    Feature f;
    const double d = norm(p - closest_point_on_triangle(p, a, b, c, f));
    double best = 1e9;
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        best = std::min(best, norm(p - q));
      }
    CHECK(d <= best + 1e-12);
    CHECK(d > best - 0.02);
  }
}

TEST_CASE("STL: binary and ASCII read back the same triangles, vertices welded") {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {1, 1, 0});
  m.add_triangle({0, 0, 0}, {1, 1, 0}, {0, 1, 0});
  m.weld(1e-9);
  CHECK(m.vertices.size() == 4);
  const std::string bin = std::string(AUGER_BINARY_DIR) + "/dem_unit_mesh_test.stl";
  write_stl(m, bin);
  const TriangleMesh b = read_stl(bin, 2.0);
  CHECK(b.triangle_count() == 2);
  CHECK(b.vertices.size() == 4);
  const std::string ascii =
      "solid sq\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n  endloop\n"
      " endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n"
      " endfacet\nendsolid sq\n";
  const TriangleMesh a = parse_stl(ascii, "sq.stl", 2.0);
  CHECK(a.triangle_count() == 2);
  CHECK(a.vertices.size() == 4);
  Vec3 lo, hi, lo2, hi2;
  a.bounds(lo, hi);
  b.bounds(lo2, hi2);
  CHECK(norm(hi - Vec3{2, 2, 0}) < 1e-12);
  CHECK(norm(hi2 - hi) < 1e-12);
  std::remove(bin.c_str());
}

TEST_CASE("STL errors name the file and the line") {
  const std::string bad = "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n";
  try {
    parse_stl(bad, "bad.stl");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("bad.stl:4") != std::string::npos);
  }
  CHECK_THROWS_AS(parse_stl(std::string(100, '\0'), "short.stl"), std::runtime_error);
  CHECK_THROWS_AS(read_stl("/nonexistent/file.stl"), std::runtime_error);
}

TEST_CASE("bins find every triangle within the margin") {
  TriangleMesh m;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 0.1), s(-0.01, 0.01);
  for (int k = 0; k < 500; ++k) {
    const Vec3 a{u(rng), u(rng), u(rng)};
    m.add_triangle(a, a + Vec3{s(rng), s(rng), s(rng)}, a + Vec3{s(rng), s(rng), s(rng)});
  }
  m.weld(1e-12);
  const double margin = 0.006;
  const MeshBins bins(m, margin, margin);
  for (int q = 0; q < 300; ++q) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    std::set<TriangleIndex> found;
    const TriangleIndex *b, *e;
    bins.query(p, b, e);
    for (; b != e; ++b) found.insert(*b);
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      Feature f;
      const Vec3 cp = closest_point_on_triangle(p, m.vertices[m.triangles[3 * t]], m.vertices[m.triangles[3 * t + 1]],
                                                m.vertices[m.triangles[3 * t + 2]], f);
      if (norm(p - cp) < margin) CHECK(found.count(static_cast<TriangleIndex>(t)) == 1);
    }
  }
}

TEST_CASE("periodic weld gives images across the period one topology id") {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {0.5, 0, 0}, {0, 1, 0});
  m.add_triangle({0.5, 0, 0}, {1.0, 0, 0}, {1.0, 1, 0});
  m.weld(1e-9, 0, 1.0);
  // vertex (0,0,0) and (1,0,0) are images; (0,1,0) and (1,1,0) too
  CHECK(m.topology[m.triangles[0]] == m.topology[m.triangles[4]]);
  CHECK(m.topology[m.triangles[2]] == m.topology[m.triangles[5]]);
  CHECK(m.topology[m.triangles[1]] != m.topology[m.triangles[0]]);
}

TEST_CASE("STL: a coordinate that is not finite or absurdly large is refused with file and triangle") {
  auto ascii = [](const std::string& z) {
    return "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
           "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 " +
           z + "\n  endloop\n endfacet\nendsolid x\n";
  };
  for (const char* z : {"3e38", "-2e4"}) {
    CAPTURE(z);
    try {
      parse_stl(ascii(z), "odd.stl");
      FAIL("no error");
    } catch (const std::runtime_error& e) {
      const std::string w = e.what();
      CHECK(w.find("odd.stl") != std::string::npos);
      CHECK(w.find("triangle 2") != std::string::npos);
    }
  }
  // Binary, one float +inf or NaN.
  for (const float odd : {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
    std::string bin(84 + 50, '\0');
    const std::uint32_t n = 1;
    std::memcpy(&bin[80], &n, 4);
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, odd};
    std::memcpy(&bin[84 + 12], v, sizeof v);
    CHECK_THROWS_WITH_AS(parse_stl(bin, "inf.stl"), doctest::Contains("triangle 1"), std::runtime_error);
  }
  // A large (but finite and allowed) mesh with huge triangles keeps its bins bounded.
  TriangleMesh big;
  for (int k = 0; k < 200; ++k) big.add_triangle({-9e3, -9e3, -9e3 + k}, {9e3, -9e3, 9e3}, {0, 9e3, 0});
  big.weld(1e-9);
  const MeshBins bins(big, 0.001, 0.001);
  CHECK(bins.bytes() < 400u * 1024u * 1024u);
  // A margin whose span overflows (a checkpoint's r_max of 1e308) is refused; it coarsened for ever.
  CHECK_THROWS_WITH_AS(MeshBins(big, 1e308, 1e308), doctest::Contains("spans more than a double"), std::invalid_argument);
}
