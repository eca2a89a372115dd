#include "auger/dem/section_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "auger/dem/run_limits.hpp"
#include "auger/units.hpp"

namespace auger::dem {

SectionRunResult run_section_to_steady_state(System& sys, const SectionRunOptions& o, std::ostream& progress) {
  if (!(o.section_length_m > 0)) throw std::invalid_argument("section run: section_length_m must be > 0");
  if (o.sample_every_steps == 0) throw std::invalid_argument("section run: sample_every_steps must be >= 1");
  sys.initialize();
  SteadyStateDetector det(o.steady, kSectionChannels);
  const double dt = sys.dt_s();
  (void)run_steps(o.steady.max_s - sys.time_s(), dt, "max_s of the steady-state run");
  const auto steps_per_block = std::max<std::uint64_t>(
      o.sample_every_steps, static_cast<std::uint64_t>(std::llround(o.steady.block_s / dt)));
  const double np = static_cast<double>(sys.particles().size());
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = 0.0;
  SectionRunResult r;
  while (!det.done()) {
    double q = 0, tq = 0, pw = 0;
    Vec3 f;
    for (std::uint64_t k = 0; k < steps_per_block; ++k) {
      if (o.contacts) o.contacts->before_step(sys);
      sys.step();
      if (o.contacts) o.contacts->after_step(sys);
      const WallLoad& ld = sys.wall_load(o.screw_wall);
      tq += ld.axial_torque_N_m;
      pw += ld.power_W;
      f += ld.force_N;
      // Q from the axial momentum, sampled: it changes slowly against the timestep.
      if (k % o.sample_every_steps == 0) q += sys.momentum(o.axis) / o.section_length_m;
    }
    r.steps += steps_per_block;
    const double samples = static_cast<double>((steps_per_block + o.sample_every_steps - 1) / o.sample_every_steps);
    const double inv = 1.0 / static_cast<double>(steps_per_block);
    std::vector<double> means{q / samples, tq * inv, pw * inv};
    det.add_block(sys.time_s(), means);
    // The force on the screw is reported, not tested for steady state.
    means.insert(means.end(), {f.x * inv, f.y * inv, f.z * inv});
    if (o.on_block) o.on_block(sys, sys.time_s(), means, det.settled());
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || det.done()) {
      next_progress = el + o.progress_every_s;
      progress << o.label << std::fixed << std::setprecision(2) << "t = " << sys.time_s() << " s ("
               << (det.settled() ? "measure" : "warm-up") << ")  elapsed " << std::setprecision(0) << el << " s  "
               << std::setprecision(2) << np * static_cast<double>(r.steps) / std::max(el, 1e-9) / 1e6
               << " M particle-steps/s  Q " << std::setprecision(3) << kg_s_to_tph(q / samples) << " t/h  torque "
               << tq * inv << " N m\n"
               << std::defaultfloat << std::flush;
    }
  }
  r.steady = det.result();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.particle_steps_per_s = np * static_cast<double>(r.steps) / std::max(r.wall_s, 1e-9);
  return r;
}

}  // namespace auger::dem
