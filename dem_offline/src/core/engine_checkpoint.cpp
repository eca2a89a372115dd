// The engine's part of a checkpoint (System::save_engine, load_engine): what the set-up must
// match, the clock and counters, the particles, the neighbour list and every contact history.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/number_text.hpp"
#include "core/engine_state.hpp"

namespace auger::dem {

using engine::kWallSlots;

namespace {
constexpr std::uint32_t kEngineTag = 0x454e4731u;  // "ENG1"

bool all_finite(const std::vector<Vec3>& v) {
  return std::all_of(v.begin(), v.end(),
                     [](const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); });
}

bool all_positive(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return a > 0.0 && std::isfinite(a); });
}
}  // namespace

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
  // The laws' extra contact histories, pairs then wall slots (HistoryStore; empty when no law
  // in use keeps any). Files of version 1 hold the EPSD rolling springs here, one block each.
  w.put_vector(m.pair_hist.blocks()); w.put_vector(m.wall_hist.blocks());
  // Wall histories.
  w.put<std::uint64_t>(m.slots.size());
  for (const engine::WallSlot& s : m.slots) { w.put(s.key); w.put(s.n); w.put(s.shear); }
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
  // These size the per-thread buffers, the mesh bins and the run's steps: refused before use.
  if (!(dt > 0.0) || !std::isfinite(dt)) r.fail("dt " + format_significant(dt, 6) + " s is not a timestep");
  if (!(time >= 0.0) || !std::isfinite(time))
    r.fail("time " + format_significant(time, 6) + " s is not a simulated time");
  if (nthreads < 1 || nthreads > kMaxThreads)
    r.fail("written with " + std::to_string(nthreads) + " threads, not 1 .. " + std::to_string(kMaxThreads));
  if (!(r_max > 0.0) || !std::isfinite(r_max))
    r.fail("largest radius r_max " + format_significant(r_max, 6) + " m is not a radius");
  if (!(skin >= 0.0) || !std::isfinite(skin))
    r.fail("neighbour skin " + format_significant(skin, 6) + " m is not a distance");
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
  // The next step integrates these: a NaN would run on as NaN or index the bins with it.
  if (!all_finite(p_.x) || !all_finite(p_.v) || !all_finite(p_.w) || !all_finite(p_.f) || !all_finite(p_.t))
    r.fail("a particle position, velocity, force or torque is NaN or infinite");
  if (!all_positive(p_.mass) || !all_positive(p_.inv_inertia)) r.fail("a particle mass or inertia is not a positive number");
  try {
    setup();  // pair table, bins and buffers for these particles; then the stored values win
  } catch (const std::runtime_error& e) {
    r.fail(std::string("these particles do not fit this set-up: ") + e.what());
  }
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
  r.get_vector(m.pair_hist.blocks(), "pair contact histories");
  r.get_vector(m.wall_hist.blocks(), "wall contact histories");
  const std::size_t width = m.hist.width;
  if (m.pair_hist.blocks().size() != m.nbr.size() * width || m.wall_hist.blocks().size() != n * kWallSlots * width)
    r.fail("contact histories do not match the contact laws of this set-up (" + std::to_string(width) +
           " blocks of 3 doubles per contact)");
  const auto nslots = r.get<std::uint64_t>("wall slot count");
  if (nslots != n * kWallSlots) r.fail("wall history count does not match the particle count");
  m.slots.resize(static_cast<std::size_t>(nslots));
  for (engine::WallSlot& s : m.slots) {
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
      const auto nc = r.get_count("mesh candidates", sizeof(std::uint32_t) + sizeof(float));
      if (nc > ms->def.mesh.triangle_count() * 3) r.fail("a mesh candidate list is too long");
      c.resize(static_cast<std::size_t>(nc));
      for (auto& e : c) {
        e.first = r.get<std::uint32_t>("mesh candidate");
        e.second = r.get<float>("mesh candidate");
        if ((e.first & 0x3fffffffu) >= ms->def.mesh.triangle_count()) r.fail("a mesh candidate is out of range");
      }
    }
    if (ms->bins.margin() != margin) {
      try {
        ms->bins = MeshBins(ms->def.mesh, margin, margin);
      } catch (const std::invalid_argument& e) {
        r.fail("r_max + skin " + format_significant(margin, 6) + " m does not fit mesh '" + ms->def.name +
               "': " + e.what());
      }
    }
  }
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    m.acc[t].f.assign(static_cast<std::size_t>(n), {});
    m.acc[t].t.assign(static_cast<std::size_t>(n), {});
  }
}

}  // namespace auger::dem
