#pragma once
/// The shipped sample (logger/sample/): a DBC, a plant file, a table and a candump log of a
/// screw conveyor running through speed steps, generated from the table with documented
/// effects, so that `auger replay` has something real-looking to chew on.
///
/// What the log contains (the "truth" a diagnosis should find):
///   - speed: steps through `steps_rpm`, each `step_s` long, the drive following with a
///     first-order lag of `drive_lag_s`;
///   - power: drive_losses, P = P_table(n) L/L_table / eta + P0_kW, plus noise;
///   - flow: scale_lag, the table's flow at the speed of `tau_s` before, through a first-order
///     filter of `T_s`, plus noise;
///   - hopper level 0..1 and operating hours on two multiplexer pages of one message;
///   - two error frames (an error-warning and the return to error-active).
#include <cstdint>
#include <string>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/table.hpp"

namespace auger::logger {

struct SampleSpec {
  double D_mm = 160.0, d_mm = 60.0, s_mm = 160.0, L_m = 4.0;
  /// Speed steps; empty: 15, 40, 65, 90, 50 % of the table's speed range.
  std::vector<double> steps_rpm;
  double step_s = 30.0;
  double drive_lag_s = 0.5;
  double drive_period_s = 0.05, scale_period_s = 0.1, hopper_period_s = 0.5;
  double eta = 0.85, P0_kW = 0.25;  ///< drive_losses
  double tau_s = 3.0, T_s = 1.0;    ///< scale_lag
  double noise_Q_tph = 0.02, noise_P_kW = 0.01;
  double required_flow_tph = 0.0;  ///< 0: the table's flow at 70 % of its speed range, rounded
  double min_speed_rpm = 0.0, max_speed_rpm = 0.0;  ///< 0: the table's speed range
  double start_time_s = 1765000000.0;
  std::uint32_t seed = 20260101;
};

struct SampleFiles {
  std::string dbc;         ///< conveyor.dbc
  std::string plant_toml;  ///< plant.toml
  std::string candump;     ///< conveyor.log
  std::size_t frames = 0;
};

/// A synthetic table of one screw over speed (D, d, s fixed; n 10..150 rpm) from the basic
/// volumetric method with a fill that falls with speed, Q = rho phi(n) (pi/4)(D^2-d^2) s n/60,
/// and the material's progress resistance P = Q L g lambda plus an agitation term c n^2.
/// Documented in its metadata; used when no shipped table is given.
Table make_sample_table(const SampleSpec& spec);

/// Generates the DBC, the plant file (pointing at `table_path_in_plant`, relative to the
/// plant file) and the candump log from `estimator` (which must hold the table the plant
/// names). Deterministic for a given spec (own normal deviates on std::mt19937).
SampleFiles make_sample(const Estimator& estimator, const SampleSpec& spec,
                        const std::string& table_path_in_plant);

/// Writes make_sample's files into `folder` (conveyor.dbc, plant.toml, conveyor.log, and the
/// table as sample_table.augtab when `table_path` is empty). Throws on I/O errors.
/// An existing file that differs from what would be written is refused (std::runtime_error
/// naming it) unless `force`: an edited plant file is not lost to a second sample-plant.
SampleFiles write_sample(const std::string& folder, const std::string& table_path, const SampleSpec& spec,
                         bool force = false);

}  // namespace auger::logger
