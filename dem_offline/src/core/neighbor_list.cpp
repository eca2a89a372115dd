// The neighbour list of the engine core (System::rebuild): the cell grid, the sort of the
// particles by cell, the half list (j > i within 2 r_max + skin) and the carry-over of the
// contact histories from the old list to the new one.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "auger/dem/errors.hpp"
#include "core/engine_state.hpp"

namespace auger::dem {

namespace {

using engine::EngineState;
using engine::kWallSlots;

// A uniform grid over the particles' bounding box (the period along a periodic axis).
struct CellGrid {
  Vec3 lo;
  int nc[3] = {1, 1, 1};
  double cell[3] = {0, 0, 0};

  int index(const Vec3& x, int k) const {
    int c = static_cast<int>((x[k] - lo[k]) / cell[k]);
    return std::min(std::max(c, 0), nc[k] - 1);
  }
  std::uint32_t cell_of(const Vec3& x) const {
    return static_cast<std::uint32_t>((std::size_t(index(x, 0)) * nc[1] + index(x, 1)) * nc[2] + index(x, 2));
  }
  std::size_t cells() const { return std::size_t(nc[0]) * nc[1] * nc[2]; }
};

// Cells at least `cut` wide, coarsened until there are at most about 4 per particle.
CellGrid make_grid(const std::vector<Vec3>& x, double cut, const Periodic& pb) {
  const double L = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  CellGrid g;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& p : x)
    for (int k = 0; k < 3; ++k) { lo.at(k) = std::min(lo[k], p[k]); hi.at(k) = std::max(hi[k], p[k]); }
  double csize = cut;
  for (;;) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) {
      if (k == pb.axis) {
        // A far-flung particle coarsens the grid; the period keeps the 3 cells it needs.
        lo.at(k) = pb.lo_m;
        g.nc[k] = std::max(
            {1, std::min(3, static_cast<int>(std::floor(L / cut))), static_cast<int>(std::floor(L / csize))});
        g.cell[k] = L / g.nc[k];
      } else {
        g.nc[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / csize)) + 1);
        g.cell[k] = csize;
      }
      total *= g.nc[k];
    }
    if (total <= 4.0 * static_cast<double>(x.size()) + 64.0) break;
    csize *= 1.26;
  }
  if (pb.axis >= 0 && g.nc[pb.axis] < 3)
    throw BadInput<std::runtime_error>("the periodic length must be at least 3 x (2 r_max + skin) = " + std::to_string(3 * cut) + " m");
  g.lo = lo;
  return g;
}

// Wraps the positions into the period and checks that they are finite.
void wrap_positions(std::vector<Vec3>& xs, const Periodic& pb, std::uint64_t step) {
  const double L = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  if (pb.axis >= 0)
    for (auto& x : xs) {
      double& q = x.at(pb.axis);
      if (q < pb.lo_m || q >= pb.hi_m) {
        q = pb.lo_m + std::fmod(q - pb.lo_m, L);
        if (q < pb.lo_m) q += L;
        if (q >= pb.hi_m) q -= L;
      }
    }
  for (const auto& x : xs)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw Unstable("a particle position is not finite at step " + std::to_string(step));
}

// Sorts the particles by cell (counting sort, stable: deterministic) for locality, with the
// per-particle engine state. Leaves m.order[new] = old and m.cell_of / m.cell_start by cell.
void sort_by_cell(EngineState& m, Particles& p, const CellGrid& g) {
  const std::size_t n = p.size();
  const std::size_t ncell = g.cells();
  m.cell_of.resize(n);
  m.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = g.cell_of(p.x[i]);
    m.cell_of[i] = c;
    ++m.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) m.cell_start[c + 1] += m.cell_start[c];
  m.order.resize(n);  // order[new] = old
  {
    std::vector<std::uint32_t> fill(m.cell_start.begin(), m.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m.order[fill[m.cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  auto permute = [&](auto& v) {
    using V = std::decay_t<decltype(v)>;
    V out(v.size());
    for (std::size_t k = 0; k < n; ++k) out[k] = std::move(v[m.order[k]]);
    v.swap(out);
  };
  permute(p.x); permute(p.v); permute(p.w); permute(p.f); permute(p.t);
  permute(p.radius); permute(p.mass); permute(p.inv_inertia); permute(p.material); permute(p.id);
  {
    std::vector<std::uint32_t> cells(n);
    for (std::size_t k = 0; k < n; ++k) cells[k] = m.cell_of[m.order[k]];
    m.cell_of.swap(cells);
  }
  {
    std::vector<engine::WallSlot> s(m.slots.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int q = 0; q < kWallSlots; ++q) s[k * kWallSlots + q] = m.slots[m.order[k] * kWallSlots + q];
    m.slots.swap(s);
  }
  if (!m.wall_hist.empty()) {
    engine::HistoryStore s;
    s.set_width(m.wall_hist.width());
    s.assign(m.wall_hist.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int q = 0; q < kWallSlots; ++q) s.copy_row(k * kWallSlots + q, m.wall_hist, m.order[k] * kWallSlots + q, false);
    m.wall_hist.swap(s);
  }
  for (auto& ms : m.meshes) { permute(ms->cand); permute(ms->build_pos); }
}

// Calls fn(j) for every j > i of the 27 (fewer at the edges, no repeats) cells about i's cell
// within the pair's cut-off R_i + R_j + skin and the list cut-off `cut`.
template <class Fn>
void for_neighbours(const EngineState& m, const Particles& p, const CellGrid& g, const engine::PeriodicFrame& pf,
                    double cut2, std::size_t i, Fn&& fn) {
  const Vec3 xi = p.x[i];
  const int pa = pf.pa;
  const int ci[3] = {g.index(xi, 0), g.index(xi, 1), g.index(xi, 2)};
  int range[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  int cnt[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    cnt[k] = 0;
    for (int d = -1; d <= 1; ++d) {
      int c = ci[k] + d;
      if (k == pa) c = (c + g.nc[k]) % g.nc[k];
      else if (c < 0 || c >= g.nc[k]) continue;
      bool dup = false;
      for (int q = 0; q < cnt[k]; ++q) dup |= range[k][q] == c;
      if (!dup) range[k][cnt[k]++] = c;
    }
  }
  for (int a = 0; a < cnt[0]; ++a)
    for (int b = 0; b < cnt[1]; ++b)
      for (int c = 0; c < cnt[2]; ++c) {
        const std::size_t cellid = (std::size_t(range[0][a]) * g.nc[1] + range[1][b]) * g.nc[2] + range[2][c];
        for (std::uint32_t j = m.cell_start[cellid]; j < m.cell_start[cellid + 1]; ++j) {
          if (j <= i) continue;
          Vec3 d = p.x[j] - xi;
          if (pa >= 0) d.at(pa) = engine::wrap_delta(d[pa], pf.L, pf.half);
          const double rc = p.radius[i] + p.radius[j] + m.skin;
          if (norm2(d) < std::min(cut2, rc * rc)) fn(j);
        }
      }
}

// Carries the histories of row i of the new list over from the old list (old indices, rows
// sorted): the tangential spring and the extra history, negated when the pair's order flipped.
void carry_over_row(const EngineState& m, std::size_t n, std::size_t i, const std::vector<std::uint32_t>& noff,
                    const std::vector<ParticleIndex>& nnbr, std::vector<Vec3>& nshear, engine::HistoryStore& nhist) {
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
      if (!nhist.empty() && !m.pair_hist.empty()) nhist.copy_row(q, m.pair_hist, old, !(oi < oj));
    }
  }
}

}  // namespace

void System::rebuild() {
  Impl& m = *impl_;
  const std::size_t n = p_.size();
  const Periodic& pb = cfg_.periodic;
  if (n == 0) {  // every particle has left (or none came yet)
    m.offset.assign(1, 0);
    m.nbr.clear();
    m.shear.clear();
    m.pair_hist.assign(0);
    m.x0.clear();
    ++rebuilds_;
    return;
  }
  wrap_positions(p_.x, pb, steps_);
  const double cut = 2.0 * m.r_max + m.skin;
  const CellGrid grid = make_grid(p_.x, cut, pb);
  sort_by_cell(m, p_, grid);

  // New half list: count, then fill each row, sort it and carry its histories over.
  const engine::PeriodicFrame pf(pb);
  const double cut2 = cut * cut;
  std::vector<std::uint32_t> noff(n + 1, 0);
  const long long nn = static_cast<long long>(n);
#pragma omp parallel for schedule(static) num_threads(m.nthreads)
  for (long long ii = 0; ii < nn; ++ii) {
    std::uint32_t c = 0;
    for_neighbours(m, p_, grid, pf, cut2, static_cast<std::size_t>(ii), [&](std::uint32_t) { ++c; });
    noff[ii + 1] = c;
  }
  for (std::size_t i = 0; i < n; ++i) noff[i + 1] += noff[i];
  std::vector<ParticleIndex> nnbr(noff[n]);
  std::vector<Vec3> nshear(noff[n]);
  engine::HistoryStore nhist;
  nhist.set_width(m.hist.width);
  nhist.assign(noff[n]);
#pragma omp parallel for schedule(static) num_threads(m.nthreads)
  for (long long ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    std::uint32_t k = noff[i];
    for_neighbours(m, p_, grid, pf, cut2, i, [&](std::uint32_t j) { nnbr[k++] = j; });
    std::sort(nnbr.begin() + noff[i], nnbr.begin() + noff[i + 1]);
    carry_over_row(m, n, i, noff, nnbr, nshear, nhist);
  }
  m.offset.swap(noff);
  m.nbr.swap(nnbr);
  m.shear.swap(nshear);
  m.pair_hist.swap(nhist);
  m.x0 = p_.x;
  ++rebuilds_;
}

}  // namespace auger::dem
