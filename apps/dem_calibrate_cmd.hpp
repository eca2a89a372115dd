#pragma once
// `auger-dem calibrate [options]`: searches the particle-particle rolling resistance and sliding
// friction of the sphere model for a measured angle of repose with the heap test, measures the
// bulk density in a container fill, and reports fitted values, residuals and what the paper's
// Table 3 values give (auger/dem/calibration/calibrate.hpp). Progress on standard error, a table on out.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <ostream>
#include <string>

namespace auger::dem_cli {

class CalibrateCommand {
 public:
  /// Adds the `calibrate` subcommand to app, run by its callback; the object must outlive app's parsing.
  explicit CalibrateCommand(CLI::App& app);
  CalibrateCommand(const CalibrateCommand&) = delete;
  CalibrateCommand& operator=(const CalibrateCommand&) = delete;

  /// Runs the calibration and writes the table, the JSON and the report. Throws
  /// std::invalid_argument naming the option for a bad value, std::runtime_error when a file
  /// cannot be written or a run fails.
  void run(std::ostream& out, std::ostream& progress) const;

 private:
  CLI::App* sub_ = nullptr;
  double angle_deg_ = 35.9, bulk_density_ = 1050.0, wall_friction_ = 0.52, wall_rolling_ = 0.01;
  double particle_density_ = 1675.0, tolerance_deg_ = 1.0;
  double friction_ = 0.5, friction_min_ = 0.1, friction_max_ = 1.0, rolling_min_ = 0.0, rolling_max_ = 0.5;
  std::size_t particles_ = 1000, fill_particles_ = 1500, budget_ = 8, seeds_ = 1, grid_ = 3;
  unsigned seed_ = 1;
  int threads_ = 1;
  std::string json_, report_, angle_measure_ = "cone", floor_ = "bed";
  bool no_table3_ = false;
};

}  // namespace auger::dem_cli
