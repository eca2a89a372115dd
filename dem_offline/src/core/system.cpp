// The engine's set-up and read-outs: walls and meshes, the pair table, the timestep and the
// contact-history layout (System::setup), energies and momentum. The jobs of a step live in core/.
#include "auger/dem/core/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"
#include "core/engine_state.hpp"
#include "core/facet_rule.hpp"
#include "core/system_regions.hpp"

namespace auger::dem {

using engine::kWallSlots;
using engine::WallDef;
using engine::WallKind;

System::System(MaterialTable materials, SystemConfig config)
    : materials_(std::move(materials)), cfg_(config), impl_(std::make_unique<Impl>()),
      regions_(std::make_unique<Regions>()) {
  const Periodic& pb = cfg_.periodic;
  if (pb.axis >= 3 || pb.axis < -1) throw BadInput<std::invalid_argument>("periodic axis must be 0, 1, 2 or -1");
  if (pb.axis >= 0 && !(pb.hi_m > pb.lo_m)) throw BadInput<std::invalid_argument>("periodic range must have hi > lo");
  if (cfg_.dt_s < 0.0) throw BadInput<std::invalid_argument>("dt must be >= 0");
}

System::~System() = default;

std::size_t System::add_plane(PlaneWall wall) {
  if (initialized_) throw std::logic_error("add_plane after the first step");
  const double l = norm(wall.normal);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>("plane '" + wall.name + "': normal is zero");
  wall.normal *= 1.0 / l;
  impl_->walls.push_back({WallKind::kPlane, impl_->planes.size(), wall.name, wall.material});
  impl_->planes.push_back(wall);
  return impl_->walls.size() - 1;
}

std::size_t System::add_cylinder(CylinderWall wall) {
  if (initialized_) throw std::logic_error("add_cylinder after the first step");
  const double l = norm(wall.axis);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>("cylinder '" + wall.name + "': axis is zero");
  if (!(wall.radius_m > 0.0)) throw BadInput<std::invalid_argument>("cylinder '" + wall.name + "': radius must be > 0");
  wall.axis *= 1.0 / l;
  impl_->walls.push_back({WallKind::kCylinder, impl_->cylinders.size(), wall.name, wall.material});
  impl_->cylinders.push_back(wall);
  impl_->cylinder_start.push_back(-std::numeric_limits<double>::infinity());
  return impl_->walls.size() - 1;
}

std::size_t System::add_mesh(RotatingMesh mesh) {
  if (initialized_) throw std::logic_error("add_mesh after the first step");
  const double l = norm(mesh.axis_dir);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>("mesh '" + mesh.name + "': axis is zero");
  if (mesh.mesh.triangle_count() == 0) throw BadInput<std::invalid_argument>("mesh '" + mesh.name + "': no triangles");
  mesh.axis_dir *= 1.0 / l;
  if (mesh.mesh.topology.size() != mesh.mesh.vertices.size()) {
    Vec3 lo, hi;
    mesh.mesh.bounds(lo, hi);
    mesh.mesh.weld(1e-9 * std::max(1e-3, norm(hi - lo)));
  }
  auto st = std::make_unique<engine::MeshState>();
  st->def = std::move(mesh);
  impl_->walls.push_back({WallKind::kMesh, impl_->meshes.size(), st->def.name, st->def.material});
  impl_->meshes.push_back(std::move(st));
  return impl_->walls.size() - 1;
}

void System::set_mesh_omega(std::size_t wall, double omega_rad_s) {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw BadInput<std::invalid_argument>("wall '" + w.name + "' is not a mesh");
  impl_->meshes[w.index]->def.omega_rad_s = omega_rad_s;
}

void System::set_wall_enabled(std::size_t wall, bool enabled) { impl_->walls.at(wall).enabled = enabled; }

bool System::wall_enabled(std::size_t wall) const { return impl_->walls.at(wall).enabled; }

void System::set_cylinder_start(std::size_t wall, double axial_m) {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kCylinder) throw BadInput<std::invalid_argument>("wall '" + w.name + "' is not a cylinder");
  impl_->cylinder_start[w.index] = axial_m;
}

std::size_t System::wall_count() const { return impl_->walls.size(); }
const WallLoad& System::wall_load(std::size_t wall) const { return impl_->loads.at(wall); }
void System::record_wall_contacts(std::int64_t wall) {
  if (wall >= static_cast<std::int64_t>(impl_->walls.size()))
    throw std::out_of_range("record_wall_contacts: no wall " + std::to_string(wall));
  impl_->record_wall = wall < 0 ? -1 : wall;
  impl_->record.clear();
}
const std::vector<WallContactRecord>& System::wall_contact_record() const { return impl_->record; }
const std::string& System::wall_name(std::size_t wall) const { return impl_->walls.at(wall).name; }

const RotatingMesh& System::mesh(std::size_t wall) const {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw BadInput<std::invalid_argument>("wall '" + w.name + "' is not a mesh");
  return impl_->meshes[w.index]->def;
}

double System::mesh_angle_rad(std::size_t wall) const {
  const WallDef& w = impl_->walls.at(wall);
  if (w.kind != WallKind::kMesh) throw BadInput<std::invalid_argument>("wall '" + w.name + "' is not a mesh");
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

double System::max_radius_m() const { return initialized_ ? impl_->r_max : 0.0; }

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
  if (p_.size() == 0 && inlets.empty()) throw BadInput<std::runtime_error>("no particles");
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
  std::vector<const PairCoefficients*> met;  // the pairs that can meet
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
          met.push_back(&m.pair[a * m.nmat + b]);
          m.any_full_rolling |= contact::needs_full_loop(c.rolling);
          m.any_cohesion |= contact::is_cohesive(c.cohesion);
        }
      } else if (needed)
        throw BadInput<std::runtime_error>("material pair '" + materials_.material(static_cast<MaterialIndex>(a)).name + "' / '" +
                                           materials_.material(static_cast<MaterialIndex>(b)).name + "' is not set");
    }
  // Timestep: the smallest Rayleigh time of the particles and of what the inlets will bring.
  double tr = rayleigh_time_s();
  for (const auto& in : inlets)
    tr = std::min(tr, rayleigh_time(in.def.spec.sizes.smallest_m(), materials_.material(in.def.spec.material)));
  dt_ = cfg_.dt_s > 0.0 ? cfg_.dt_s : cfg_.rayleigh_fraction * tr;
  if (!(dt_ > 0.0)) throw BadInput<std::runtime_error>("timestep must be > 0");
  if (dt_ > cfg_.max_rayleigh_fraction * tr) {
    std::ostringstream os;
    os << "timestep " << dt_ << " s is " << dt_ / tr << " of the Rayleigh time " << tr
       << " s: unstable (at most " << cfg_.max_rayleigh_fraction << ")";
    throw BadInput<std::runtime_error>(os.str());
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
        throw BadInput<std::runtime_error>("mesh '" + ms->def.name + "': a turning mesh must turn about the periodic axis");
      Vec3 lo, hi;
      ms->def.mesh.bounds(lo, hi);
      ms->def.mesh.weld(1e-9 * std::max(1e-3, norm(hi - lo)), pb.axis, pb.hi_m - pb.lo_m);
    }
    const double margin = m.r_max + m.skin;
    ms->bins = MeshBins(ms->def.mesh, margin, margin);
    if (cfg_.mesh_contacts == SystemConfig::MeshContacts::kPerFacet)
      ms->facet_bits = engine::per_facet_active_features(ms->def.mesh);
    ms->cand.assign(p_.size(), {});
    ms->build_pos.assign(p_.size(), Vec3{1e300, 1e300, 1e300});
  }
  m.loads.assign(m.walls.size(), WallLoad{});
  // The extra contact histories, sized from the registry rows of the laws that can meet.
  m.hist = engine::HistoryLayout::for_pairs(met);
  if (m.hist.width > engine::kMaxHistoryBlocks)
    throw BadInput<std::runtime_error>("the contact laws in use keep " + std::to_string(3 * m.hist.width) +
                                       " doubles of history per contact; the engine holds at most " +
                                       std::to_string(3 * engine::kMaxHistoryBlocks));
  m.pair_hist.set_width(m.hist.width);
  m.wall_hist.set_width(m.hist.width);
  m.slots.assign(p_.size() * kWallSlots, engine::WallSlot{});
  m.wall_hist.assign(p_.size() * kWallSlots);
  m.acc.resize(static_cast<std::size_t>(m.nthreads));
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.assign(p_.size(), {});
    m.acc[t].t.assign(p_.size(), {});
  }
  m.offset.assign(p_.size() + 1, 0);  // an empty list, so that the first build carries nothing over
  m.x0 = p_.x;
  initialized_ = true;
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
                           m.pair_hist.capacity_bytes() + m.wall_hist.capacity_bytes() +
                           m.x0.capacity() * sizeof(Vec3) + m.slots.capacity() * sizeof(engine::WallSlot) +
                           m.cell_of.capacity() * 4 + m.order.capacity() * 4);
  for (const auto& a : m.acc) b += static_cast<double>((a.f.capacity() + a.t.capacity()) * sizeof(Vec3));
  for (const auto& ms : m.meshes) {
    b += static_cast<double>(ms->build_pos.capacity() * sizeof(Vec3) + ms->cand.capacity() * sizeof(ms->cand[0]));
    for (const auto& c : ms->cand) b += static_cast<double>(c.capacity() * sizeof(c[0]));
  }
  return b / n;
}

}  // namespace auger::dem
