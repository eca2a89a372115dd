// The screw's wall contacts written at sample steps (WallContactDump), and the census that reads
// ours or a LIGGGHTS dump local, sorts the contacts to flight faces, rim and shaft, and counts the
// spheres pinched between rim and trough (contact_census.hpp).
#include "auger/dem/measure/contact_census.hpp"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "auger/dem/errors.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

WallContactDump::WallContactDump(const std::string& path, std::size_t wall, std::uint64_t every_steps,
                                 const System& sys)
    : path_(path), out_(path), wall_(wall), every_(every_steps) {
  if (every_ == 0) throw BadInput<std::invalid_argument>(path + ": contacts every 0 steps");
  if (!out_) throw IoFailure(path + ": cannot open for writing");
  out_ << "# auger-dem wall contacts of '" << sys.wall_name(wall) << "' every " << every_
       << " steps; each sample opens with '# sample t_s'; force: the wall's on the particle\n"
       << "t_s,particle,radius_m,cx,cy,cz,px,py,pz,fx,fy,fz\n"
       << std::setprecision(9);
}

void WallContactDump::before_step(System& sys) {
  armed_ = (sys.steps() + 1) % every_ == 0;
  if (armed_) sys.record_wall_contacts(static_cast<std::int64_t>(wall_));
}

void WallContactDump::after_step(System& sys) {
  if (!armed_) return;
  const Particles& p = sys.particles();
  const double t = sys.time_s();
  out_ << "# sample " << t << "\n";
  for (const WallContactRecord& c : sys.wall_contact_record()) {
    const Vec3& x = p.x[c.particle];
    const Vec3& f = c.force_on_particle_N;
    out_ << t << "," << c.particle << "," << p.radius[c.particle] << "," << c.point.x << "," << c.point.y << ","
         << c.point.z << "," << x.x << "," << x.y << "," << x.z << "," << f.x << "," << f.y << "," << f.z << "\n";
  }
  sys.record_wall_contacts(-1);
  if (!out_) throw IoFailure(path_ + ": write failed");
}

namespace {

struct Contact {
  Vec3 point, x, f;
  double radius;
  long id;  // the particle
};

struct Sums {
  double n = 0, torque = 0, fn = 0, ft = 0, ratio = 0, spheres = 0;
  std::set<long> ids;  // the particles touching in this sample
  void add(long id, double tq, double fnv, double ftv) {
    ids.insert(id);
    n += 1;
    torque += tq;
    fn += fnv;
    ft += ftv;
    ratio += fnv > 0 ? ftv / fnv : 0.0;
  }
  void end_sample() {
    spheres += static_cast<double>(ids.size());
    ids.clear();
  }
  CensusGroup mean(std::size_t samples) const {
    CensusGroup g;
    g.contacts = n / static_cast<double>(samples);
    g.spheres = spheres / static_cast<double>(samples);
    g.torque_N_m = torque / static_cast<double>(samples);
    if (n > 0) {
      g.normal_N = fn / n;
      g.tangential_N = ft / n;
      g.mobilised = ratio / n;
    }
    return g;
  }
};

class Classifier {
 public:
  explicit Classifier(const CensusGeometry& g) : g_(g), u_(g.axis_dir * (1.0 / norm(g.axis_dir))) {
    // The U-trough's side direction: horizontal and across the axis.
    side_ = cross(Vec3{0, 0, 1}, u_);
    const double s = norm(side_);
    side_ = s > 1e-12 ? side_ * (1.0 / s) : Vec3{0, 1, 0};
  }

  void add(const Contact& c, Sums& flight, Sums& rim, Sums& shaft, Sums& all, Sums& pinched) const {
    // LIGGGHTS lists the triangles near a sphere, touching or not: a contact is one with a force.
    if (!(norm2(c.f) > 0.0)) return;
    const Vec3 lever = c.point - g_.axis_point;
    const double rho_c = norm(lever - dot(lever, u_) * u_);
    const double torque = dot(u_, cross(lever, c.f * -1.0));
    Vec3 n = c.x - c.point;
    const double dn = norm(n);
    n = dn > 0 ? n * (1.0 / dn) : Vec3{};
    const double fn = std::fabs(dot(c.f, n));
    const double ft = norm(c.f - dot(c.f, n) * n);
    all.add(c.id, torque, fn, ft);
    if (rho_c >= g_.rim_radius_m - g_.band_m) {
      rim.add(c.id, torque, fn, ft);
      if (touches_trough(c)) pinched.add(c.id, torque, fn, ft);
    } else if (rho_c <= g_.shaft_radius_m + g_.band_m) {
      shaft.add(c.id, torque, fn, ft);
    } else {
      flight.add(c.id, torque, fn, ft);
    }
  }

 private:
  bool touches_trough(const Contact& c) const {
    const double r = c.radius > 0 ? c.radius : g_.particle_radius_m;
    const Vec3 rel = c.x - g_.axis_point;
    const Vec3 q = rel - dot(rel, u_) * u_;
    const double R = g_.trough_radius_m;
    if (!g_.u_trough) return norm(q) + r > R;
    const double up = q.z;
    if (up <= 0.0) return norm(q) + r > R;
    return std::fabs(dot(q, side_)) + r > R;
  }

  CensusGeometry g_;
  Vec3 u_, side_;
};

[[noreturn]] void bad(const std::string& path, std::size_t line, const std::string& what) {
  throw BadInput<std::runtime_error>(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<double> numbers(const std::string& s, char sep) {
  std::vector<double> v;
  std::string item;
  std::istringstream is(s);
  while (std::getline(is, item, sep)) {
    if (item.empty()) continue;
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') return {};
    v.push_back(d);
  }
  return v;
}

}  // namespace

ContactCensus census_of_contacts(const std::string& path, const CensusGeometry& g, double from_s, double dt_s,
                                 int mesh_index, double t0_s) {
  if (!(g.rim_radius_m > g.shaft_radius_m && g.shaft_radius_m >= 0 && g.trough_radius_m > 0))
    throw BadInput<std::invalid_argument>(path + ": contact census: the screw's radii and the trough radius are not valid");
  std::ifstream in(path);
  if (!in) throw IoFailure(path + ": cannot open");
  const Classifier cls(g);
  Sums flight, rim, shaft, all, pinched;
  ContactCensus out;
  bool first = true, in_window = false;
  auto open_sample = [&](double t) {
    for (Sums* s : {&flight, &rim, &shaft, &all, &pinched}) s->end_sample();
    in_window = t >= from_s - 1e-12;
    if (!in_window) return;
    if (out.samples == 0) out.from_s = t;
    out.to_s = t;
    ++out.samples;
  };
  std::string line;
  std::size_t ln = 0;
  if (!std::getline(in, line)) bad(path, 1, "empty");
  ++ln;
  if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
    // LIGGGHTS dump local: blocks of TIMESTEP, NUMBER OF ENTRIES, BOX BOUNDS (3 lines), ENTRIES.
    if (!(dt_s > 0)) throw BadInput<std::invalid_argument>(path + ": a LIGGGHTS dump needs the timestep (dt_s)");
    do {
      if (line.rfind("ITEM: TIMESTEP", 0) != 0) bad(path, ln, "expected 'ITEM: TIMESTEP'");
      std::getline(in, line), ++ln;
      const double step = std::strtod(line.c_str(), nullptr);
      std::getline(in, line), ++ln;
      std::getline(in, line), ++ln;
      const long entries = std::strtol(line.c_str(), nullptr, 10);
      if (entries < 0) bad(path, ln, "a negative number of entries");
      for (int k = 0; k < 4; ++k) std::getline(in, line), ++ln;  // box bounds
      std::getline(in, line), ++ln;
      if (line.rfind("ITEM: ENTRIES", 0) != 0) bad(path, ln, "expected 'ITEM: ENTRIES'");
      open_sample(t0_s + step * dt_s);
      for (long e = 0; e < entries; ++e) {
        if (!std::getline(in, line)) bad(path, ln, "ends inside a block of entries");
        ++ln;
        const std::vector<double> v = numbers(line, ' ');
        if (v.size() != 12) bad(path, ln, "expected 12 numbers (pos id force), found " + std::to_string(v.size()));
        if (!in_window || static_cast<int>(v[6]) != mesh_index) continue;
        cls.add({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[9], v[10], v[11]}, 0.0, static_cast<long>(v[8])}, flight, rim, shaft, all, pinched);
      }
    } while (std::getline(in, line) && ++ln);
  } else {
    do {
      if (line.empty()) continue;
      if (line[0] == '#') {
        if (line.rfind("# sample ", 0) == 0) open_sample(std::strtod(line.c_str() + 9, nullptr));
        continue;
      }
      if (first) {
        first = false;
        if (line.rfind("t_s,particle,radius_m,", 0) != 0) bad(path, ln, "not a contact file (header t_s,particle,radius_m,...)");
        continue;
      }
      const std::vector<double> v = numbers(line, ',');
      if (v.size() != 12) bad(path, ln, "expected 12 numbers, found " + std::to_string(v.size()));
      if (!in_window) continue;
      cls.add({{v[3], v[4], v[5]}, {v[6], v[7], v[8]}, {v[9], v[10], v[11]}, v[2], static_cast<long>(v[1])}, flight, rim, shaft, all, pinched);
    } while (std::getline(in, line) && ++ln);
  }
  for (Sums* s : {&flight, &rim, &shaft, &all, &pinched}) s->end_sample();
  if (out.samples == 0)
    throw BadInput<std::runtime_error>(path + ": no sample at t >= " + std::to_string(from_s) + " s");
  out.flight = flight.mean(out.samples);
  out.rim = rim.mean(out.samples);
  out.shaft = shaft.mean(out.samples);
  out.all = all.mean(out.samples);
  out.pinched = pinched.mean(out.samples);
  return out;
}

}  // namespace auger::dem
