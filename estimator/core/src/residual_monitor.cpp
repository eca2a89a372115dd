// The residual monitor (residual_monitor.hpp): the first-order smoothing of a residual and the
// out-of-band timer that the firmware and the logger's monitor share. No heap: the controller
// runs it every cycle.
#include "auger/estimator/residual_monitor.hpp"

#include <cmath>
#include <cstring>

namespace auger {
namespace {

// The longest step the timer counts, s (3e4 years): dt_s * 1e6 then fits a uint64_t.
constexpr double kLongestStep_s = 1e12;

// By the exponent bits: on a controller without a double FPU two integer operations, not a
// library call.
bool is_finite(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7FF0000000000000ull) != 0x7FF0000000000000ull;
}

// A step of time: positive and finite (dt <= 0, NaN or infinite: no time passed).
bool time_passed(double dt_s) { return dt_s > 0.0 && is_finite(dt_s); }

// dt_s in whole microseconds, rounded to the nearest; 0 when no time passed.
std::uint64_t whole_us(double dt_s) {
  if (!time_passed(dt_s)) return 0u;
  if (dt_s >= kLongestStep_s) return static_cast<std::uint64_t>(kLongestStep_s * 1e6);
  return static_cast<std::uint64_t>(dt_s * 1e6 + 0.5);
}

}  // namespace

double smoothing_weight(double dt_s, double time_constant_s) {
  if (!(time_constant_s > 0.0)) return 1.0;
  if (!time_passed(dt_s)) return 0.0;
  // Exact discretisation of dr_s/dt = (r - r_s) / T for r held over the step.
  return 1.0 - std::exp(-dt_s / time_constant_s);
}

void ResidualSmoother::step(double residual, double weight) {
  if (!is_finite(residual)) return;
  if (weight >= 1.0) {
    value = residual;
    return;
  }
  const double from = value_or_zero();
  value = weight > 0.0 ? from + weight * (residual - from) : from;
}

bool outside_band(double smoothed, double band) { return band > 0.0 && std::fabs(smoothed) > band; }

BandState BandTimer::step(bool outside_now, double dt_s, double hold_s) {
  if (!outside_now) {
    out_us_plus_1 = 0u;
  } else if (out_us_plus_1 == 0u) {
    out_us_plus_1 = 1u;  // the first step out of band: out for 0 s so far
  } else {
    const std::uint64_t add = whole_us(dt_s);
    const std::uint64_t room = std::numeric_limits<std::uint64_t>::max() - out_us_plus_1;
    out_us_plus_1 = add > room ? std::numeric_limits<std::uint64_t>::max() : out_us_plus_1 + add;
  }
  return state(hold_s);
}

}  // namespace auger
