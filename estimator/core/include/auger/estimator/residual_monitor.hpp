#pragma once
/// The residual monitor: the one rule by which the firmware (auger_fw_monitor_step) and the
/// logger's live comparison (auger::logger::Monitor) smooth a residual (measured minus
/// predicted) and time how long it stays out of its band. Plain data, no heap, no exceptions:
/// a controller keeps it in its auger_fw_t.
///
/// A step is one cycle of the firmware or one sample of the logger; dt_s is the time since the
/// previous step. The rule:
///  - Smoothing (ResidualSmoother): first order with time constant T, exact for a residual held
///    over the step: r_s += w (r - r_s), w = 1 - exp(-dt/T). A residual step r0 thus reads
///    r0 (1 - exp(-t/T)) at every step, whatever the step lengths.
///  - Before the first residual there is no value (NaN; the firmware reports 0). The first
///    residual continues from 0, as if plant and model had agreed until then. 0 is what the
///    band is about (a model that matches leaves 0), so a fault already there at start-up
///    shows, and alarms, exactly as late as the same fault arriving later; and the first
///    reading after a start, often a transient, weighs what any reading weighs instead of
///    standing alone for a whole time constant, where the band, sized for smoothed noise, would
///    meet it unsmoothed. (Starting at the first residual would flag a persistent offset a few
///    tenths of T sooner, at that cost.)
///  - A residual that is not finite (a reading missing) leaves the smoother as it was; the next
///    finite residual is smoothed over its own step only.
///  - dt_s <= 0 or not finite (NaN, infinite): no time passed: the value holds (T > 0) and the
///    timer stands.
///  - T = 0 (also T < 0 or NaN): no smoothing: the value is the latest finite residual.
///  - Band (outside_band): out of band when |r_s| > band; a band <= 0 is not checked, and no
///    value yet is in band.
///  - Timer (BandTimer): the out-of-band time counts from the first step out of band, which
///    counts 0; each further step out of band adds its dt. ALARM once that time reaches the
///    hold time (>=, so a hold of 0 alarms at the first step out of band). One step in band
///    resets it. Counting from that step, not from the step before it (somewhere in which the
///    residual crossed), means the alarm never fires before the residual has been seen out of
///    band for the whole hold time, whatever the step length: an excursion shorter than the
///    hold never alarms, and a long one alarms at most one step after crossing + hold.
/// The firmware watches its two residuals with one timer (out of band when either is: one state
/// per conveyor); the logger gives each of Q and P its own (separate events).
#include <cstdint>
#include <limits>

namespace auger {

/// The weight of a new residual in one smoothing step of dt_s with time constant T_s:
/// 1 - exp(-dt_s / T_s); 1 when T_s <= 0 or NaN (no smoothing); 0 when T_s > 0 and dt_s <= 0
/// or not finite (no time passed). One exp(); compute it once per step for all residuals.
double smoothing_weight(double dt_s, double time_constant_s);

/// First-order smoother of one residual (see the file comment). Trivially copyable; zeroed
/// storage behaves as a reset smoother except that has_value() is true.
struct ResidualSmoother {
  /// The smoothed residual; NaN until the first finite residual.
  double value = std::numeric_limits<double>::quiet_NaN();

  void reset() { value = std::numeric_limits<double>::quiet_NaN(); }
  bool has_value() const { return value == value; }
  /// The value, or 0 (where the smoothing starts) before the first residual.
  double value_or_zero() const { return has_value() ? value : 0.0; }
  /// One step with the weight of smoothing_weight(dt_s, T_s): a non-finite residual changes
  /// nothing; otherwise value = from + weight (residual - from), from = value or 0 before the
  /// first; weight >= 1 sets value = residual exactly, weight <= 0 or NaN holds.
  void step(double residual, double weight);
  /// The same, computing the weight.
  void step(double residual, double dt_s, double time_constant_s) {
    step(residual, smoothing_weight(dt_s, time_constant_s));
  }
};

/// True when a smoothed residual is out of its band: band > 0 and |smoothed| > band. A band
/// <= 0 (not checked) and a NaN value (no residual yet) are in band.
bool outside_band(double smoothed, double band);

/// What a band timer says after a step. The values are the firmware's
/// AUGER_FW_MON_OK, _OUT_OF_BAND and _ALARM.
enum class BandState : std::uint8_t { kInBand = 0, kOutOfBand = 1, kAlarm = 2 };

/// Out-of-band timer of one band (see the file comment). Counts whole microseconds, each dt
/// rounded to the nearest one, so that a long run of short steps adds up exactly (1000 steps
/// of 0.01 s make the 10 s of a 10 s hold, where a sum of doubles falls short of it); exact
/// for any step that is a whole number of microseconds. Saturates after 5e5 years.
/// Trivially copyable; zeroed storage is a timer in band.
struct BandTimer {
  /// 0: in band; n > 0: out of band for n - 1 microseconds (so that zeroed storage is in band).
  std::uint64_t out_us_plus_1 = 0;

  void reset() { out_us_plus_1 = 0; }
  bool outside() const { return out_us_plus_1 != 0; }
  /// Time out of band since the first step out of band, s (0 in band and at that step).
  double out_s() const {
    return out_us_plus_1 == 0 ? 0.0 : static_cast<double>(out_us_plus_1 - 1u) / 1e6;
  }
  /// kInBand, or kAlarm once out_s() >= hold_s (never for a NaN hold), else kOutOfBand.
  BandState state(double hold_s) const {
    if (out_us_plus_1 == 0) return BandState::kInBand;
    return out_s() >= hold_s ? BandState::kAlarm : BandState::kOutOfBand;
  }
  /// One step: in band resets; the first step out of band starts at 0; a further one adds dt_s
  /// (nothing for dt_s <= 0 or not finite). Returns state(hold_s) after the step. O(1).
  BandState step(bool outside_now, double dt_s, double hold_s);
};

}  // namespace auger
