// The REF-160 case built from its shared folder (ref160.hpp): the folder found at run time
// (AUGER_REF160_DIR, else next to the program), the screw STL and the settled start state read
// (its sphere count checked), and the paper's cement materials set.
#include "auger/dem/scenario/ref160.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "auger/dem/errors.hpp"
#include "auger/dem/io/gzip_io.hpp"
#include "auger/dem/walls/mesh.hpp"

namespace auger::dem {

std::vector<Vec3> read_xyz(const std::string& path) {
  const std::string text = read_file_maybe_gzip(path);
  std::istringstream in(text);
  std::string line;
  std::vector<Vec3> out;
  std::unordered_map<long long, int> first_line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    long long id;
    Vec3 p;
    if (!(ls >> id >> p.x >> p.y >> p.z))
      throw BadInput<std::runtime_error>(path + ":" + std::to_string(line_no) + ": expected 'id x y z', got '" + line + "'");
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw BadInput<std::runtime_error>(path + ":" + std::to_string(line_no) + ": a coordinate that is not finite");
    const auto [at, fresh] = first_line.emplace(id, line_no);
    if (!fresh)
      throw BadInput<std::runtime_error>(path + ":" + std::to_string(line_no) + ": sphere id " + std::to_string(id) +
                               " given twice (first on line " + std::to_string(at->second) + ")");
    out.push_back(p);
  }
  if (out.empty()) throw BadInput<std::runtime_error>(path + ": no particles");
  return out;
}

namespace {

bool holds_ref160(const std::string& dir) {
  std::ifstream f(dir + "/screw.stl.gz", std::ios::binary);
  return static_cast<bool>(f);
}

// The folder of the running program (Linux: /proc/self/exe); empty where it cannot be read.
std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::string find_ref160_dir(const std::vector<std::string>& candidates) {
  std::string looked;
  for (const auto& d : candidates) {
    if (holds_ref160(d)) return d;
    looked += "\n  " + d;
  }
  // Set on purpose, it is the answer: a wrong one is an error, not a reason to take another copy.
  if (const char* env = std::getenv(kRef160DirEnv); env != nullptr && *env != '\0') {
    if (holds_ref160(env)) return env;
    throw IoFailure(std::string("REF-160 case folder not found: ") + kRef160DirEnv + "=" + env +
                             " holds no screw.stl.gz" + (looked.empty() ? "" : "; looked also in:" + looked));
  }
  std::vector<std::string> tries;
  const std::filesystem::path exe = executable_dir();
  if (!exe.empty()) {
    tries.push_back((exe / "../share/auger/cases/REF-160").lexically_normal().string());  // installed: PREFIX/bin
    const std::filesystem::path root = (exe / "../..").lexically_normal();                 // build tree: ROOT/build/apps
    tries.push_back((root / "shared/cases/REF-160").string());
    tries.push_back((root / "../shared/cases/REF-160").lexically_normal().string());
  }
  tries.push_back("../shared/cases/REF-160");
  tries.push_back("shared/cases/REF-160");
  for (const auto& d : tries) {
    if (holds_ref160(d)) return d;
    looked += "\n  " + d;
  }
  throw IoFailure(std::string("REF-160 case folder not found (no screw.stl.gz); set ") + kRef160DirEnv +
                           " to it (or give case_dir / --case-dir); looked in:" + looked);
}

Ref160System make_ref160(const Ref160Options& o) {
  MaterialTable mt;
  const MaterialIndex cement = mt.add({"cement", 1675.0, 1.0e7, 0.25});
  const MaterialIndex steel = mt.add({"wall", 7800.0, 1.0e7, 0.25});
  PairProperties pp{0.5, 0.25, 0.1}, pw{0.5, 0.52, 0.01};
  pp.rolling_model = pw.rolling_model = o.rolling_model;
  mt.set_pair(cement, cement, pp);
  mt.set_pair(cement, steel, pw);
  mt.set_pair(steel, steel, pw);
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, -9.81};
  cfg.dt_s = o.dt_s;
  cfg.periodic = {0, 0.0, Ref160::kPeriod_m};
  cfg.threads = o.threads;
  cfg.track_energy = o.track_energy;
  cfg.skin_m = o.skin_m;
  cfg.mesh_contacts = o.mesh_contacts;
  Ref160System out;
  out.system = std::make_unique<System>(mt, cfg);
  System& sys = *out.system;
  RotatingMesh screw;
  screw.mesh = read_stl(o.case_dir + "/screw.stl.gz");
  screw.axis_point = {0, 0, 0};
  screw.axis_dir = {1, 0, 0};
  screw.omega_rad_s = o.omega_rad_s;
  screw.material = steel;
  screw.name = "screw";
  out.screw_wall = sys.add_mesh(std::move(screw));
  out.tube_wall = sys.add_cylinder({{0, 0, 0}, {1, 0, 0}, Ref160::kTubeRadius_m, true, steel, "tube"});
  if (!(o.keep_fraction > 0.0 && o.keep_fraction <= 1.0))
    throw BadInput<std::invalid_argument>("REF-160: keep_fraction must be in (0, 1], got " + std::to_string(o.keep_fraction));
  const std::string settled = o.case_dir + "/settled_xyz.txt.gz";
  const std::vector<Vec3> start = read_xyz(settled);
  if (start.size() != Ref160::kSettledSpheres)
    throw BadInput<std::runtime_error>(settled + ": holds " + std::to_string(start.size()) + " spheres; the REF-160 start state has " +
                             std::to_string(Ref160::kSettledSpheres) + " (its README): truncated, or not that file");
  // The lowest keep_fraction of the spheres: below the z of the first one left out.
  double z_cut = o.keep_below_z_m;
  if (o.keep_fraction < 1.0) {
    std::vector<double> z;
    for (const Vec3& p : start) z.push_back(p.z);
    const auto keep = static_cast<std::size_t>(std::llround(o.keep_fraction * static_cast<double>(z.size())));
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(keep), z.end());
    z_cut = std::min(z_cut, z[keep]);
  }
  for (const Vec3& p : start)
    if (p.z < z_cut) sys.add_particle(p, {}, Ref160::kParticleRadius_m, cement);
  return out;
}

}  // namespace auger::dem
