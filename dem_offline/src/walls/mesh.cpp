// Triangle meshes (mesh.hpp): vertex welding (with periodic images), STL read and written in
// ASCII or binary with its coordinates checked, and the bin grid of a mesh's contact search.
#include "auger/dem/walls/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "auger/dem/errors.hpp"
#include "auger/dem/io/gzip_io.hpp"

namespace auger::dem {

void TriangleMesh::add_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  for (const Vec3* v : {&a, &b, &c}) {
    triangles.push_back(static_cast<std::uint32_t>(vertices.size()));
    vertices.push_back(*v);
  }
}

void TriangleMesh::weld(double tol_m, int axis, double period_m) {
  if (!(tol_m > 0.0)) throw BadInput<std::invalid_argument>("weld tolerance must be > 0");
  struct Key {
    long long a, b, c;
    bool operator==(const Key& o) const { return a == o.a && b == o.b && c == o.c; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      // Unsigned: the products of far-off cells wrap instead of overflowing.
      const auto u = [](long long v) { return static_cast<unsigned long long>(v); };
      return static_cast<std::size_t>(u(k.a) * 73856093ULL ^ u(k.b) * 19349663ULL ^ u(k.c) * 83492791ULL);
    }
  };
  auto key = [tol_m](const Vec3& v) {
    return Key{std::llround(v.x / tol_m), std::llround(v.y / tol_m), std::llround(v.z / tol_m)};
  };
  // 1. Equal positions share one vertex.
  std::unordered_map<Key, std::uint32_t, Hash> index;
  std::vector<Vec3> out;
  std::vector<std::uint32_t> remap(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    auto it = index.find(key(vertices[i]));
    if (it == index.end()) {
      it = index.emplace(key(vertices[i]), static_cast<std::uint32_t>(out.size())).first;
      out.push_back(vertices[i]);
    }
    remap[i] = it->second;
  }
  for (auto& t : triangles) t = remap[t];
  vertices = std::move(out);
  // 2. Periodic images share one topology id.
  topology.resize(vertices.size());
  if (axis < 0 || !(period_m > 0.0)) {
    for (std::size_t i = 0; i < vertices.size(); ++i) topology[i] = static_cast<std::uint32_t>(i);
    return;
  }
  Vec3 lo, hi;
  bounds(lo, hi);
  const double ptol = std::max(tol_m, 1e-7 * std::max(1e-3, norm(hi - lo)));
  auto pkey = [ptol](const Vec3& v) {
    return Key{std::llround(v.x / ptol), std::llround(v.y / ptol), std::llround(v.z / ptol)};
  };
  std::unordered_map<Key, std::uint32_t, Hash> periodic;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    Vec3 v = vertices[i];
    // Periodic images may differ by float rounding (STL stores floats): match them coarser.
    double q = std::fmod(v[axis] - lo[axis], period_m);
    if (q < 0.0) q += period_m;
    if (q > period_m - 0.5 * ptol) q -= period_m;
    v.at(axis) = q;
    auto it = periodic.find(pkey(v));
    if (it == periodic.end()) it = periodic.emplace(pkey(v), static_cast<std::uint32_t>(i)).first;
    topology[i] = it->second;
  }
}

void TriangleMesh::bounds(Vec3& lo, Vec3& hi) const {
  lo = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  for (const Vec3& v : vertices)
    for (int k = 0; k < 3; ++k) {
      lo.at(k) = std::min(lo[k], v[k]);
      hi.at(k) = std::max(hi[k], v[k]);
    }
}

void TriangleMesh::translate(const Vec3& d) {
  for (Vec3& v : vertices) v += d;
}

TriangleMesh read_stl(const std::string& path, double scale) {
  return parse_stl(read_file_maybe_gzip(path), path, scale);
}

namespace {

bool looks_ascii(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (bytes.compare(i, 5, "solid") != 0) return false;
  // Binary files may also start with "solid": trust the size formula when it fits.
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84ull + 50ull * n == bytes.size()) return false;
  }
  return true;
}

void check_stl_coordinates(const TriangleMesh& mesh, const std::string& name) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double v = mesh.vertices[i][k];
      if (std::isfinite(v) && std::fabs(v) <= kMaxStlCoordinate_m) continue;
      std::ostringstream msg;
      msg << name << ": triangle " << i / 3 + 1 << ", vertex " << i % 3 + 1 << ": coordinate " << "xyz"[k] << " = "
          << v << " m" << (std::isfinite(v) ? "" : " is not finite") << "; coordinates must be finite and within +-"
          << kMaxStlCoordinate_m << " m after scaling";
      throw BadInput<std::runtime_error>(msg.str());
    }
}

}  // namespace

TriangleMesh parse_stl(const std::string& bytes, const std::string& name, double scale) {
  TriangleMesh mesh;
  if (!looks_ascii(bytes)) {
    if (bytes.size() < 84) throw BadInput<std::runtime_error>(name + ": binary STL shorter than its 84-byte header");
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() < 84ull + 50ull * n)
      throw BadInput<std::runtime_error>(name + ": binary STL says " + std::to_string(n) + " triangles but holds " +
                                         std::to_string((bytes.size() - 84) / 50));
    for (std::uint32_t t = 0; t < n; ++t) {
      const char* p = bytes.data() + 84 + 50ull * t + 12;
      Vec3 c[3];
      for (int k = 0; k < 3; ++k) {
        float f[3];
        std::memcpy(f, p + 12 * k, 12);
        c[k] = Vec3{f[0] * scale, f[1] * scale, f[2] * scale};
      }
      mesh.add_triangle(c[0], c[1], c[2]);
    }
  } else {
    std::istringstream in(bytes);
    std::string line;
    int line_no = 0;
    Vec3 c[3];
    int nv = 0;
    while (std::getline(in, line)) {
      ++line_no;
      std::istringstream ls(line);
      std::string word;
      if (!(ls >> word)) continue;
      if (word == "vertex") {
        double x, y, z;
        if (!(ls >> x >> y >> z))
          throw BadInput<std::runtime_error>(name + ":" + std::to_string(line_no) + ": 'vertex' needs three numbers");
        if (nv >= 3)
          throw BadInput<std::runtime_error>(name + ":" + std::to_string(line_no) + ": a facet with more than 3 vertices");
        c[nv++] = Vec3{x * scale, y * scale, z * scale};
      } else if (word == "endloop") {
        if (nv != 3)
          throw BadInput<std::runtime_error>(name + ":" + std::to_string(line_no) + ": a facet with " + std::to_string(nv) + " vertices");
        mesh.add_triangle(c[0], c[1], c[2]);
        nv = 0;
      } else if (word != "solid" && word != "facet" && word != "outer" && word != "endfacet" && word != "endsolid") {
        throw BadInput<std::runtime_error>(name + ":" + std::to_string(line_no) + ": unexpected '" + word + "'");
      }
    }
  }
  if (mesh.triangle_count() == 0) throw BadInput<std::runtime_error>(name + ": no triangles");
  check_stl_coordinates(mesh, name);
  Vec3 lo, hi;
  mesh.bounds(lo, hi);
  mesh.weld(1e-9 * std::max(1e-3, norm(hi - lo)));
  return mesh;
}

void write_stl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoFailure(path + ": cannot open for writing");
  char header[80] = "auger-dem binary STL";
  out.write(header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangle_count());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    const Vec3& a = mesh.vertices[mesh.triangles[3 * t]];
    const Vec3& b = mesh.vertices[mesh.triangles[3 * t + 1]];
    const Vec3& c = mesh.vertices[mesh.triangles[3 * t + 2]];
    Vec3 nrm = cross(b - a, c - a);
    const double l = norm(nrm);
    if (l > 0) nrm *= 1.0 / l;
    float f[12] = {float(nrm.x), float(nrm.y), float(nrm.z), float(a.x), float(a.y), float(a.z),
                   float(b.x),   float(b.y),   float(b.z),   float(c.x), float(c.y), float(c.z)};
    out.write(reinterpret_cast<const char*>(f), 48);
    const char attr[2] = {0, 0};
    out.write(attr, 2);
  }
  if (!out) throw IoFailure(path + ": write failed");
}

void write_stl_ascii(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw IoFailure(path + ": cannot open for writing");
  out.precision(9);
  out << "solid auger-dem\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3& a = mesh.vertices[mesh.triangles[3 * t]];
    const Vec3& b = mesh.vertices[mesh.triangles[3 * t + 1]];
    const Vec3& c = mesh.vertices[mesh.triangles[3 * t + 2]];
    Vec3 nrm = cross(b - a, c - a);
    const double l = norm(nrm);
    if (l > 0) nrm *= 1.0 / l;
    out << "facet normal " << nrm.x << ' ' << nrm.y << ' ' << nrm.z << "\n outer loop\n";
    for (const Vec3* v : {&a, &b, &c}) out << "  vertex " << v->x << ' ' << v->y << ' ' << v->z << '\n';
    out << " endloop\nendfacet\n";
  }
  out << "endsolid auger-dem\n";
  if (!out) throw IoFailure(path + ": write failed");
}

MeshBins::MeshBins(const TriangleMesh& mesh, double margin_m, double cell_m) : margin_(margin_m) {
  if (!(cell_m > 0.0) || !(margin_m >= 0.0))
    throw BadInput<std::invalid_argument>("MeshBins: cell and margin must be > 0");
  Vec3 lo, hi;
  mesh.bounds(lo, hi);
  lo -= Vec3{margin_m, margin_m, margin_m};
  hi += Vec3{margin_m, margin_m, margin_m};
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(lo[k]) || !std::isfinite(hi[k]))
      throw BadInput<std::invalid_argument>("MeshBins: the mesh has a coordinate that is not finite");
    // An infinite span would make every cell count infinite, and the coarsening below endless.
    if (!std::isfinite(hi[k] - lo[k]))
      throw BadInput<std::invalid_argument>("MeshBins: the mesh with its margin spans more than a double holds");
  }
  // Keep the grid under ~2^24 cells and the bin lists under ~2^25 entries (about 200 MB in
  // all), whatever the triangles' sizes: large triangles make the cells coarser.
  const std::size_t nt_all = mesh.triangle_count();
  auto entries = [&](double cell) {
    double sum = 0.0;
    for (std::size_t t = 0; t < nt_all && sum < 1e300; ++t) {
      double n = 1.0;
      for (int k = 0; k < 3; ++k) {
        double a = 1e300, b = -1e300;
        for (int c = 0; c < 3; ++c) {
          const double v = mesh.vertices[mesh.triangles[3 * t + c]][k];
          a = std::min(a, v);
          b = std::max(b, v);
        }
        n *= std::floor((b - a + 2.0 * margin_m) / cell) + 2.0;
      }
      sum += n;
    }
    return sum;
  };
  double cell = cell_m;
  for (;;) {
    double cells = 1.0;
    for (int k = 0; k < 3; ++k) cells *= std::floor((hi[k] - lo[k]) / cell) + 1.0;
    if (cells < 16.0e6 && entries(cell) < 32.0e6) break;
    cell *= 1.25;
  }
  lo_ = lo;
  inv_cell_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k) n_[k] = static_cast<int>((hi[k] - lo[k]) * inv_cell_) + 1;
  const std::size_t ncell = std::size_t(n_[0]) * n_[1] * n_[2];
  std::vector<std::uint32_t> count(ncell + 1, 0);
  auto for_cells = [&](std::size_t t, auto&& fn) {
    Vec3 tlo{1e300, 1e300, 1e300}, thi{-1e300, -1e300, -1e300};
    for (int c = 0; c < 3; ++c) {
      const Vec3& v = mesh.vertices[mesh.triangles[3 * t + c]];
      for (int k = 0; k < 3; ++k) { tlo.at(k) = std::min(tlo[k], v[k]); thi.at(k) = std::max(thi[k], v[k]); }
    }
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = std::max(0, static_cast<int>((tlo[k] - margin_m - lo_[k]) * inv_cell_));
      b[k] = std::min(n_[k] - 1, static_cast<int>((thi[k] + margin_m - lo_[k]) * inv_cell_));
    }
    for (int i = a[0]; i <= b[0]; ++i)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int k = a[2]; k <= b[2]; ++k) fn((std::size_t(i) * n_[1] + j) * n_[2] + k);
  };
  const std::size_t nt = mesh.triangle_count();
  for (std::size_t t = 0; t < nt; ++t) for_cells(t, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < ncell; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.resize(start_[ncell]);
  for (std::size_t t = 0; t < nt; ++t)
    for_cells(t, [&](std::size_t c) { items_[count[c]++] = static_cast<TriangleIndex>(t); });
}

void MeshBins::query(const Vec3& p, const TriangleIndex*& begin, const TriangleIndex*& end) const {
  begin = end = nullptr;
  if (start_.empty()) return;
  int idx[3];
  for (int k = 0; k < 3; ++k) {
    const double q = (p[k] - lo_[k]) * inv_cell_;
    if (!(q >= 0.0) || q >= n_[k]) return;
    idx[k] = static_cast<int>(q);
  }
  const std::size_t c = (std::size_t(idx[0]) * n_[1] + idx[1]) * n_[2] + idx[2];
  begin = items_.data() + start_[c];
  end = items_.data() + start_[c + 1];
}

}  // namespace auger::dem
