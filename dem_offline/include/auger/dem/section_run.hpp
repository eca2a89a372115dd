#pragma once
/// Runs a periodic screw section until its flow and torque are steady and measured: the loop
/// that `auger-dem sweep` case runners and `auger-dem run` share.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "auger/dem/contact_census.hpp"
#include "auger/dem/steady_state.hpp"
#include "auger/dem/system.hpp"

namespace auger::dem {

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
SectionRunResult run_section_to_steady_state(System& sys, const SectionRunOptions& options, std::ostream& progress);

}  // namespace auger::dem
