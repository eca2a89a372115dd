// ParaView snapshots (vtk.hpp): particles written as .vtu points and a mesh at its turned pose as
// .vtp polygons, both in ASCII VTK XML.
#include "auger/dem/io/vtk.hpp"
#include "auger/dem/errors.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace auger::dem {

namespace {

void vec_array(std::ofstream& out, const char* name, const std::vector<Vec3>& v) {
  out << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& a : v) out << a.x << ' ' << a.y << ' ' << a.z << '\n';
  out << "</DataArray>\n";
}

}  // namespace

void write_particles_vtu(const System& sys, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw IoFailure(path + ": cannot open for writing");
  const Particles& p = sys.particles();
  const std::size_t n = p.size();
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n<PointData>\n";
  out << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (double r : p.radius) out << r << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt32\" Name=\"id\" format=\"ascii\">\n";
  for (auto id : p.id) out << id << '\n';
  out << "</DataArray>\n";
  vec_array(out, "velocity", p.v);
  vec_array(out, "angular_velocity", p.w);
  out << "</PointData>\n<Points>\n";
  vec_array(out, "points", p.x);
  out << "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << "1\n";  // VTK_VERTEX
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  if (!out) throw IoFailure(path + ": write failed");
}

void write_mesh_vtp(const TriangleMesh& mesh, const std::string& path, const Vec3& axis_point, const Vec3& axis_dir,
                    double angle_rad) {
  std::ofstream out(path);
  if (!out) throw IoFailure(path + ": cannot open for writing");
  const double l = norm(axis_dir);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>(path + ": axis is zero");
  const Rot3 rot = Rot3::about(axis_dir * (1.0 / l), angle_rad);
  std::vector<Vec3> pts;
  pts.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) pts.push_back(rot.apply(v - axis_point) + axis_point);
  const std::size_t nt = mesh.triangle_count();
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfPolys=\"" << nt << "\">\n<Points>\n";
  vec_array(out, "points", pts);
  out << "</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nt; ++t)
    out << mesh.triangles[3 * t] << ' ' << mesh.triangles[3 * t + 1] << ' ' << mesh.triangles[3 * t + 2] << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nt; ++t) out << 3 * (t + 1) << '\n';
  out << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw IoFailure(path + ": write failed");
}

}  // namespace auger::dem
