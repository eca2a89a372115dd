// The checks of run_limits.hpp, for values that come from elsewhere than a TOML key (the
// command line, an automatic timestep).
#include "auger/dem/core/run_limits.hpp"

#include "auger/dem/errors.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace auger::dem {

void check_dt(double dt_s, const std::string& where) {
  if (dt_s == 0.0 || (dt_s >= kMinDt_s && dt_s <= kMaxDt_s)) return;
  std::ostringstream os;
  os << where << ": dt_s must be 0 (automatic) or within " << kMinDt_s << " .. " << kMaxDt_s << " s (is " << dt_s << ")";
  throw OverLimit<std::runtime_error>(os.str());
}

void check_threads(long long threads, const std::string& where) {
  if (threads >= 0 && threads <= kMaxThreads) return;
  throw OverLimit<std::runtime_error>(where + ": threads must be within 0 .. " + std::to_string(kMaxThreads) + " (is " +
                                      std::to_string(threads) + ")");
}

std::uint64_t run_steps(double seconds, double dt_s, const std::string& where) {
  const double steps = seconds / dt_s;
  if (std::isfinite(steps) && steps >= 0.0 && steps <= kMaxRunSteps) return static_cast<std::uint64_t>(std::llround(steps));
  std::ostringstream os;
  os << where << ": " << seconds << " s at a timestep of " << dt_s << " s is " << steps << " steps";
  if (!(steps >= 0.0)) {
    os << ": a run time must be 0 or more";
    throw BadInput<std::runtime_error>(os.str());
  }
  os << ", above the limit of " << kMaxRunSteps << " (weeks of CPU): shorten the run or lengthen dt_s";
  throw OverLimit<std::runtime_error>(os.str());
}

}  // namespace auger::dem
