// The force evaluation of the engine core: gravity, the particle pairs of the neighbour list,
// the sum of the thread buffers, the wall contacts (history slots and wall loads), the
// reduction of the thread sums and the overlap check that stops an unstable run.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"
#include "core/engine_state.hpp"
#include "core/wall_detection.hpp"

namespace auger::dem {

namespace {

using engine::EngineState;
using engine::kMaxWallContacts;
using engine::kWallSlots;
using engine::ThreadAcc;
using engine::WallContact;
using engine::WallSlot;

// What every contact of one force evaluation shares.
struct ForceFrame {
  engine::PeriodicFrame pf;
  double dt;
  std::size_t nmat;
};

// x86-64 builds target the baseline instruction set (SSE2); the pair loop and the wall pass are
// also compiled for AVX2 and chosen at run time (REF-160: 14 % fewer instructions per
// particle-step, from three-operand forms and fewer register copies and spills). AVX2 brings no
// FMA and GCC does not reorder floating-point arithmetic, so both run the same IEEE operations:
// the same results bit for bit.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AUGER_DEM_AVX2_CLONE [[gnu::target_clones("avx2", "default")]]
#else
#define AUGER_DEM_AVX2_CLONE
#endif

// kFullRolling: the loop compiled for the rolling laws that keep history or read I*
// (contact::needs_full_loop, EPSD among them); only it hands a law the history store
// (HistoryStore), which is empty without such a law.
template <bool kFullRolling>
constexpr bool kHistory = kFullRolling;

void begin_thread(ThreadAcc& acc, std::size_t nwalls) {
  acc.loads.assign(nwalls, WallLoad{});
  acc.dissipated = acc.elastic = 0.0;
  acc.contacts = 0;
  acc.max_overlap_ratio = 0.0;
  acc.max_overlap_wall = -1;
  acc.record.clear();
}

template <bool kEnergy>
inline void tally_energy(ThreadAcc& acc, const contact::ContactResult& res) {
  if constexpr (kEnergy) {
    acc.dissipated += res.dissipated_J;
    acc.elastic += res.elastic_J;
  }
}

// A particle's list entries are screened first, without a branch, and only the touching ones are
// evaluated: about 60 % of the entries touch, too close to half for the branch predictor when
// screen and evaluation shared one loop. The screen clears every entry's tangential history; the
// touching ones take the old value with them.
using Touch = engine::PairTouch;

// The screen of entries [k0, k1) of a particle at xi with radius Ri: fills touch, returns how many
// touch. The periodic axis is a template argument (-1: none), so the loop has no switch.
template <bool kFullRolling, int kAxis>
inline std::uint32_t screen(EngineState& m, const Particles& p, const engine::PeriodicFrame& pf, const Vec3& xi,
                            double Ri, std::uint32_t k0, std::uint32_t k1, Touch* touch) {
  std::uint32_t nt = 0;
  for (std::uint32_t k = k0; k < k1; ++k) {
    const std::uint32_t j = m.nbr[k];
    Vec3 d = p.x[j] - xi;
    engine::wrap_axis(d, kAxis, pf.L, pf.half);
    const double sum = Ri + p.radius[j];
    const double r2 = norm2(d);
    touch[nt] = Touch{k, r2, d, m.shear[k]};
    m.shear[k] = Vec3{};
    const bool hit = !(r2 >= sum * sum);
    if constexpr (kHistory<kFullRolling>)
      if (!hit) m.pair_hist.clear_row(k);
    nt += hit;
  }
  return nt;
}

// The pair forces of the half list, split over the threads by particle; thread 0 writes the
// particle arrays (F, T), the others their own buffers. Runs inside the parallel region.
template <bool kFullRolling, bool kCohesion, bool kEnergy>
AUGER_DEM_AVX2_CLONE void pair_forces(EngineState& m, Particles& p, const ForceFrame& ff, ThreadAcc& acc, Vec3* F,
                                      Vec3* T) {
  const long long nn = static_cast<long long>(p.size());
  const int pa = ff.pf.pa;
  const double dt = ff.dt;
  const std::size_t nmat = ff.nmat;
  const std::uint32_t roll_at = m.hist.rolling;
  // A law of the full loop may keep no history (one that reads I* only): no block to hand it then.
  const bool roll_kept = m.hist.rolling_blocks > 0;
  std::vector<Touch>& touch_buf = acc.touch;  // grown to the longest row, kept between steps
  if (touch_buf.size() < 64) touch_buf.resize(64);
  Touch* touch = touch_buf.data();
  // The thread's sums, kept out of memory in the loop (F[j] stores could alias them otherwise).
  std::size_t contacts = 0;
  double max_ratio = acc.max_overlap_ratio, dissipated = acc.dissipated, elastic = acc.elastic;
  std::int64_t max_wall = acc.max_overlap_wall;
#pragma omp for schedule(static)
  for (long long ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Vec3 xi = p.x[i], vi = p.v[i], wi = p.w[i];
    const double Ri = p.radius[i], mi = p.mass[i];
    const PairCoefficients* prow = &m.pair[p.material[i] * nmat];
    Vec3 fi{}, ti{};
    {
      const std::uint32_t k0 = m.offset[i], k1 = m.offset[i + 1];
      if (k1 - k0 > touch_buf.size()) [[unlikely]] {
        touch_buf.resize(k1 - k0);
        touch = touch_buf.data();
      }
      std::uint32_t nt;
      switch (pa) {
        case 0: nt = screen<kFullRolling, 0>(m, p, ff.pf, xi, Ri, k0, k1, touch); break;
        case 1: nt = screen<kFullRolling, 1>(m, p, ff.pf, xi, Ri, k0, k1, touch); break;
        case 2: nt = screen<kFullRolling, 2>(m, p, ff.pf, xi, Ri, k0, k1, touch); break;
        default: nt = screen<kFullRolling, -1>(m, p, ff.pf, xi, Ri, k0, k1, touch); break;
      }
      contacts += nt;
      for (std::uint32_t q = 0; q < nt; ++q) {
        const Touch& tc = touch[q];
        const std::uint32_t k = tc.k;
        const std::uint32_t j = m.nbr[k];
        const double Rj = p.radius[j];
        const double sum = Ri + Rj;
        const double r = std::sqrt(tc.r2);
        contact::ContactState s;
        s.n = tc.d * (1.0 / r);
        s.overlap = sum - r;
        const double ci = Ri - 0.5 * s.overlap, cj = Rj - 0.5 * s.overlap;
        const Vec3 wj = p.w[j];
        s.v_rel = vi - p.v[j] + cross(ci * wi + cj * wj, s.n);
        s.w_rel = wi - wj;
        s.R_star = Ri * Rj / sum;
        const double mj = p.mass[j];
        s.m_star = mi * mj / (mi + mj);
        s.dt = dt;
        Vec3 no_roll;
        Vec3& roll = kHistory<kFullRolling> && roll_kept ? m.pair_hist.row(k)[roll_at] : no_roll;
        if constexpr (kFullRolling) {
          const double Ii = 1.4 * mi * Ri * Ri, Ij = 1.4 * mj * Rj * Rj;  // I + m R^2 of a sphere
          s.I_star = Ii * Ij / (Ii + Ij);
        }
        Vec3 shear = tc.shear;
        const contact::ContactResult res =
            contact::evaluate<kFullRolling, kCohesion>(s, prow[p.material[j]], shear, roll);
        m.shear[k] = shear;
        fi += res.force;
        F[j] -= res.force;
        ti += cross(ci * s.n, res.tangential) + res.rolling_torque;
        T[j] += cross(cj * s.n, res.tangential) - res.rolling_torque;
        // Divide only for a new maximum: a division per contact is slow, and only the largest counts.
        if (s.overlap > max_ratio * s.R_star) {
          max_ratio = s.overlap / s.R_star;
          max_wall = -1;
        }
        if constexpr (kEnergy) {
          dissipated += res.dissipated_J;
          elastic += res.elastic_J;
        }
      }
    }
    F[i] += fi;
    T[i] += ti;
  }
  acc.contacts += contacts;
  acc.max_overlap_ratio = max_ratio;
  acc.max_overlap_wall = max_wall;
  acc.dissipated = dissipated;
  acc.elastic = elastic;
}

// Adds the other threads' force and torque buffers of particle i to it, in thread order
// (deterministic), and clears them for the next evaluation.
inline void sum_thread_buffers(EngineState& m, Particles& p, std::size_t i) {
  for (std::size_t t = 1; t < m.acc.size(); ++t) {
    p.f[i] += m.acc[t].f[i];
    p.t[i] += m.acc[t].t[i];
    m.acc[t].f[i] = Vec3{};
    m.acc[t].t[i] = Vec3{};
  }
}

// The last step's slot of the same wall whose normal is closest to n (within 60 degrees) and
// not taken yet; -1 when none.
inline int match_wall_slot(const WallSlot* sl, const bool* taken, const WallContact& k) {
  int best = -1;
  double best_dot = 0.5;
  for (int q = 0; q < kWallSlots; ++q)
    if (!taken[q] && sl[q].key == k.wall + 1) {
      const double dd = dot(sl[q].n, k.n);
      if (dd > best_dot) { best_dot = dd; best = q; }
    }
  return best;
}

// The contact's share of its wall's load: force, axial and rolling torque, power.
inline void add_wall_load(WallLoad& ld, const WallContact& k, const contact::ContactResult& res) {
  ld.force_N -= res.force;
  ld.axial_torque_N_m += dot(k.axis, cross(k.lever, -res.force)) - dot(k.axis, res.rolling_torque);
  ld.rolling_torque_N_m -= dot(k.axis, res.rolling_torque);
  ld.power_W += dot(res.force, k.v_wall) + dot(res.rolling_torque, k.w_wall);
  ++ld.contacts;
}

// The forces of particle i's wall contacts wc[0..nwc): each takes the history of the last
// step's slot it matches; the slots are then rewritten with the contacts of this step.
template <bool kFullRolling, bool kCohesion, bool kEnergy>
void wall_forces(EngineState& m, Particles& p, const ForceFrame& ff, ThreadAcc& acc, std::size_t i,
                 const WallContact* wc, int nwc) {
  constexpr bool kHist = kHistory<kFullRolling>;
  constexpr std::size_t kMaxBlocks = kHist ? engine::kMaxHistoryBlocks : 1;
  // Most particles touch no wall and had none: leave their empty slots untouched.
  WallSlot* sl = &m.slots[i * kWallSlots];
  if (nwc == 0 && sl[0].key == 0) return;
  const std::size_t width = kHist ? m.wall_hist.width() : 0;  // <= kMaxHistoryBlocks (set-up)
  const std::uint32_t roll_at = m.hist.rolling;
  const double dt = ff.dt;
  WallSlot fresh[kWallSlots];
  Vec3 fresh_hist[kWallSlots][kMaxBlocks];
  bool taken[kWallSlots] = {false, false, false, false};
  int nfresh = 0;
  const double Ri = p.radius[i], mi = p.mass[i];
  const PairCoefficients* prow = &m.pair[p.material[i] * ff.nmat];
  Vec3 fi{}, ti{};
  for (int c = 0; c < nwc; ++c) {
    const WallContact& k = wc[c];
    Vec3 shear{};
    Vec3 hist[kMaxBlocks] = {};
    const int best = match_wall_slot(sl, taken, k);
    if (best >= 0) {
      shear = sl[best].shear;
      if constexpr (kHist) {
        const Vec3* h = m.wall_hist.row(i * kWallSlots + static_cast<std::size_t>(best));
        for (std::size_t q = 0; q < width; ++q) hist[q] = h[q];
      }
      taken[best] = true;
    }
    contact::ContactState s;
    s.overlap = k.overlap;
    s.n = -k.n;
    const double arm = Ri - 0.5 * k.overlap;
    s.v_rel = p.v[i] + cross(p.w[i], s.n * arm) - k.v_wall;
    s.w_rel = p.w[i] - k.w_wall;
    s.R_star = Ri;
    s.m_star = mi;
    s.dt = dt;
    if constexpr (kFullRolling) s.I_star = 1.4 * mi * Ri * Ri;
    const contact::ContactResult res =
        contact::evaluate<kFullRolling, kCohesion>(s, prow[m.walls[k.wall].material], shear, hist[roll_at]);
    fi += res.force;
    ti += cross(s.n * arm, res.tangential) + res.rolling_torque;
    add_wall_load(acc.loads[k.wall], k, res);
    if (static_cast<std::int64_t>(k.wall) == m.record_wall) [[unlikely]]
      acc.record.push_back({static_cast<std::uint32_t>(i), p.x[i] + s.n * arm, res.force, res.rolling_torque, k.overlap});
    ++acc.contacts;
    if (k.overlap > acc.max_overlap_ratio * Ri) {
      acc.max_overlap_ratio = k.overlap / Ri;
      acc.max_overlap_wall = static_cast<std::int64_t>(k.wall);
    }
    tally_energy<kEnergy>(acc, res);
    if (nfresh < kWallSlots) {
      if constexpr (kHist)
        for (std::size_t q = 0; q < width; ++q) fresh_hist[nfresh][q] = hist[q];
      fresh[nfresh++] = WallSlot{k.wall + 1, k.n, shear};
    }
  }
  for (int q = 0; q < kWallSlots; ++q) sl[q] = q < nfresh ? fresh[q] : WallSlot{};
  if constexpr (kHist)
    for (int q = 0; q < kWallSlots; ++q) {
      Vec3* h = m.wall_hist.row(i * kWallSlots + static_cast<std::size_t>(q));
      for (std::size_t b = 0; b < width; ++b) h[b] = q < nfresh ? fresh_hist[q][b] : Vec3{};
    }
  p.f[i] += fi;
  p.t[i] += ti;
}

// Particle by particle: the other threads' buffers summed in, then the wall contacts found and
// evaluated. Runs inside the parallel region. Flattened (the detection and the contact laws
// inlined whatever the inliner's size limits, which this small file reaches sooner than the
// one-file engine did): about 1 % fewer instructions on REF-160 than without (callgrind).
template <bool kFullRolling, bool kCohesion, bool kEnergy>
[[gnu::noinline, gnu::flatten]] AUGER_DEM_AVX2_CLONE void wall_pass(EngineState& m, Particles& p, const ForceFrame& ff,
                                                                    ThreadAcc& acc) {
  const long long nn = static_cast<long long>(p.size());
  const bool walls = !m.walls.empty();
  WallContact wc[kMaxWallContacts];
  engine::Hit hits[kMaxWallContacts];
#pragma omp for schedule(static)
  for (long long ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    sum_thread_buffers(m, p, i);
    if (!walls) continue;
    const int nwc = engine::detect_wall_contacts(m, i, p.x[i], p.radius[i], ff.pf, wc, hits);
    wall_forces<kFullRolling, kCohesion, kEnergy>(m, p, ff, acc, i, wc, nwc);
  }
}

// The sums of all threads, in thread order.
struct ForceTotals {
  std::size_t contacts = 0;
  double max_overlap = 0.0, dissipated = 0.0, elastic = 0.0;
  std::int64_t max_overlap_wall = -1;
};

ForceTotals reduce_threads(EngineState& m) {
  ForceTotals s;
  const std::size_t nwalls = m.walls.size();
  for (std::size_t w = 0; w < nwalls; ++w) {
    const double work = m.loads[w].work_J;
    m.loads[w] = WallLoad{};
    m.loads[w].work_J = work;
  }
  m.record.clear();
  for (auto& a : m.acc) {
    if (m.record_wall >= 0) m.record.insert(m.record.end(), a.record.begin(), a.record.end());
    s.contacts += a.contacts;
    if (a.max_overlap_ratio > s.max_overlap) {
      s.max_overlap = a.max_overlap_ratio;
      s.max_overlap_wall = a.max_overlap_wall;
    }
    s.dissipated += a.dissipated;
    s.elastic += a.elastic;
    for (std::size_t w = 0; w < nwalls; ++w) {
      WallLoad& ld = m.loads[w];
      ld.force_N += a.loads[w].force_N;
      ld.axial_torque_N_m += a.loads[w].axial_torque_N_m;
      ld.rolling_torque_N_m += a.loads[w].rolling_torque_N_m;
      ld.power_W += a.loads[w].power_W;
      ld.contacts += a.loads[w].contacts;
    }
  }
  return s;
}

}  // namespace

void System::compute_forces() {
  const Impl& m = *impl_;
  // Energy bookkeeping is a compile-time choice too: without it the contact laws' energy terms
  // (a square root in a sliding contact among them) are dropped as unused.
  const bool e = cfg_.track_energy;
  if (m.any_full_rolling) {
    if (m.any_cohesion) e ? compute_forces_with<true, true, true>() : compute_forces_with<true, true, false>();
    else e ? compute_forces_with<true, false, true>() : compute_forces_with<true, false, false>();
  } else {
    if (m.any_cohesion) e ? compute_forces_with<false, true, true>() : compute_forces_with<false, true, false>();
    else e ? compute_forces_with<false, false, true>() : compute_forces_with<false, false, false>();
  }
}

template <bool kFullRolling, bool kCohesion, bool kEnergy>
void System::compute_forces_with() {
  Impl& m = *impl_;
  const long long nn = static_cast<long long>(p_.size());
  const ForceFrame ff{engine::PeriodicFrame(cfg_.periodic), dt_, m.nmat};
  const std::size_t nwalls = m.walls.size();
  const Vec3 g = cfg_.gravity_m_s2;
  for (auto& ms : m.meshes) ms->rot = Rot3::about(ms->def.axis_dir, ms->angle);

#pragma omp parallel num_threads(m.nthreads)
  {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    ThreadAcc& acc = m.acc[static_cast<std::size_t>(tid)];
    begin_thread(acc, nwalls);
    // The other threads' buffers are zero here: the sum below clears what it reads, spread over
    // the threads like the rest of the loop instead of a whole-array fill by each helper.
    Vec3* F = tid == 0 ? p_.f.data() : acc.f.data();
    Vec3* T = tid == 0 ? p_.t.data() : acc.t.data();
#pragma omp for schedule(static)
    for (long long ii = 0; ii < nn; ++ii) {
      p_.f[ii] = p_.mass[ii] * g;
      p_.t[ii] = Vec3{};
    }
    pair_forces<kFullRolling, kCohesion, kEnergy>(m, p_, ff, acc, F, T);
    // Sum the buffers in thread order (deterministic), then the walls, particle by particle.
    wall_pass<kFullRolling, kCohesion, kEnergy>(m, p_, ff, acc);
  }
  const ForceTotals tot = reduce_threads(m);
  contacts_ = tot.contacts;
  if (kEnergy) {
    ledger_.dissipated_J += tot.dissipated;
    ledger_.elastic_J = tot.elastic;
  }
  if (tot.max_overlap > cfg_.max_overlap_fraction) {
    std::ostringstream os;
    os << "unstable at step " << steps_ << " (t = " << time_ << " s): an overlap "
       << (tot.max_overlap_wall < 0 ? std::string("between two spheres")
                                    : "of a sphere on wall '" + wall_name(static_cast<std::size_t>(tot.max_overlap_wall)) + "'")
       << " reached " << tot.max_overlap << " of the effective radius (limit " << cfg_.max_overlap_fraction
       << "): the timestep is too long for the impacts, or spheres are squeezed in a jam (raise the limit "
          "only for the latter)";
    throw Unstable(os.str());
  }
}

}  // namespace auger::dem
