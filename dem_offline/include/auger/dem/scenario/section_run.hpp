#pragma once
/// Runs a periodic screw section until its flow and torque are steady and measured: the loop
/// that `auger-dem sweep` case runners and `auger-dem run` share.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "auger/dem/measure/contact_census.hpp"
#include "auger/dem/measure/steady_state.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

class ByteReader;
class ByteWriter;

/// What a section run has fed its steady-state detector so far. A restarted run replays it
/// into a new detector (the detector is a function of its blocks), so the run goes on as if
/// it had never stopped.
struct SectionRunLog {
  std::vector<double> t_end_s;             ///< end time of each block, s
  std::vector<std::vector<double>> means;  ///< each block's detector channels (SectionChannel order)
  std::uint64_t steps = 0;                 ///< steps run so far
  double next_checkpoint_s = 0.0;          ///< simulated time of the next checkpoint, s
  /// The block under way when a stop request came: its steps and sums so far.
  std::uint64_t block_steps = 0;
  double flow_sum = 0.0, torque_sum = 0.0, power_sum = 0.0;
  Vec3 force_sum;

  void save(ByteWriter& w) const;
  /// Reads what save() wrote; throws std::runtime_error (the reader's file and offset) when it
  /// is short or its blocks do not have `channels` channels.
  void load(ByteReader& r, std::size_t channels);
};

struct SectionRunOptions {
  double section_length_m = 0.0;        ///< periodic length: Q = sum m v_axis / this
  int axis = 0;                         ///< the conveying axis
  std::size_t screw_wall = 0;           ///< the wall whose torque and power are measured
  std::uint64_t sample_every_steps = 10;
  SteadyStateOptions steady;
  std::string label;                    ///< prefix of progress lines
  double progress_every_s = 10.0;       ///< wall-clock seconds between progress lines
  /// Called after each block with the system, the block's end time (s), its channel means
  /// (SectionChannel order, then the block's mean force of the particles on the screw, x y z
  /// in N) and whether the detector has found the onset: time series, fill profiles and
  /// velocity fields are sampled here.
  std::function<void(System&, double t_end_s, const std::vector<double>& means, bool settled)> on_block;
  WallContactDump* contacts = nullptr;  ///< the screw's contacts, written at its sample steps
  /// In and out: the blocks so far (replayed when not empty: a restart) and the ones run now.
  /// nullptr: a log of the call's own.
  SectionRunLog* log = nullptr;
  /// Called after the block that reaches log->next_checkpoint_s (then advanced by
  /// checkpoint_every_s; 0: never) while the run goes on, and at the step where a stop is
  /// requested (run_stop.hpp): the caller writes its checkpoint and returns the file's name.
  double checkpoint_every_s = 0.0;
  std::function<std::string(System&)> checkpoint;
  /// Stop as on a request (checkpoint, RunStopped) at the first step at or past this simulated
  /// time: a run split on purpose (`auger-dem run --stop-at-s`).
  double stop_at_s = std::numeric_limits<double>::infinity();
};

/// Channels of the steady-state detector, in this order.
enum SectionChannel : std::size_t { kFlow = 0, kTorque = 1, kPower = 2, kSectionChannels = 3 };

struct SectionRunResult {
  SteadyStateResult steady;     ///< channels: flow kg/s, torque N m (rolling included), power W
  std::uint64_t steps = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
};

/// Steps `sys` in blocks of options.steady.block_s until the detector is done, printing
/// progress (simulated time, phase, elapsed, particle-steps/s, Q, torque) to `progress`.
/// Throws RunStopped (run_stop.hpp) after the checkpoint when a stop is requested.
SectionRunResult run_section_to_steady_state(System& sys, const SectionRunOptions& options, std::ostream& progress);

}  // namespace auger::dem
