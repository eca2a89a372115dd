#pragma once
/// The live comparison: frames in, aligned samples with predictions, residuals and the
/// suggested speed out, plus events (bus errors, residuals out of band, configuration).
///
/// Alignment: samples lie on a grid of `sample_period_s` in frame time; each holds the latest
/// value of every role (zero-order hold; a value older than `stale_s` is missing). The weighed
/// flow reaches the scale `flow_delay_s` after the screw moved it, so the flow prediction uses
/// the speed of `flow_delay_s` before; power uses the present speed. Residual = measured minus
/// predicted (stored raw). The alarm follows the estimator core's residual monitor
/// (auger/estimator/residual_monitor.hpp, the firmware's rule too), one per residual and one
/// step per sample: a first-order filter of time constant `smoothing_s` that starts from 0, and
/// an event once the smoothed residual has been outside its band for `band_hold_s`, counted
/// from the first sample outside it, and another when it comes back.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/residual_monitor.hpp"
#include "auger/estimator/suggest.hpp"
#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/decoder.hpp"
#include "auger/logger/can/frame.hpp"
#include "auger/logger/plant/plant.hpp"
#include "auger/logger/store/store.hpp"

namespace auger::logger {

/// One role (speed, power, ...) bound to a DBC signal, with its unit's factor to the role's
/// internal unit (SI; hours stay in hours, the hopper level is 0..1).
struct RoleBinding {
  const DbcMessage* message = nullptr;
  int signal = -1;
  double to_internal = 1.0;
  bool bound() const { return message != nullptr; }
};

enum class Role : std::uint8_t { kSpeed, kPower, kTorque, kFlow, kHopperLevel, kHours, kCount };

struct SignalRoles {
  RoleBinding role[static_cast<std::size_t>(Role::kCount)];
  RoleBinding suggestion;  ///< the signal that carries the suggested speed, when configured
};

/// Finds the plant's signals in the DBC and checks their units. Throws PlantError naming the
/// plant file, its line and the signal ("plant.toml:14: signals.speed: DBC signal X has unit
/// 'V', expected rpm, rad/s or Hz").
SignalRoles resolve_roles(const PlantConfig& plant, const DbcDatabase& dbc);

/// Turns error frames into bus events (class words decoded) and tracks the bus state.
class BusWatcher {
 public:
  /// True when `frame` is an error frame; then `event` is filled.
  bool on_frame(const CanFrame& frame, Event* event);
  std::size_t error_frames() const { return error_frames_; }
  bool bus_off() const { return bus_off_; }

 private:
  std::size_t error_frames_ = 0;
  bool bus_off_ = false;
};

struct MonitorCounters {
  std::size_t frames = 0;
  std::size_t decoded_frames = 0;   ///< frames of a DBC message
  std::size_t unknown_ids = 0;      ///< data frames with an id the DBC does not have
  std::size_t wrong_length = 0;     ///< frames shorter or longer than the DBC message
  std::size_t cut_off_signals = 0;  ///< role signals missing because the frame was short
  std::size_t bad_values = 0;       ///< role values that were NaN, infinite or outside [min, max]
  std::size_t samples = 0;
  std::size_t events = 0;
  /// Frames whose time stamp leapt ahead of the record (by more than stale_s) while the frames
  /// after them went on from before the leap: a bad clock, not a gap; left out, with an event.
  std::size_t time_outliers = 0;
};

class Monitor {
 public:
  /// The estimator (and its table) must outlive the monitor. Throws PlantError on a plant file
  /// that does not fit the DBC.
  Monitor(const PlantConfig& plant, const DbcDatabase& dbc, const Estimator& estimator);

  /// Feeds one frame in arrival order; appends finished samples and events. A frame more than
  /// stale_s ahead of the last one is held until the next frame tells a gap in the record (the
  /// next frame follows it: both are used) from a wrong time stamp (the next frame goes on from
  /// before: the held frame is left out, counted in time_outliers and reported as an event).
  void on_frame(const CanFrame& frame, std::vector<Sample>* samples, std::vector<Event>* events);

  /// The suggestion for the required flow at the latest hopper level and hours.
  const SpeedSuggestion& suggestion() const { return suggestion_; }
  /// Status of the last suggestion (kOk, or kUnreachable with the most flow it can give).
  Status suggestion_status() const { return suggestion_status_; }
  /// Recomputes the suggestion now. Returns true when the speed changed by more than 0.1 rpm.
  bool update_suggestion(double hopper_level, double hours, double t_s);

  /// The suggested speed as a CAN frame of the configured DBC message (other signals zero).
  /// False when no suggestion signal is configured.
  bool suggestion_frame(double t_s, CanFrame* out) const;

  /// Predicted flow (kg/s) and power (W) at a speed, with the plant's length correction.
  bool predict(double speed_rad_s, double hopper_level, double hours, double t_s,
               double* flow_kg_s, double* power_W) const;

  const MonitorCounters& counters() const { return counters_; }
  const SignalRoles& roles() const { return roles_; }
  /// Smoothed residuals of the last sample (kg/s, W); NaN before the first residual.
  double smoothed_flow_residual_kg_s() const { return q_filter_.value; }
  double smoothed_power_residual_W() const { return p_filter_.value; }
  /// Power factor applied for a plant length different from the table's (1 when equal).
  double length_factor() const { return length_factor_; }

 private:
  struct Latest {
    double value = kNaN;
    double t_s = -1e300;
  };

  void process(const CanFrame& frame, std::vector<Sample>* samples, std::vector<Event>* events);
  void emit_sample(double t_s, std::vector<Sample>* samples, std::vector<Event>* events);
  void watch_band(BandTimer* band, double t_s, double dt_s, double smoothed, double limit,
                  const char* what, const char* unit, double to_unit, std::vector<Event>* events);
  double fresh(const Latest& v, double t_s) const;

  PlantConfig plant_;
  const DbcDatabase& dbc_;
  const Estimator& estimator_;
  SignalRoles roles_;
  Latest latest_[static_cast<std::size_t>(Role::kCount)];
  std::vector<DecodedSignal> decoded_;
  std::deque<std::pair<double, double>> speed_history_;  // (t_s, speed_rad_s) on the sample grid
  bool clock_started_ = false;
  long long next_sample_index_ = 0;
  double last_frame_s_ = 0.0;
  bool have_held_ = false;
  CanFrame held_;  // a frame that leapt ahead, until the next one says what it was
  double last_suggest_s_ = -1e300;
  ResidualSmoother q_filter_, p_filter_;
  BandTimer q_band_, p_band_;
  double last_sample_s_ = kNaN;  // the previous sample's time: a step of the residual monitor
  SpeedSuggestion suggestion_;
  Status suggestion_status_ = Status::kBadArgument;
  double length_factor_ = 1.0;
  MonitorCounters counters_;
  // The model's scale_lag (nullptr: none): the predicted flow runs through it in place of the
  // plant's flow_delay_s, as the diagnosis fitted it and the firmware applies it.
  const Effect* lag_effect_ = nullptr;
  LagFilter lag_;
  bool lag_started_ = false;
  double lag_fed_s_ = 0.0, lag_out_tph_ = kNaN;
};

}  // namespace auger::logger
