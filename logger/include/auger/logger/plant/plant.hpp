#pragma once
/// The plant file (TOML): which DBC signals carry the speed, the power (or the torque), the
/// weighed flow, the hopper level and the operating hours; the conveyor's geometry; the table
/// (or extended model); the required flow and the speed limits; the monitor's settings.
/// Relative paths are relative to the plant file. See docs/logger.md for an example.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace auger::logger {

class PlantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "Message.Signal" of the DBC, with the line of the plant file that named it.
struct SignalRef {
  std::string message;
  std::string signal;
  std::size_t line = 0;
  bool empty() const { return message.empty(); }
  std::string text() const { return message + "." + signal; }
};

/// Limits of the plant file's times (s), checked when it is read: they size the sample grid,
/// the monitor's speed history and what a replay holds in memory (docs/logger.md).
constexpr double kMinSamplePeriod_s = 1e-3;   ///< sample_period_s, stale_s, period_s at least
constexpr double kMaxPlantTime_s = 3600.0;    ///< every time key at most
constexpr double kMaxStale_s = 3600.0;        ///< stale_s at most
constexpr double kMaxSamplesPerGap = 1e5;     ///< stale_s / sample_period_s at most
constexpr double kMaxDelaySamples = 1e6;      ///< flow_delay_s / sample_period_s at most

struct PlantConfig {
  std::string path;        ///< the plant file, for messages
  std::string name;
  std::string dbc_path;    ///< resolved against the plant file's folder; may be empty
  std::string table_path;  ///< resolved likewise
  double outer_diameter_m = 0.0;
  double shaft_diameter_m = 0.0;
  double pitch_m = 0.0;
  double length_m = 0.0;   ///< 0 when not given: the table's own length is used
  double required_flow_kg_s = 0.0;
  double min_speed_rad_s = 0.0;
  double max_speed_rad_s = 0.0;

  SignalRef speed, power, torque, flow, hopper_level, hours;

  double sample_period_s = 0.1;  ///< period of the aligned samples
  double flow_delay_s = 0.0;     ///< transport delay from the screw to the scale
  double smoothing_s = 2.0;      ///< time constant of the residual filter
  double flow_band_kg_s = 0.0;   ///< |smoothed Q residual| allowed; 0: no alarm
  double power_band_W = 0.0;     ///< |smoothed P residual| allowed; 0: no alarm
  double band_hold_s = 5.0;      ///< how long out of band, from the first sample out, before an event
  double stale_s = 2.0;          ///< a signal older than this is missing

  bool send_suggestion = false;  ///< publish the suggested speed as a CAN frame
  SignalRef suggestion_signal;   ///< the DBC signal that carries it
  double suggestion_period_s = 1.0;
};

/// Parses plant TOML text; `path` is used for messages and to resolve relative paths.
/// Throws PlantError "file:line: key: what".
PlantConfig parse_plant(const std::string& text, const std::string& path);
/// Reads and parses a plant file. Throws PlantError.
PlantConfig load_plant(const std::string& path);

}  // namespace auger::logger
