#pragma once
// The periodic-section runner's own state in a checkpoint's user bytes: what the pour did,
// when the run began, how long its series CSV was, the fill and velocity sums and the
// section run's blocks. With the engine's state it continues a stopped run (a cross-check or
// sweep case longer than a session).
#include <cstdint>
#include <string>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/scenario/section_run.hpp"
#include "auger/dem/measure/velocity_field.hpp"

namespace auger::dem {

struct SectionCheckpoint {
  PourReport pour;
  double start_s = 0.0;          ///< simulated time when the screw started (the pour's end), s
  std::uint64_t csv_bytes = 0;   ///< length of the series CSV when the checkpoint was written
  SectionRunLog log;
};

/// The user bytes of a checkpoint: `ck` and the sums of `fill` and `vel`.
std::string save_section_checkpoint(const SectionCheckpoint& ck, const FillProfile& fill, const VelocityField& vel);
/// Reads what save_section_checkpoint wrote and sets the sums of `fill` and `vel` back. Throws
/// std::runtime_error naming `file` when the bytes are not a periodic section's or do not fit
/// these profiles (another scenario's checkpoint).
SectionCheckpoint load_section_checkpoint(const std::string& bytes, const std::string& file, FillProfile& fill,
                                          VelocityField& vel);

}  // namespace auger::dem
