// Particles added to and removed from a running engine: System::add_particle, the growth of
// the per-particle engine state, and the removal that keeps the others' lists and histories.
#include <stdexcept>
#include <string>

#include "auger/dem/errors.hpp"
#include "auger/units.hpp"
#include "core/engine_state.hpp"
#include "core/system_regions.hpp"

namespace auger::dem {

using engine::kWallSlots;

std::uint32_t System::add_particle(const Vec3& x, const Vec3& v, double radius_m, MaterialIndex material,
                                   const Vec3& w) {
  if (!(radius_m > 0.0)) throw BadInput<std::invalid_argument>("particle radius must be > 0");
  if (initialized_ && radius_m > impl_->r_max)
    throw BadInput<std::invalid_argument>("particle radius " + std::to_string(radius_m) + " m is above the " +
                                          std::to_string(impl_->r_max) +
                                          " m the lists were built for (set SystemConfig::max_radius_m)");
  const Material& m = materials_.material(material);
  const double mass = m.density_kg_m3 * (4.0 / 3.0) * kPi * radius_m * radius_m * radius_m;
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

void System::grow_engine_state(std::size_t old_n) {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  m.slots.resize(n * kWallSlots, engine::WallSlot{});
  m.wall_hist.resize(n * kWallSlots);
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
  if (!m.wall_hist.empty()) {
    for (std::size_t i = 0; i < n; ++i)
      if (to[i] != kGone && to[i] != i)
        for (std::size_t q = 0; q < kWallSlots; ++q) m.wall_hist.move_row(to[i] * kWallSlots + q, i * kWallSlots + q);
    m.wall_hist.resize(std::size_t(k) * kWallSlots);
  }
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
        if (!m.pair_hist.empty()) m.pair_hist.move_row(w, q);
        ++w;
      }
      off[to[i] + 1] = static_cast<std::uint32_t>(w);
    }
    m.nbr.resize(w);
    m.shear.resize(w);
    if (!m.pair_hist.empty()) m.pair_hist.resize(w);
    m.offset.swap(off);
  }
}

}  // namespace auger::dem
