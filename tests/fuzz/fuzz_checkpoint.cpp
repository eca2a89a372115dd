// libFuzzer target: the DEM checkpoint reader: the file's frame (read_checkpoint_file), the
// system state (System::restore_checkpoint: engine, meshes, regions) and a periodic section's
// runner state in the user bytes (load_section_checkpoint). Any input must restore or be
// refused with std::runtime_error naming the file, never crash or allocate past its size. The
// two set-ups that the seeds were written from are in tests/fuzz/setup/.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/scenario/scenario_general.hpp"
#include "auger/dem/measure/velocity_field.hpp"
#include "auger/estimator/table_view.hpp"  // crc32_update: the CRC-32 of zlib, which the frame uses
#include "scenario/conveyor_toml.hpp"
#include "scenario/section_checkpoint.hpp"

#ifndef AUGER_FUZZ_SETUP_DIR
#error "AUGER_FUZZ_SETUP_DIR names the folder of the set-ups (tests/fuzz/setup)"
#endif

// Inputs restored into one of the set-ups: the seed test checks that the target does more than
// reject.
std::size_t auger_fuzz_accepted = 0;

namespace {

using namespace auger::dem;

constexpr std::size_t kFrameBytes = 8 + 4 + 4 + 8 + 4;  // magic, version, byte order, length, CRC

const GeneralScenario& general_setup() {
  static const GeneralScenario sc = load_general_scenario(AUGER_FUZZ_SETUP_DIR "/checkpoint_general.toml");
  return sc;
}

const PeriodicSectionSpec& section_setup() {
  static const PeriodicSectionSpec spec = [] {
    const std::string path = AUGER_FUZZ_SETUP_DIR "/checkpoint_section.toml";
    return periodic_section_from_file(toml::parse_file(path), path);
  }();
  return spec;
}

bool restore_general(const std::string& path) {
  GeneralSystem g = build_general_system(general_setup());
  (void)g.system->restore_checkpoint(path);
  return true;
}

// As run_periodic_section restores a run: the section, its spill outlet, the fill and velocity
// profiles (their bin counts are what the reader checks).
bool restore_section(const std::string& path) {
  const PeriodicSectionSpec& spec = section_setup();
  ConveyorSystem cs = make_periodic_section(spec);
  const double R = spec.geometry.trough_radius_m(), L = cs.section_length_m;
  if (spec.geometry.trough == ConveyorGeometry::Trough::kUTrough)
    cs.system->add_outlet({Region::box({-10, -10, -20}, {10, 10, -R - 0.05}), 1, false, "spill"});
  const ConveyorOutputs& out = spec.outputs;
  FillProfile fill({0, 0, 0}, {1, 0, 0}, L, std::max<std::size_t>(out.fill_bins, 1), L);
  VelocityField vel(0.0, spec.geometry.s_m, -R, R, -R, spec.geometry.side_height(), out.velocity_ny, out.velocity_nz, L);
  (void)load_section_checkpoint(cs.system->restore_checkpoint(path), path, fill, vel);
  return true;
}

// A refusal must name the file first.
void check_refusal(const std::runtime_error& e, const std::string& path) {
  if (std::string(e.what()).rfind(path, 0) != 0) std::abort();
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/auger-fuzz-checkpoint-" + std::to_string(getpid()) + ".ckpt";
  write_file(path, data, size);
  try {
    (void)read_checkpoint_file(path);
  } catch (const std::runtime_error& e) {
    check_refusal(e, path);
  }
  // A mutation almost never keeps the length and CRC right, which would stop every input at the
  // frame: the same bytes with both set right reach the payload readers behind it.
  if (size >= kFrameBytes) {
    std::string fixed(reinterpret_cast<const char*>(data), size);
    const std::uint64_t length = size - kFrameBytes;
    const std::uint32_t crc =
        auger::crc32_update(0, reinterpret_cast<const std::uint8_t*>(fixed.data()) + kFrameBytes, length);
    std::memcpy(&fixed[16], &length, sizeof length);
    std::memcpy(&fixed[24], &crc, sizeof crc);
    write_file(path, reinterpret_cast<const std::uint8_t*>(fixed.data()), fixed.size());
  }
  bool accepted = false;
  try {
    accepted = restore_general(path);
  } catch (const std::runtime_error& e) {
    check_refusal(e, path);
  }
  if (!accepted) {
    try {
      accepted = restore_section(path);
    } catch (const std::runtime_error& e) {
      check_refusal(e, path);
    }
  }
  if (accepted) ++auger_fuzz_accepted;
  std::remove(path.c_str());
  return 0;
}
