// The integrator of the engine core (System::step): velocity Verlet for translation and
// rotation, with the list rebuild when a particle has moved half the skin, the mesh turns, the
// wall work and the region hooks at their places in the step.
#include <algorithm>

#include "core/engine_state.hpp"

namespace auger::dem {

namespace {

// Half kick of v and w, then the drift of x, of the first nn particles; returns the largest
// squared move since the last list build.
double kick_drift(Particles& p, long long nn, const std::vector<Vec3>& x0, double dt, int nthreads) {
  double maxd2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(nthreads) reduction(max : maxd2)
  for (long long i = 0; i < nn; ++i) {
    const double hm = 0.5 * dt / p.mass[i];
    p.v[i] += p.f[i] * hm;
    p.w[i] += p.t[i] * (0.5 * dt * p.inv_inertia[i]);
    p.x[i] += p.v[i] * dt;
    maxd2 = std::max(maxd2, norm2(p.x[i] - x0[i]));
  }
  return maxd2;
}

// The second half kick, with the new forces, of the first nn particles.
void kick(Particles& p, long long nn, double dt, int nthreads) {
#pragma omp parallel for schedule(static) num_threads(nthreads)
  for (long long i = 0; i < nn; ++i) {
    p.v[i] += p.f[i] * (0.5 * dt / p.mass[i]);
    p.w[i] += p.t[i] * (0.5 * dt * p.inv_inertia[i]);
  }
}

}  // namespace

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
    // The particles of the step: counted before the regions act.
    const long long nn = static_cast<long long>(p_.size());
    if (regions_active_) regions_before_drift();
    const double maxd2 = kick_drift(p_, nn, m.x0, dt, m.nthreads);
    if (regions_active_) regions_after_drift();
    for (auto& ms : m.meshes) ms->angle += ms->def.omega_rad_s * dt;
    time_ += dt;
    ++steps_;
    if (maxd2 > trigger2) rebuild();
    compute_forces();
    kick(p_, nn, dt, m.nthreads);
    for (auto& ld : m.loads) {
      ld.work_J += ld.power_W * dt;
      ledger_.wall_work_J += ld.power_W * dt;
    }
    if (regions_active_) regions_end_of_step();
  }
}

}  // namespace auger::dem
