// The block loop that runs a periodic section to steady state (section_run.hpp): flow from the
// axial momentum, torque and power from the screw's wall load, checkpoints and stop requests.
#include "auger/dem/scenario/section_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/core/run_stop.hpp"
#include "auger/units.hpp"

namespace auger::dem {

void SectionRunLog::save(ByteWriter& w) const {
  w.put_vector(t_end_s);
  for (const auto& m : means) w.put_vector(m);
  w.put(steps);
  w.put(next_checkpoint_s);
  w.put(block_steps);
  w.put(flow_sum);
  w.put(torque_sum);
  w.put(power_sum);
  w.put(force_sum);
}

void SectionRunLog::load(ByteReader& r, std::size_t channels) {
  r.get_vector(t_end_s, "block end times");
  means.assign(t_end_s.size(), {});
  for (auto& m : means) r.get_vector(m, "block means", channels);
  steps = r.get<std::uint64_t>("section run steps");
  next_checkpoint_s = r.get<double>("next checkpoint");
  block_steps = r.get<std::uint64_t>("steps of the block under way");
  flow_sum = r.get<double>("flow sum");
  torque_sum = r.get<double>("torque sum");
  power_sum = r.get<double>("power sum");
  force_sum = r.get<Vec3>("force sum");
}

SectionRunResult run_section_to_steady_state(System& sys, const SectionRunOptions& o, std::ostream& progress) {
  if (!(o.section_length_m > 0)) throw BadInput<std::invalid_argument>("section run: section_length_m must be > 0");
  if (o.sample_every_steps == 0) throw BadInput<std::invalid_argument>("section run: sample_every_steps must be >= 1");
  sys.initialize();
  SteadyStateDetector det(o.steady, kSectionChannels);
  const double dt = sys.dt_s();
  (void)run_steps(o.steady.max_s - sys.time_s(), dt, "max_s of the steady-state run");
  const auto steps_per_block = std::max<std::uint64_t>(
      o.sample_every_steps, static_cast<std::uint64_t>(std::llround(o.steady.block_s / dt)));
  const double np = static_cast<double>(sys.particles().size());
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = 0.0;
  SectionRunLog own_log;
  SectionRunLog& log = o.log ? *o.log : own_log;
  for (std::size_t b = 0; b < log.t_end_s.size(); ++b) det.add_block(log.t_end_s[b], log.means[b]);
  const std::uint64_t steps0 = log.steps;
  SectionRunResult r;
  while (!det.done()) {
    for (; log.block_steps < steps_per_block; ++log.block_steps) {
      if (stop_requested() || sys.time_s() >= o.stop_at_s) [[unlikely]]
        throw run_stopped(sys.time_s(), o.checkpoint ? o.checkpoint(sys) : std::string());
      if (o.contacts) o.contacts->before_step(sys);
      sys.step();
      ++log.steps;
      if (o.contacts) o.contacts->after_step(sys);
      const WallLoad& ld = sys.wall_load(o.screw_wall);
      log.torque_sum += ld.axial_torque_N_m;
      log.power_sum += ld.power_W;
      log.force_sum += ld.force_N;
      // Q from the axial momentum, sampled: it changes slowly against the timestep.
      if (log.block_steps % o.sample_every_steps == 0) log.flow_sum += sys.momentum(o.axis) / o.section_length_m;
    }
    const double samples = static_cast<double>((steps_per_block + o.sample_every_steps - 1) / o.sample_every_steps);
    const double inv = 1.0 / static_cast<double>(steps_per_block);
    const double q = log.flow_sum / samples, tq = log.torque_sum * inv;
    const Vec3 f = log.force_sum * inv;
    std::vector<double> means{q, tq, log.power_sum * inv};
    log.block_steps = 0;
    log.flow_sum = log.torque_sum = log.power_sum = 0.0;
    log.force_sum = Vec3{};
    det.add_block(sys.time_s(), means);
    log.t_end_s.push_back(sys.time_s());
    log.means.push_back(means);
    // The force on the screw is reported, not tested for steady state.
    means.insert(means.end(), {f.x, f.y, f.z});
    if (o.on_block) o.on_block(sys, sys.time_s(), means, det.settled());
    if (o.checkpoint_every_s > 0.0 && o.checkpoint && !det.done() && sys.time_s() >= log.next_checkpoint_s - 0.5 * dt) {
      while (log.next_checkpoint_s < sys.time_s() + 0.5 * dt) log.next_checkpoint_s += o.checkpoint_every_s;
      (void)o.checkpoint(sys);
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || det.done()) {
      next_progress = el + o.progress_every_s;
      progress << o.label << std::fixed << std::setprecision(2) << "t = " << sys.time_s() << " s ("
               << (det.settled() ? "measure" : "warm-up") << ")  elapsed " << std::setprecision(0) << el << " s  "
               << std::setprecision(2) << np * static_cast<double>(log.steps - steps0) / std::max(el, 1e-9) / 1e6
               << " M particle-steps/s  Q " << std::setprecision(3) << kg_s_to_tph(q) << " t/h  torque " << tq
               << " N m\n"
               << std::defaultfloat << std::flush;
    }
  }
  r.steady = det.result();
  r.steps = log.steps - steps0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.particle_steps_per_s = np * static_cast<double>(r.steps) / std::max(r.wall_s, 1e-9);
  return r;
}

}  // namespace auger::dem
