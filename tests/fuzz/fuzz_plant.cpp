// libFuzzer target: the plant file reader. Any input must give a PlantConfig within the
// documented limits or a PlantError; anything else (another exception, a crash) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "auger/logger/plant/plant.hpp"

// Inputs the reader accepted: the seed test checks that the target does more than reject.
std::size_t auger_fuzz_accepted = 0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auger::logger::PlantConfig c = auger::logger::parse_plant(text, "fuzz/plant.toml");
    using namespace auger::logger;
    if (!(c.sample_period_s >= kMinSamplePeriod_s && c.sample_period_s <= kMaxPlantTime_s)) std::abort();
    if (!(c.stale_s >= c.sample_period_s && c.stale_s / c.sample_period_s <= kMaxSamplesPerGap)) std::abort();
    if (!(c.flow_delay_s >= 0.0 && c.flow_delay_s / c.sample_period_s <= kMaxDelaySamples)) std::abort();
    if (!std::isfinite(c.outer_diameter_m) || !std::isfinite(c.max_speed_rad_s)) std::abort();
    ++auger_fuzz_accepted;
  } catch (const auger::logger::PlantError&) {
  }
  return 0;
}
