// libFuzzer target: the measured-data CSV reader. Any input must give a record of finite,
// time-ordered samples or a MeasuredError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "auger/diagnosis/measured.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auger::diagnosis::MeasuredRecord r = auger::diagnosis::parse_measured_csv(text, "fuzz.csv");
    if (r.size() == 0) std::abort();
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r.t_s[i]) || !std::isfinite(r.n_rpm[i]) || !std::isfinite(r.P_kW[i]) || !std::isfinite(r.Q_tph[i]))
        std::abort();
      if (i > 0 && r.t_s[i] < r.t_s[i - 1]) std::abort();
    }
  } catch (const auger::diagnosis::MeasuredError&) {
  }
  return 0;
}
