#include "auger/dem/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/checkpoint.hpp"
#include "auger/dem/contact/hertz_mindlin.hpp"
#include "system_regions.hpp"

namespace auger::dem {

namespace {

constexpr int kWallSlots = 4;   // wall contacts with history per particle
constexpr int kMaxWallContacts = 16;

enum class WallKind : std::uint8_t { kPlane, kCylinder, kMesh };

struct MeshState {
  RotatingMesh def;
  MeshBins bins;
  Rot3 rot;          // mesh frame -> world, current
  double angle = 0.0;
  // Per particle: triangle | (shift + 1) << 30, and its distance at the last build (m).
  std::vector<std::vector<std::pair<std::uint32_t, float>>> cand;
  std::vector<Vec3> build_pos;                   // mesh-frame position at the last candidate build
};

struct WallDef {
  WallKind kind;
  std::size_t index;  // into planes / cylinders / meshes
  std::string name;
  MaterialIndex material;
  bool enabled = true;
};

struct WallSlot {
  std::uint32_t key = 0;  // wall index + 1; 0: empty
  Vec3 n;
  Vec3 shear;
};

struct WallContact {
  std::uint32_t wall;
  double overlap;
  Vec3 n;        // from the wall toward the particle, world frame
  Vec3 v_wall;   // wall velocity at the contact point
  Vec3 w_wall;   // wall angular velocity
  Vec3 lever;    // contact point minus the wall axis point (for torque)
  Vec3 axis;     // wall axis (moving walls)
};

struct Hit {
  double d;
  Vec3 q, n;
  std::uint32_t tri;
  Feature f;
};

struct ThreadAcc {
  std::vector<Vec3> f, t;
  std::vector<WallLoad> loads;
  double dissipated = 0.0, elastic = 0.0;
  std::size_t contacts = 0;
  double max_overlap_ratio = 0.0;
  std::int64_t max_overlap_wall = -1;  ///< the wall of the deepest overlap; -1: a pair
};

inline double wrap_delta(double d, double L, double half) {
  if (d > half) return d - L;
  if (d < -half) return d + L;
  return d;
}

// Minimum image along the periodic axis pa (-1: none).
inline void wrap_axis(Vec3& d, int pa, double L, double half) {
  switch (pa) {
    case 0: d.x = wrap_delta(d.x, L, half); break;
    case 1: d.y = wrap_delta(d.y, L, half); break;
    case 2: d.z = wrap_delta(d.z, L, half); break;
    default: break;
  }
}

}  // namespace

struct System::Impl {
  std::vector<PlaneWall> planes;
  std::vector<CylinderWall> cylinders;
  std::vector<std::unique_ptr<MeshState>> meshes;
  std::vector<WallDef> walls;
  std::vector<WallLoad> loads;
  std::vector<PairCoefficients> pair;  // nmat x nmat
  std::size_t nmat = 0;
  bool any_epsd = false;      // some pair that can meet rolls with EPSD: keep rolling histories
  bool any_cohesion = false;  // some pair that can meet is cohesive
  std::vector<double> cylinder_start;  // per cylinder: axial start of its active part, m

  // Neighbour list (half, CSR) with tangential history.
  std::vector<std::uint32_t> offset;
  std::vector<ParticleIndex> nbr;
  std::vector<Vec3> shear;
  std::vector<Vec3> roll;  // EPSD rolling spring per list entry (empty without EPSD)
  std::vector<Vec3> x0;  // positions at the last rebuild
  double skin = 0.0;
  double r_max = 0.0;

  std::vector<WallSlot> slots;  // kWallSlots per particle
  std::vector<Vec3> wall_roll;  // EPSD rolling spring per wall slot (empty without EPSD)
  std::vector<ThreadAcc> acc;
  int nthreads = 1;

  // scratch for rebuilds
  std::vector<std::uint32_t> cell_of, cell_start, order;
};

System::System(MaterialTable materials, SystemConfig config)
    : materials_(std::move(materials)), cfg_(config), impl_(std::make_unique<Impl>()),
      regions_(std::make_unique<Regions>()) {
  const Periodic& pb = cfg_.periodic;
  if (pb.axis >= 3 || pb.axis < -1) throw std::invalid_argument("periodic axis must be 0, 1, 2 or -1");
  if (pb.axis >= 0 && !(pb.hi_m > pb.lo_m)) throw std::invalid_argument("periodic range must have hi > lo");
  if (cfg_.dt_s < 0.0) throw std::invalid_argument("dt must be >= 0");
}

System::~System() = default;

std::uint32_t System::add_particle(const Vec3& x, const Vec3& v, double radius_m, MaterialIndex material,
                                   const Vec3& w) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("particle radius must be > 0");
  if (initialized_ && radius_m > impl_->r_max)
    throw std::invalid_argument("particle radius " + std::to_string(radius_m) + " m is above the " +
                                std::to_string(impl_->r_max) +
                                " m the lists were built for (set SystemConfig::max_radius_m)");
  const Material& m = materials_.material(material);
  const double mass = m.density_kg_m3 * (4.0 / 3.0) * 3.14159265358979323846 * radius_m * radius_m * radius_m;
  const std::uint32_t id = next_id_++;
  const std::size_t old_n = p_.size();
  p_.x.push_back(x);
  p_.v.push_back(v);
  p_.w.push_back(w);
  p_.f.push_back({});
  p_.t.push_back({});
  p_.radius.push_back(radius_m);
  p_.mass.push_back(mass);
  p_.inv_inertia.push_back(1.0 / (0.4 * mass * radius_m * radius_m));
  p_.material.push_back(material);
  p_.id.push_back(id);
  regions_->ledger.added_kg += mass;
  ++regions_->ledger.added;
  if (initialized_) {
    // No contacts yet: the first half kick sees gravity; the lists are rebuilt before the drift.
    p_.f.back() = mass * cfg_.gravity_m_s2;
    grow_engine_state(old_n);
    pending_rebuild_ = true;
  }
  return id;
}

std::size_t System::add_plane(PlaneWall wall) {
  if (initialized_) throw std::logic_error("add_plane after the first step");
  const double l = norm(wall.normal);
  if (!(l > 0.0)) throw std::invalid_argument("plane '" + wall.name + "': normal is zero");
  wall.normal *= 1.0 / l;
  impl_->walls.push_back({WallKind::kPlane, impl_->planes.size(), wall.name, wall.material});
  impl_->planes.push_back(wall);
  return impl_->walls.size() - 1;
}

std::size_t System::add_cylinder(CylinderWall wall) {
  if (initialized_) throw std::logic_error("add_cylinder after the first step");
  const double l = norm(wall.axis);
  if (!(l > 0.0)) throw std::invalid_argument("cylinder '" + wall.name + "': axis is zero");
  if (!(wall.radius_m > 0.0)) throw std::invalid_argument("cylinder '" + wall.name + "': radius must be > 0");
  wall.axis *= 1.0 / l;
  impl_->walls.push_back({WallKind::kCylinder, impl_->cylinders.size(), wall.name, wall.material});
  impl_->cylinders.push_back(wall);
  impl_->cylinder_start.push_back(-std::numeric_limits<double>::infinity());
  return impl_->walls.size() - 1;
}

std::size_t System::add_mesh(RotatingMesh mesh) {
  if (initialized_) throw std::logic_error("add_mesh after the first step");
  const double l = norm(mesh.axis_dir);
  if (!(l > 0.0)) throw std::invalid_argument("mesh '" + mesh.name + "': axis is zero");
  if (mesh.mesh.triangle_count() == 0) throw std::invalid_argument("mesh '" + mesh.name + "': no triangles");
  mesh.axis_dir *= 1.0 / l;
  if (mesh.mesh.topology.size() != mesh.mesh.vertices.size()) {
    Vec3 lo, hi;
    mesh.mesh.bounds(lo, hi);
    mesh.mesh.weld(1e-9 * std::max(1e-3, norm(hi - lo)));
  }
  auto st = std::make_unique<MeshState>();
  st->def = std::move(mesh);
  impl_->walls.push_back({WallKind::kMesh, impl_->meshes.size(), st->def.name, st->def.material});
  impl_->meshes.push_back(std::move(st));
  return impl_->walls.size() - 1;
}

void System::set_mesh_omega(std::size_t wall, double omega_rad_s) {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw std::invalid_argument("wall '" + w.name + "' is not a mesh");
  impl_->meshes[w.index]->def.omega_rad_s = omega_rad_s;
}

void System::set_wall_enabled(std::size_t wall, bool enabled) { impl_->walls.at(wall).enabled = enabled; }

bool System::wall_enabled(std::size_t wall) const { return impl_->walls.at(wall).enabled; }

void System::set_cylinder_start(std::size_t wall, double axial_m) {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kCylinder) throw std::invalid_argument("wall '" + w.name + "' is not a cylinder");
  impl_->cylinder_start[w.index] = axial_m;
}

std::size_t System::wall_count() const { return impl_->walls.size(); }
const WallLoad& System::wall_load(std::size_t wall) const { return impl_->loads.at(wall); }
const std::string& System::wall_name(std::size_t wall) const { return impl_->walls.at(wall).name; }

const RotatingMesh& System::mesh(std::size_t wall) const {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw std::invalid_argument("wall '" + w.name + "' is not a mesh");
  return impl_->meshes[w.index]->def;
}

double System::mesh_angle_rad(std::size_t wall) const {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw std::invalid_argument("wall '" + w.name + "' is not a mesh");
  return impl_->meshes[w.index]->angle;
}

System::WallView System::wall_view(std::size_t wall) const {
  const WallDef& w = impl_->walls.at(wall);
  WallView v;
  v.enabled = w.enabled;
  switch (w.kind) {
    case WallKind::kPlane: v.plane = &impl_->planes[w.index]; break;
    case WallKind::kCylinder:
      v.cylinder = &impl_->cylinders[w.index];
      v.cylinder_start_m = impl_->cylinder_start[w.index];
      break;
    case WallKind::kMesh: v.mesh = &impl_->meshes[w.index]->def; break;
  }
  return v;
}

int System::threads() const { return impl_->nthreads; }

double System::rayleigh_time_s() const {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p_.size(); ++i)
    t = std::min(t, rayleigh_time(p_.radius[i], materials_.material(p_.material[i])));
  return t;
}

void System::initialize() {
  if (initialized_) return;
  setup();
  rebuild();
  compute_forces();
}

void System::setup() {
  Impl& m = *impl_;
  const auto& inlets = regions_->inlets;
  if (p_.size() == 0 && inlets.empty()) throw std::runtime_error("no particles");
#ifdef _OPENMP
  m.nthreads = cfg_.threads > 0 ? cfg_.threads : omp_get_max_threads();
  // Small systems run faster on one thread than through the barriers; an explicit count holds.
  if (cfg_.threads <= 0) m.nthreads = std::max(1, std::min(m.nthreads, static_cast<int>(p_.size() / 2000)));
#else
  m.nthreads = 1;
#endif
  // Pair coefficients, checked for every pair that can meet.
  m.nmat = materials_.size();
  m.pair.assign(m.nmat * m.nmat, PairCoefficients{});
  std::vector<char> used(m.nmat, 0);
  for (auto mat : p_.material) used[mat] = 1;
  for (const auto& in : inlets) used.at(in.def.spec.material) = 1;
  for (std::size_t a = 0; a < m.nmat; ++a)
    for (std::size_t b = 0; b < m.nmat; ++b) {
      const bool needed = (used[a] && used[b]) ||
                          (used[a] && std::any_of(m.walls.begin(), m.walls.end(),
                                                  [&](const WallDef& w) { return w.material == b; }));
      if (materials_.has_pair(static_cast<MaterialIndex>(a), static_cast<MaterialIndex>(b))) {
        const PairCoefficients& c = materials_.pair(static_cast<MaterialIndex>(a), static_cast<MaterialIndex>(b));
        m.pair[a * m.nmat + b] = c;
        if (needed) {
          m.any_epsd |= c.rolling_model == contact::RollingModel::kEpsd;
          m.any_cohesion |= c.cohesion_model != contact::CohesionModel::kNone;
        }
      } else if (needed)
        throw std::runtime_error("material pair '" + materials_.material(static_cast<MaterialIndex>(a)).name + "' / '" +
                                 materials_.material(static_cast<MaterialIndex>(b)).name + "' is not set");
    }
  // Timestep: the smallest Rayleigh time of the particles and of what the inlets will bring.
  double tr = rayleigh_time_s();
  for (const auto& in : inlets)
    tr = std::min(tr, rayleigh_time(in.def.spec.sizes.smallest_m(), materials_.material(in.def.spec.material)));
  dt_ = cfg_.dt_s > 0.0 ? cfg_.dt_s : cfg_.rayleigh_fraction * tr;
  if (!(dt_ > 0.0)) throw std::runtime_error("timestep must be > 0");
  if (dt_ > cfg_.max_rayleigh_fraction * tr) {
    std::ostringstream os;
    os << "timestep " << dt_ << " s is " << dt_ / tr << " of the Rayleigh time " << tr
       << " s: unstable (at most " << cfg_.max_rayleigh_fraction << ")";
    throw std::runtime_error(os.str());
  }
  m.r_max = std::max(cfg_.max_radius_m, p_.size() ? *std::max_element(p_.radius.begin(), p_.radius.end()) : 0.0);
  for (const auto& in : inlets) m.r_max = std::max(m.r_max, in.def.spec.sizes.largest_m());
  m.skin = cfg_.skin_m > 0.0 ? cfg_.skin_m : 0.25 * m.r_max;
  const Periodic& pb = cfg_.periodic;
  for (auto& ms : m.meshes) {
    if (pb.axis >= 0) {
      Vec3 e;
      e.at(pb.axis) = 1.0;
      if (std::abs(dot(e, ms->def.axis_dir)) < 1.0 - 1e-12 && ms->def.omega_rad_s != 0.0)
        throw std::runtime_error("mesh '" + ms->def.name + "': a turning mesh must turn about the periodic axis");
      Vec3 lo, hi;
      ms->def.mesh.bounds(lo, hi);
      ms->def.mesh.weld(1e-9 * std::max(1e-3, norm(hi - lo)), pb.axis, pb.hi_m - pb.lo_m);
    }
    const double margin = m.r_max + m.skin;
    ms->bins = MeshBins(ms->def.mesh, margin, margin);
    ms->cand.assign(p_.size(), {});
    ms->build_pos.assign(p_.size(), Vec3{1e300, 1e300, 1e300});
  }
  m.loads.assign(m.walls.size(), WallLoad{});
  m.slots.assign(p_.size() * kWallSlots, WallSlot{});
  if (m.any_epsd) m.wall_roll.assign(p_.size() * kWallSlots, Vec3{});
  m.acc.resize(static_cast<std::size_t>(m.nthreads));
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.assign(p_.size(), {});
    m.acc[t].t.assign(p_.size(), {});
  }
  m.offset.assign(p_.size() + 1, 0);  // an empty list, so that the first build carries nothing over
  m.x0 = p_.x;
  initialized_ = true;
}

void System::rebuild() {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  const Periodic& pb = cfg_.periodic;
  const double L = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  if (n == 0) {  // every particle has left (or none came yet)
    m.offset.assign(1, 0);
    m.nbr.clear();
    m.shear.clear();
    m.x0.clear();
    ++rebuilds_;
    return;
  }
  // Wrap into the period.
  if (pb.axis >= 0)
    for (auto& x : p_.x) {
      double& q = x.at(pb.axis);
      if (q < pb.lo_m || q >= pb.hi_m) {
        q = pb.lo_m + std::fmod(q - pb.lo_m, L);
        if (q < pb.lo_m) q += L;
        if (q >= pb.hi_m) q -= L;
      }
    }
  for (const auto& x : p_.x)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw std::runtime_error("a particle position is not finite at step " + std::to_string(steps_));
  // Cell grid.
  const double cut = 2.0 * m.r_max + m.skin;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& x : p_.x)
    for (int k = 0; k < 3; ++k) { lo.at(k) = std::min(lo[k], x[k]); hi.at(k) = std::max(hi[k], x[k]); }
  int nc[3];
  double cell[3];
  double csize = cut;
  for (;;) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) {
      if (k == pb.axis) {
        // A far-flung particle coarsens the grid; the period keeps the 3 cells it needs.
        lo.at(k) = pb.lo_m;
        nc[k] = std::max(
            {1, std::min(3, static_cast<int>(std::floor(L / cut))), static_cast<int>(std::floor(L / csize))});
        cell[k] = L / nc[k];
      } else {
        nc[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / csize)) + 1);
        cell[k] = csize;
      }
      total *= nc[k];
    }
    if (total <= 4.0 * static_cast<double>(n) + 64.0) break;
    csize *= 1.26;
  }
  if (pb.axis >= 0 && nc[pb.axis] < 3)
    throw std::runtime_error("the periodic length must be at least 3 x (2 r_max + skin) = " + std::to_string(3 * cut) + " m");
  const std::size_t ncell = std::size_t(nc[0]) * nc[1] * nc[2];
  auto cidx = [&](const Vec3& x, int k) {
    int c = static_cast<int>((x[k] - lo[k]) / cell[k]);
    return std::min(std::max(c, 0), nc[k] - 1);
  };
  // Sort particles by cell (counting sort, stable: deterministic) for locality.
  m.cell_of.resize(n);
  m.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>((std::size_t(cidx(p_.x[i], 0)) * nc[1] + cidx(p_.x[i], 1)) * nc[2] +
                                              cidx(p_.x[i], 2));
    m.cell_of[i] = c;
    ++m.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) m.cell_start[c + 1] += m.cell_start[c];
  m.order.resize(n);  // order[new] = old
  {
    std::vector<std::uint32_t> fill(m.cell_start.begin(), m.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m.order[fill[m.cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> inv(n);  // inv[old] = new
  for (std::size_t k = 0; k < n; ++k) inv[m.order[k]] = static_cast<std::uint32_t>(k);
  auto permute = [&](auto& v) {
    using V = std::decay_t<decltype(v)>;
    V out(v.size());
    for (std::size_t k = 0; k < n; ++k) out[k] = std::move(v[m.order[k]]);
    v.swap(out);
  };
  permute(p_.x); permute(p_.v); permute(p_.w); permute(p_.f); permute(p_.t);
  permute(p_.radius); permute(p_.mass); permute(p_.inv_inertia); permute(p_.material); permute(p_.id);
  {
    std::vector<std::uint32_t> cells(n);
    for (std::size_t k = 0; k < n; ++k) cells[k] = m.cell_of[m.order[k]];
    m.cell_of.swap(cells);
  }
  {
    std::vector<WallSlot> s(m.slots.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int q = 0; q < kWallSlots; ++q) s[k * kWallSlots + q] = m.slots[m.order[k] * kWallSlots + q];
    m.slots.swap(s);
  }
  if (!m.wall_roll.empty()) {
    std::vector<Vec3> s(m.wall_roll.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int q = 0; q < kWallSlots; ++q) s[k * kWallSlots + q] = m.wall_roll[m.order[k] * kWallSlots + q];
    m.wall_roll.swap(s);
  }
  for (auto& ms : m.meshes) { permute(ms->cand); permute(ms->build_pos); }

  // New half neighbour list: j > i within cut.
  std::vector<std::uint32_t> noff(n + 1, 0);
  const double cut2 = cut * cut;
  const double half = 0.5 * L;
  const int pa = pb.axis;
  auto for_neighbours = [&](std::size_t i, auto&& fn) {
    const Vec3 xi = p_.x[i];
    const int ci[3] = {cidx(xi, 0), cidx(xi, 1), cidx(xi, 2)};
    int range[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    int cnt[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      cnt[k] = 0;
      for (int d = -1; d <= 1; ++d) {
        int c = ci[k] + d;
        if (k == pa) c = (c + nc[k]) % nc[k];
        else if (c < 0 || c >= nc[k]) continue;
        bool dup = false;
        for (int q = 0; q < cnt[k]; ++q) dup |= range[k][q] == c;
        if (!dup) range[k][cnt[k]++] = c;
      }
    }
    for (int a = 0; a < cnt[0]; ++a)
      for (int b = 0; b < cnt[1]; ++b)
        for (int c = 0; c < cnt[2]; ++c) {
          const std::size_t cellid = (std::size_t(range[0][a]) * nc[1] + range[1][b]) * nc[2] + range[2][c];
          for (std::uint32_t j = m.cell_start[cellid]; j < m.cell_start[cellid + 1]; ++j) {
            if (j <= i) continue;
            Vec3 d = p_.x[j] - xi;
            if (pa >= 0) d.at(pa) = wrap_delta(d[pa], L, half);
            const double rc = p_.radius[i] + p_.radius[j] + m.skin;
            if (norm2(d) < std::min(cut2, rc * rc)) fn(j);
          }
        }
  };
  const long long nn = static_cast<long long>(n);
#pragma omp parallel for schedule(static) num_threads(m.nthreads)
  for (long long ii = 0; ii < nn; ++ii) {
    std::uint32_t c = 0;
    for_neighbours(static_cast<std::size_t>(ii), [&](std::uint32_t) { ++c; });
    noff[ii + 1] = c;
  }
  for (std::size_t i = 0; i < n; ++i) noff[i + 1] += noff[i];
  std::vector<ParticleIndex> nnbr(noff[n]);
  std::vector<Vec3> nshear(noff[n]);
  std::vector<Vec3> nroll(m.any_epsd ? noff[n] : 0);
#pragma omp parallel for schedule(static) num_threads(m.nthreads)
  for (long long ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::uint32_t k = noff[i];
    for_neighbours(i, [&](std::uint32_t j) { nnbr[k++] = j; });
    std::sort(nnbr.begin() + noff[i], nnbr.begin() + noff[i + 1]);
    // Carry the tangential history over from the old list (old indices, rows sorted).
    const std::uint32_t oi = m.order[i];
    for (std::uint32_t q = noff[i]; q < noff[i + 1]; ++q) {
      const std::uint32_t oj = m.order[nnbr[q]];
      const std::uint32_t a = std::min(oi, oj), b = std::max(oi, oj);
      if (m.offset.size() != n + 1) continue;
      const auto first = m.nbr.begin() + m.offset[a], last = m.nbr.begin() + m.offset[a + 1];
      const auto it = std::lower_bound(first, last, b);
      if (it != last && *it == b) {
        const auto old = static_cast<std::size_t>(it - m.nbr.begin());
        const Vec3 s = m.shear[old];
        nshear[q] = oi < oj ? s : -s;
        if (!nroll.empty() && !m.roll.empty()) nroll[q] = oi < oj ? m.roll[old] : -m.roll[old];
      }
    }
  }
  m.offset.swap(noff);
  m.nbr.swap(nnbr);
  m.shear.swap(nshear);
  m.roll.swap(nroll);
  m.x0 = p_.x;
  ++rebuilds_;
}

void System::compute_forces() {
  const Impl& m = *impl_;
  // Energy bookkeeping is a compile-time choice too: without it the contact laws' energy terms
  // (a square root in a sliding contact among them) are dropped as unused.
  const bool e = cfg_.track_energy;
  if (m.any_epsd) {
    if (m.any_cohesion) e ? compute_forces_with<true, true, true>() : compute_forces_with<true, true, false>();
    else e ? compute_forces_with<true, false, true>() : compute_forces_with<true, false, false>();
  } else {
    if (m.any_cohesion) e ? compute_forces_with<false, true, true>() : compute_forces_with<false, true, false>();
    else e ? compute_forces_with<false, false, true>() : compute_forces_with<false, false, false>();
  }
}

template <bool kEpsd, bool kCohesion, bool kEnergy>
void System::compute_forces_with() {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  const long long nn = static_cast<long long>(n);
  const Periodic& pb = cfg_.periodic;
  const int pa = pb.axis;
  const double L = pa >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  const double half = 0.5 * L;
  const double dt = dt_;
  const std::size_t nwalls = m.walls.size();
  const std::size_t nmat = m.nmat;
  const Vec3 g = cfg_.gravity_m_s2;
  for (auto& ms : m.meshes) ms->rot = Rot3::about(ms->def.axis_dir, ms->angle);

#pragma omp parallel num_threads(m.nthreads)
  {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    ThreadAcc& acc = m.acc[static_cast<std::size_t>(tid)];
    acc.loads.assign(nwalls, WallLoad{});
    acc.dissipated = acc.elastic = 0.0;
    acc.contacts = 0;
    acc.max_overlap_ratio = 0.0;
    acc.max_overlap_wall = -1;
    // The other threads' buffers are zero here: the sum below clears what it reads, spread over
    // the threads like the rest of the loop instead of a whole-array fill by each helper.
    Vec3* F = tid == 0 ? p_.f.data() : acc.f.data();
    Vec3* T = tid == 0 ? p_.t.data() : acc.t.data();
#pragma omp for schedule(static)
    for (long long ii = 0; ii < nn; ++ii) {
      p_.f[ii] = p_.mass[ii] * g;
      p_.t[ii] = Vec3{};
    }
    // Particle pairs: thread 0 writes the particle arrays, the others their own buffers.
#pragma omp for schedule(static)
    for (long long ii = 0; ii < nn; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Vec3 xi = p_.x[i], vi = p_.v[i], wi = p_.w[i];
      const double Ri = p_.radius[i], mi = p_.mass[i];
      const PairCoefficients* prow = &m.pair[p_.material[i] * nmat];
      Vec3 fi{}, ti{};
      for (std::uint32_t k = m.offset[i]; k < m.offset[i + 1]; ++k) {
        const std::uint32_t j = m.nbr[k];
        Vec3 d = p_.x[j] - xi;
        wrap_axis(d, pa, L, half);
        const double Rj = p_.radius[j];
        const double sum = Ri + Rj;
        const double r2 = norm2(d);
        if (r2 >= sum * sum) {
          m.shear[k] = Vec3{};
          if constexpr (kEpsd) m.roll[k] = Vec3{};
          continue;
        }
        const double r = std::sqrt(r2);
        contact::ContactState s;
        s.n = d * (1.0 / r);
        s.overlap = sum - r;
        const double ci = Ri - 0.5 * s.overlap, cj = Rj - 0.5 * s.overlap;
        const Vec3 wj = p_.w[j];
        s.v_rel = vi - p_.v[j] + cross(ci * wi + cj * wj, s.n);
        s.w_rel = wi - wj;
        s.R_star = Ri * Rj / sum;
        const double mj = p_.mass[j];
        s.m_star = mi * mj / (mi + mj);
        s.dt = dt;
        Vec3 no_roll;
        Vec3& roll = kEpsd ? m.roll[k] : no_roll;
        if constexpr (kEpsd) {
          const double Ii = 1.4 * mi * Ri * Ri, Ij = 1.4 * mj * Rj * Rj;  // I + m R^2 of a sphere
          s.I_star = Ii * Ij / (Ii + Ij);
        }
        const contact::ContactResult res =
            contact::evaluate<kEpsd, kCohesion>(s, prow[p_.material[j]], m.shear[k], roll);
        fi += res.force;
        F[j] -= res.force;
        ti += cross(ci * s.n, res.tangential) + res.rolling_torque;
        T[j] += cross(cj * s.n, res.tangential) - res.rolling_torque;
        ++acc.contacts;
        // Divide only for a new maximum: a division per contact is slow, and only the largest counts.
        if (s.overlap > acc.max_overlap_ratio * s.R_star) {
          acc.max_overlap_ratio = s.overlap / s.R_star;
          acc.max_overlap_wall = -1;
        }
        if constexpr (kEnergy) {
          acc.dissipated += res.dissipated_J;
          acc.elastic += res.elastic_J;
        }
      }
      F[i] += fi;
      T[i] += ti;
    }
    // Sum the buffers in thread order (deterministic), then the walls, particle by particle.
    WallContact wc[kMaxWallContacts];
    Hit hits[kMaxWallContacts];
#pragma omp for schedule(static)
    for (long long ii = 0; ii < nn; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      for (std::size_t t = 1; t < m.acc.size(); ++t) {
        p_.f[i] += m.acc[t].f[i];
        p_.t[i] += m.acc[t].t[i];
        m.acc[t].f[i] = Vec3{};
        m.acc[t].t[i] = Vec3{};
      }
      if (nwalls == 0) continue;
      const Vec3 xi = p_.x[i];
      const double Ri = p_.radius[i];
      int nwc = 0;
      auto push = [&](const WallContact& c) {
        if (nwc < kMaxWallContacts) wc[nwc++] = c;
      };
      for (std::size_t w = 0; w < nwalls; ++w) {
        const WallDef& def = m.walls[w];
        if (!def.enabled) continue;
        if (def.kind == WallKind::kPlane) {
          const PlaneWall& pl = m.planes[def.index];
          const double dist = dot(xi - pl.point, pl.normal);
          if (dist < Ri && dist > -Ri)
            push({static_cast<std::uint32_t>(w), Ri - dist, pl.normal, {}, {}, {}, {}});
        } else if (def.kind == WallKind::kCylinder) {
          const CylinderWall& cy = m.cylinders[def.index];
          Vec3 r = xi - cy.point;
          const double along = dot(r, cy.axis);
          if (along < m.cylinder_start[def.index]) continue;
          r -= along * cy.axis;
          const double rl = norm(r);
          if (!(rl > 0.0)) continue;
          const double ov = cy.inside ? rl + Ri - cy.radius_m : cy.radius_m + Ri - rl;
          if (ov > 0.0) push({static_cast<std::uint32_t>(w), ov, r * ((cy.inside ? -1.0 : 1.0) / rl), {}, {}, {}, {}});
        } else {
          MeshState& ms = *m.meshes[def.index];
          const RotatingMesh& rm = ms.def;
          const Vec3 pm = ms.rot.apply_inverse(xi - rm.axis_point) + rm.axis_point;
          auto& cand = ms.cand[i];
          if (norm2(pm - ms.build_pos[i]) > 0.25 * m.skin * m.skin) {
            cand.clear();
            const int smin = pa >= 0 ? -1 : 0, smax = pa >= 0 ? 1 : 0;
            for (int sh = smin; sh <= smax; ++sh) {
              Vec3 q = pm;
              if (pa >= 0) q.at(pa) -= sh * L;
              const TriangleIndex *b, *e;
              ms.bins.query(q, b, e);
              const double lim = Ri + m.skin;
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
          // Exact contacts, nearest first, then drop those that repeat a touch already counted.
          int nh = 0;
          // A triangle is at least its build distance minus the particle's move since away.
          const double moved = std::sqrt(norm2(pm - ms.build_pos[i])) + 1e-6 * Ri;  // float rounding
          for (const auto& cd : cand) {
            if (static_cast<double>(cd.second) - moved >= Ri) continue;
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
            if (d2 >= Ri * Ri || d2 <= 0.0) continue;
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
          int accepted[kMaxWallContacts];
          int na = 0;
          const std::vector<std::uint32_t>& topo = rm.mesh.topology;
          for (int h = 0; h < nh; ++h) {
            const Hit& ht = hits[h];
            const std::uint32_t* tv = &rm.mesh.triangles[3 * ht.tri];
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
              // The same point, or a point on or behind an accepted contact's tangent plane
              // (a neighbour of the same smooth or convex surface), is the same touch.
              if (dot(ht.q - o.q, o.n) <= 1e-9 * Ri) keep = false;
              if (nfv > 0) {
                const std::uint32_t* ov = &rm.mesh.triangles[3 * o.tri];
                int shared = 0;
                for (int q = 0; q < nfv; ++q)
                  shared += (topo[ov[0]] == fv[q]) + (topo[ov[1]] == fv[q]) + (topo[ov[2]] == fv[q]);
                if (shared >= nfv) keep = false;
              }
            }
            if (!keep) continue;
            accepted[na++] = h;
            const Vec3 nw = ms.rot.apply(ht.n);
            const Vec3 u = rm.axis_dir;
            const Vec3 cpt = xi - nw * (Ri - 0.5 * (Ri - ht.d));
            const Vec3 lever = cpt - rm.axis_point;
            push({static_cast<std::uint32_t>(w), Ri - ht.d, nw, cross(rm.omega_rad_s * u, lever), rm.omega_rad_s * u,
                  lever, u});
          }
        }
      }
      // History: match each contact to the last step's slot of the same wall and direction.
      // Most particles touch no wall and had none: leave their empty slots untouched.
      WallSlot* sl = &m.slots[i * kWallSlots];
      if (nwc == 0 && sl[0].key == 0) continue;
      WallSlot fresh[kWallSlots];
      Vec3 fresh_roll[kWallSlots];
      Vec3* wroll = kEpsd ? &m.wall_roll[i * kWallSlots] : nullptr;
      bool taken[kWallSlots] = {false, false, false, false};
      int nfresh = 0;
      const double mi = p_.mass[i];
      const PairCoefficients* prow = &m.pair[p_.material[i] * nmat];
      Vec3 fi{}, ti{};
      for (int c = 0; c < nwc; ++c) {
        const WallContact& k = wc[c];
        Vec3 shear{}, roll{};
        int best = -1;
        double best_dot = 0.5;
        for (int q = 0; q < kWallSlots; ++q)
          if (!taken[q] && sl[q].key == k.wall + 1) {
            const double dd = dot(sl[q].n, k.n);
            if (dd > best_dot) { best_dot = dd; best = q; }
          }
        if (best >= 0) {
          shear = sl[best].shear;
          if constexpr (kEpsd) roll = wroll[best];
          taken[best] = true;
        }
        contact::ContactState s;
        s.overlap = k.overlap;
        s.n = -k.n;
        const double arm = Ri - 0.5 * k.overlap;
        s.v_rel = p_.v[i] + cross(p_.w[i], s.n * arm) - k.v_wall;
        s.w_rel = p_.w[i] - k.w_wall;
        s.R_star = Ri;
        s.m_star = mi;
        s.dt = dt;
        if constexpr (kEpsd) s.I_star = 1.4 * mi * Ri * Ri;
        const contact::ContactResult res =
            contact::evaluate<kEpsd, kCohesion>(s, prow[m.walls[k.wall].material], shear, roll);
        fi += res.force;
        ti += cross(s.n * arm, res.tangential) + res.rolling_torque;
        WallLoad& ld = acc.loads[k.wall];
        ld.force_N -= res.force;
        ld.axial_torque_N_m += dot(k.axis, cross(k.lever, -res.force)) - dot(k.axis, res.rolling_torque);
        ld.rolling_torque_N_m -= dot(k.axis, res.rolling_torque);
        ld.power_W += dot(res.force, k.v_wall) + dot(res.rolling_torque, k.w_wall);
        ++ld.contacts;
        ++acc.contacts;
        if (k.overlap > acc.max_overlap_ratio * Ri) {
          acc.max_overlap_ratio = k.overlap / Ri;
          acc.max_overlap_wall = static_cast<std::int64_t>(k.wall);
        }
        if constexpr (kEnergy) {
          acc.dissipated += res.dissipated_J;
          acc.elastic += res.elastic_J;
        }
        if (nfresh < kWallSlots) {
          if constexpr (kEpsd) fresh_roll[nfresh] = roll;
          fresh[nfresh++] = WallSlot{k.wall + 1, k.n, shear};
        }
      }
      for (int q = 0; q < kWallSlots; ++q) sl[q] = q < nfresh ? fresh[q] : WallSlot{};
      if constexpr (kEpsd)
        for (int q = 0; q < kWallSlots; ++q) wroll[q] = q < nfresh ? fresh_roll[q] : Vec3{};
      p_.f[i] += fi;
      p_.t[i] += ti;
    }
  }
  // Reduce the per-thread sums in thread order.
  contacts_ = 0;
  double maxov = 0.0, diss = 0.0, el = 0.0;
  std::int64_t maxov_wall = -1;
  for (std::size_t w = 0; w < nwalls; ++w) {
    const double work = m.loads[w].work_J;
    m.loads[w] = WallLoad{};
    m.loads[w].work_J = work;
  }
  for (auto& a : m.acc) {
    contacts_ += a.contacts;
    if (a.max_overlap_ratio > maxov) {
      maxov = a.max_overlap_ratio;
      maxov_wall = a.max_overlap_wall;
    }
    diss += a.dissipated;
    el += a.elastic;
    for (std::size_t w = 0; w < nwalls; ++w) {
      WallLoad& ld = m.loads[w];
      ld.force_N += a.loads[w].force_N;
      ld.axial_torque_N_m += a.loads[w].axial_torque_N_m;
      ld.rolling_torque_N_m += a.loads[w].rolling_torque_N_m;
      ld.power_W += a.loads[w].power_W;
      ld.contacts += a.loads[w].contacts;
    }
  }
  if (kEnergy) {
    ledger_.dissipated_J += diss;
    ledger_.elastic_J = el;
  }
  if (maxov > cfg_.max_overlap_fraction) {
    std::ostringstream os;
    os << "unstable at step " << steps_ << " (t = " << time_ << " s): an overlap "
       << (maxov_wall < 0 ? std::string("between two spheres")
                          : "of a sphere on wall '" + wall_name(static_cast<std::size_t>(maxov_wall)) + "'")
       << " reached " << maxov << " of the effective radius (limit " << cfg_.max_overlap_fraction
       << "): the timestep is too long for the impacts, or spheres are squeezed in a jam (raise the limit "
          "only for the latter)";
    throw std::runtime_error(os.str());
  }
}

void System::step(std::uint64_t nsteps) {
  if (!initialized_) initialize();
  Impl& m = *impl_;
  const double dt = dt_;
  const double trigger2 = 0.25 * m.skin * m.skin;
  for (std::uint64_t s = 0; s < nsteps; ++s) {
    if (pending_rebuild_) {
      rebuild();
      pending_rebuild_ = false;
    }
    const long long nn = static_cast<long long>(p_.size());
    if (regions_active_) regions_before_drift();
    double maxd2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(m.nthreads) reduction(max : maxd2)
    for (long long i = 0; i < nn; ++i) {
      const double hm = 0.5 * dt / p_.mass[i];
      p_.v[i] += p_.f[i] * hm;
      p_.w[i] += p_.t[i] * (0.5 * dt * p_.inv_inertia[i]);
      p_.x[i] += p_.v[i] * dt;
      maxd2 = std::max(maxd2, norm2(p_.x[i] - m.x0[i]));
    }
    if (regions_active_) regions_after_drift();
    for (auto& ms : m.meshes) ms->angle += ms->def.omega_rad_s * dt;
    time_ += dt;
    ++steps_;
    if (maxd2 > trigger2) rebuild();
    compute_forces();
#pragma omp parallel for schedule(static) num_threads(m.nthreads)
    for (long long i = 0; i < nn; ++i) {
      p_.v[i] += p_.f[i] * (0.5 * dt / p_.mass[i]);
      p_.w[i] += p_.t[i] * (0.5 * dt * p_.inv_inertia[i]);
    }
    for (auto& ld : m.loads) {
      ld.work_J += ld.power_W * dt;
      ledger_.wall_work_J += ld.power_W * dt;
    }
    if (regions_active_) regions_end_of_step();
  }
}

double System::kinetic_energy_J() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.mass[i] * norm2(p_.v[i]) + 0.5 * norm2(p_.w[i]) / p_.inv_inertia[i];
  return e;
}

double System::rms_speed_m_s() const {
  double m = 0.0;
  for (double mi : p_.mass) m += mi;
  return m > 0.0 ? std::sqrt(2.0 * kinetic_energy_J() / m) : 0.0;
}

double System::potential_energy_J() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e -= p_.mass[i] * dot(cfg_.gravity_m_s2, p_.x[i]);
  return e;
}

double System::momentum(int axis) const {
  double s = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) s += p_.mass[i] * p_.v[i][axis];
  return s;
}

double System::bytes_per_particle() const {
  const Impl& m = *impl_;
  const double n = static_cast<double>(std::max<std::size_t>(1, p_.size()));
  double b = static_cast<double>(Particles::bytes_per_particle()) * n;
  b += static_cast<double>(m.offset.capacity() * 4 + m.nbr.capacity() * 4 + m.shear.capacity() * sizeof(Vec3) +
                           m.roll.capacity() * sizeof(Vec3) + m.wall_roll.capacity() * sizeof(Vec3) +
                           m.x0.capacity() * sizeof(Vec3) + m.slots.capacity() * sizeof(WallSlot) +
                           m.cell_of.capacity() * 4 + m.order.capacity() * 4);
  for (const auto& a : m.acc) b += static_cast<double>((a.f.capacity() + a.t.capacity()) * sizeof(Vec3));
  for (const auto& ms : m.meshes) {
    b += static_cast<double>(ms->build_pos.capacity() * sizeof(Vec3) + ms->cand.capacity() * sizeof(ms->cand[0]));
    for (const auto& c : ms->cand) b += static_cast<double>(c.capacity() * sizeof(c[0]));
  }
  return b / n;
}

}  // namespace auger::dem

// ---- Particles added and removed during a run, wall probe, checkpoint of the engine state ----

namespace auger::dem {

void System::grow_engine_state(std::size_t old_n) {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  m.slots.resize(n * kWallSlots, WallSlot{});
  if (m.any_epsd) m.wall_roll.resize(n * kWallSlots, Vec3{});
  for (auto& ms : m.meshes) {
    ms->cand.resize(n);
    ms->build_pos.resize(n, Vec3{1e300, 1e300, 1e300});
  }
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.resize(n);
    m.acc[t].t.resize(n);
  }
  // The new particles get empty rows, so the next build carries the others' histories over.
  if (m.offset.empty()) m.offset.push_back(0);
  m.offset.resize(n + 1, m.offset.back());
  for (std::size_t i = old_n; i < n; ++i) m.x0.push_back(p_.x[i]);
}

void System::remove_marked(const std::vector<char>& gone) {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  constexpr std::uint32_t kGone = 0xffffffffu;
  std::vector<std::uint32_t> to(n, kGone);
  std::uint32_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!gone[i]) to[i] = k++;
  if (k == n) return;
  auto compact = [&](auto& v, std::size_t stride) {
    for (std::size_t i = 0; i < n; ++i)
      if (to[i] != kGone && to[i] != i)
        for (std::size_t q = 0; q < stride; ++q) v[to[i] * stride + q] = std::move(v[i * stride + q]);
    v.resize(std::size_t(k) * stride);
  };
  compact(p_.x, 1); compact(p_.v, 1); compact(p_.w, 1); compact(p_.f, 1); compact(p_.t, 1);
  compact(p_.radius, 1); compact(p_.mass, 1); compact(p_.inv_inertia, 1); compact(p_.material, 1); compact(p_.id, 1);
  compact(m.slots, kWallSlots);
  if (!m.wall_roll.empty()) compact(m.wall_roll, kWallSlots);
  for (auto& ms : m.meshes) { compact(ms->cand, 1); compact(ms->build_pos, 1); }
  if (m.x0.size() == n) compact(m.x0, 1);
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.resize(k);
    m.acc[t].t.resize(k);
  }
  // The neighbour list stays valid without the removed rows and entries (pairs only vanish).
  if (m.offset.size() == n + 1) {
    std::vector<std::uint32_t> off(std::size_t(k) + 1, 0);
    std::size_t w = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (to[i] == kGone) continue;
      for (std::uint32_t q = m.offset[i]; q < m.offset[i + 1]; ++q) {
        const std::uint32_t j = to[m.nbr[q]];
        if (j == kGone) continue;
        m.nbr[w] = j;
        m.shear[w] = m.shear[q];
        if (!m.roll.empty()) m.roll[w] = m.roll[q];
        ++w;
      }
      off[to[i] + 1] = static_cast<std::uint32_t>(w);
    }
    m.nbr.resize(w);
    m.shear.resize(w);
    if (!m.roll.empty()) m.roll.resize(w);
    m.offset.swap(off);
  }
}

double System::max_radius_m() const { return initialized_ ? impl_->r_max : 0.0; }

bool System::touches_wall(const Vec3& x, double r) const {
  const Impl& m = *impl_;
  for (const PlaneWall& pl : m.planes)
    if (dot(x - pl.point, pl.normal) < r) return true;
  for (const CylinderWall& cy : m.cylinders) {
    Vec3 d = x - cy.point;
    d -= dot(d, cy.axis) * cy.axis;
    const double rl = norm(d);
    if (cy.inside ? rl + r > cy.radius_m : rl - r < cy.radius_m) return true;
  }
  if (m.meshes.empty()) return false;
  // Before the first step the meshes have no bins yet: build probe bins on demand.
  std::vector<MeshBins>& probe = regions_->probe_bins;
  if (!initialized_ && (probe.size() != m.meshes.size() || regions_->probe_margin_m < r)) {
    regions_->probe_margin_m = std::max(r, 2.0 * regions_->probe_margin_m);
    probe.clear();
    for (const auto& ms : m.meshes)
      probe.emplace_back(ms->def.mesh, regions_->probe_margin_m, std::max(regions_->probe_margin_m, 1e-3));
  }
  const int pa = cfg_.periodic.axis;
  const double L = pa >= 0 ? cfg_.periodic.hi_m - cfg_.periodic.lo_m : 0.0;
  for (std::size_t k = 0; k < m.meshes.size(); ++k) {
    const MeshState& ms = *m.meshes[k];
    const MeshBins& bins = initialized_ ? ms.bins : probe[k];
    const RotatingMesh& rm = ms.def;
    const Vec3 pm = Rot3::about(rm.axis_dir, ms.angle).apply_inverse(x - rm.axis_point) + rm.axis_point;
    for (int sh = pa >= 0 ? -1 : 0; sh <= (pa >= 0 ? 1 : 0); ++sh) {
      Vec3 q = pm;
      if (pa >= 0) q.at(pa) -= sh * L;
      const TriangleIndex *b, *e;
      bins.query(q, b, e);
      for (; b != e; ++b) {
        const std::uint32_t* tv = &rm.mesh.triangles[3 * *b];
        Feature ft;
        const Vec3 cp = closest_point_on_triangle(q, rm.mesh.vertices[tv[0]], rm.mesh.vertices[tv[1]],
                                                  rm.mesh.vertices[tv[2]], ft);
        if (norm2(q - cp) < r * r) return true;
      }
    }
  }
  return false;
}

namespace {
constexpr std::uint32_t kEngineTag = 0x454e4731u;  // "ENG1"
}

void System::save_engine(ByteWriter& w) const {
  const Impl& m = *impl_;
  w.put(kEngineTag);
  // What the set-up must match.
  w.put<std::uint64_t>(materials_.size());
  w.put<std::uint64_t>(m.walls.size());
  for (const auto& wd : m.walls) {
    w.put(static_cast<std::uint8_t>(wd.kind));
    w.put_string(wd.name);
  }
  w.put(cfg_.periodic.axis);
  w.put(cfg_.periodic.lo_m);
  w.put(cfg_.periodic.hi_m);
  // Clock and counters.
  w.put(time_); w.put(dt_); w.put(steps_); w.put(rebuilds_); w.put<std::uint64_t>(contacts_);
  w.put(ledger_.dissipated_J); w.put(ledger_.elastic_J); w.put(ledger_.wall_work_J);
  w.put(next_id_);
  w.put<std::uint8_t>(pending_rebuild_ ? 1 : 0);
  w.put<std::int32_t>(m.nthreads);
  w.put(m.r_max); w.put(m.skin);
  // Particles, in their current order.
  w.put_vector(p_.x); w.put_vector(p_.v); w.put_vector(p_.w); w.put_vector(p_.f); w.put_vector(p_.t);
  w.put_vector(p_.radius); w.put_vector(p_.mass); w.put_vector(p_.inv_inertia); w.put_vector(p_.material);
  w.put_vector(p_.id);
  // Neighbour list with the pair histories, and the positions of the last build.
  w.put_vector(m.offset); w.put_vector(m.nbr); w.put_vector(m.shear); w.put_vector(m.x0);
  // Rolling springs (EPSD only; empty otherwise).
  w.put_vector(m.roll); w.put_vector(m.wall_roll);
  // Wall histories.
  w.put<std::uint64_t>(m.slots.size());
  for (const WallSlot& s : m.slots) { w.put(s.key); w.put(s.n); w.put(s.shear); }
  for (const WallLoad& ld : m.loads) {
    w.put(ld.force_N); w.put(ld.axial_torque_N_m); w.put(ld.rolling_torque_N_m); w.put(ld.power_W);
    w.put(ld.work_J); w.put<std::uint64_t>(ld.contacts);
  }
  for (const auto& ms : m.meshes) {
    w.put(ms->angle);
    w.put(ms->def.omega_rad_s);
    w.put_vector(ms->build_pos);
    w.put<std::uint64_t>(ms->cand.size());
    for (const auto& c : ms->cand) {
      w.put<std::uint64_t>(c.size());
      for (const auto& e : c) { w.put(e.first); w.put(e.second); }
    }
  }
}

void System::load_engine(ByteReader& r) {
  Impl& m = *impl_;
  if (r.get<std::uint32_t>("engine tag") != kEngineTag) r.fail("engine section tag not found");
  const auto nmat = r.get<std::uint64_t>("material count");
  if (nmat != materials_.size())
    r.fail("written with " + std::to_string(nmat) + " materials, this set-up has " + std::to_string(materials_.size()));
  const auto nw = r.get<std::uint64_t>("wall count");
  if (nw != m.walls.size())
    r.fail("written with " + std::to_string(nw) + " walls, this set-up has " + std::to_string(m.walls.size()));
  for (const auto& wd : m.walls) {
    const auto kind = r.get<std::uint8_t>("wall kind");
    const std::string name = r.get_string("wall name");
    if (kind != static_cast<std::uint8_t>(wd.kind) || name != wd.name)
      r.fail("wall '" + name + "' in the file where this set-up has '" + wd.name + "' of another kind or name");
  }
  const auto axis = r.get<int>("periodic axis");
  const auto lo = r.get<double>("periodic lo");
  const auto hi = r.get<double>("periodic hi");
  if (axis != cfg_.periodic.axis || lo != cfg_.periodic.lo_m || hi != cfg_.periodic.hi_m)
    r.fail("the periodic boundary differs from this set-up's");
  const auto time = r.get<double>("time");
  const auto dt = r.get<double>("dt");
  if (cfg_.dt_s > 0.0 && cfg_.dt_s != dt)
    r.fail("written with dt " + std::to_string(dt) + " s, this set-up asks for " + std::to_string(cfg_.dt_s) + " s");
  const auto steps = r.get<std::uint64_t>("steps");
  const auto rebuilds = r.get<std::uint64_t>("rebuilds");
  const auto contacts = r.get<std::uint64_t>("contacts");
  EnergyLedger led;
  led.dissipated_J = r.get<double>("dissipated");
  led.elastic_J = r.get<double>("elastic");
  led.wall_work_J = r.get<double>("wall work");
  const auto next_id = r.get<std::uint32_t>("next id");
  const bool pending = r.get<std::uint8_t>("pending rebuild") != 0;
  const auto nthreads = r.get<std::int32_t>("threads");
  const auto r_max = r.get<double>("r_max");
  const auto skin = r.get<double>("skin");
  r.get_vector(p_.x, "positions");
  const std::uint64_t n = p_.x.size();
  r.get_vector(p_.v, "velocities", n); r.get_vector(p_.w, "angular velocities", n);
  r.get_vector(p_.f, "forces", n); r.get_vector(p_.t, "torques", n);
  r.get_vector(p_.radius, "radii", n); r.get_vector(p_.mass, "masses", n);
  r.get_vector(p_.inv_inertia, "inverse inertias", n); r.get_vector(p_.material, "materials", n);
  r.get_vector(p_.id, "ids", n);
  for (auto mat : p_.material)
    if (mat >= materials_.size()) r.fail("particle material " + std::to_string(mat) + " is not in the table");
  for (double rad : p_.radius)
    if (!(rad > 0.0) || rad > r_max) r.fail("a particle radius is out of range");
  setup();  // pair table, bins and buffers for these particles; then the stored values win
  time_ = time;
  dt_ = dt;
  steps_ = steps;
  rebuilds_ = rebuilds;
  contacts_ = static_cast<std::size_t>(contacts);
  ledger_ = led;
  next_id_ = next_id;
  pending_rebuild_ = pending;
  if (cfg_.threads <= 0) m.nthreads = std::max(1, static_cast<int>(nthreads));
  m.acc.resize(static_cast<std::size_t>(m.nthreads));
  m.r_max = r_max;
  m.skin = skin;
  r.get_vector(m.offset, "neighbour offsets", n + 1);
  r.get_vector(m.nbr, "neighbours");
  r.get_vector(m.shear, "pair histories", m.nbr.size());
  if (m.offset.front() != 0 || m.offset.back() != m.nbr.size() || !std::is_sorted(m.offset.begin(), m.offset.end()))
    r.fail("neighbour offsets are inconsistent");
  for (auto j : m.nbr)
    if (j >= n) r.fail("a neighbour index is out of range");
  r.get_vector(m.x0, "build positions");
  if (m.x0.size() != n && !m.x0.empty()) r.fail("build positions do not match the particle count");
  r.get_vector(m.roll, "pair rolling springs");
  r.get_vector(m.wall_roll, "wall rolling springs");
  if (m.any_epsd ? (m.roll.size() != m.nbr.size() || m.wall_roll.size() != n * kWallSlots)
                 : (!m.roll.empty() || !m.wall_roll.empty()))
    r.fail("rolling springs do not match the rolling model of this set-up");
  const auto nslots = r.get<std::uint64_t>("wall slot count");
  if (nslots != n * kWallSlots) r.fail("wall history count does not match the particle count");
  m.slots.resize(static_cast<std::size_t>(nslots));
  for (WallSlot& s : m.slots) {
    s.key = r.get<std::uint32_t>("wall slot");
    s.n = r.get<Vec3>("wall slot");
    s.shear = r.get<Vec3>("wall slot");
  }
  for (WallLoad& ld : m.loads) {
    ld.force_N = r.get<Vec3>("wall load");
    ld.axial_torque_N_m = r.get<double>("wall load");
    ld.rolling_torque_N_m = r.get<double>("wall load");
    ld.power_W = r.get<double>("wall load");
    ld.work_J = r.get<double>("wall load");
    ld.contacts = static_cast<std::size_t>(r.get<std::uint64_t>("wall load"));
  }
  const double margin = m.r_max + m.skin;
  for (auto& ms : m.meshes) {
    ms->angle = r.get<double>("mesh angle");
    ms->def.omega_rad_s = r.get<double>("mesh omega");
    r.get_vector(ms->build_pos, "mesh build positions", n);
    if (r.get<std::uint64_t>("mesh candidates") != n) r.fail("mesh candidate lists do not match the particle count");
    ms->cand.assign(static_cast<std::size_t>(n), {});
    for (auto& c : ms->cand) {
      const auto nc = r.get<std::uint64_t>("mesh candidates");
      if (nc > ms->def.mesh.triangle_count() * 3) r.fail("a mesh candidate list is too long");
      c.resize(static_cast<std::size_t>(nc));
      for (auto& e : c) {
        e.first = r.get<std::uint32_t>("mesh candidate");
        e.second = r.get<float>("mesh candidate");
        if ((e.first & 0x3fffffffu) >= ms->def.mesh.triangle_count()) r.fail("a mesh candidate is out of range");
      }
    }
    if (ms->bins.margin() != margin) ms->bins = MeshBins(ms->def.mesh, margin, margin);
  }
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.assign(static_cast<std::size_t>(n), {});
    m.acc[t].t.assign(static_cast<std::size_t>(n), {});
  }
}

}  // namespace auger::dem
