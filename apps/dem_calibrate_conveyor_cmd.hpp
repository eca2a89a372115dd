#pragma once
// `auger-dem calibrate-conveyor FILE`: fits material keys of a periodic-section scenario to a
// conveyor's measured flow and power at several speeds, then runs the held-out checks at the
// best point (auger/dem/calibration/calibrate_conveyor.hpp). Progress on standard error, a table on out.
#include <CLI/CLI.hpp>

#include <ostream>
#include <string>

namespace auger::dem_cli {

class CalibrateConveyorCommand {
 public:
  /// Adds the `calibrate-conveyor` subcommand to app, run by its callback; the object must outlive app's parsing.
  explicit CalibrateConveyorCommand(CLI::App& app);
  CalibrateConveyorCommand(const CalibrateConveyorCommand&) = delete;
  CalibrateConveyorCommand& operator=(const CalibrateConveyorCommand&) = delete;

  /// Runs the calibration (resuming its journal) and writes the table and the JSON. Throws
  /// std::runtime_error naming the file for a bad calibration file or a failed run.
  void run(std::ostream& out, std::ostream& progress) const;

 private:
  CLI::App* sub_ = nullptr;
  std::string file_, journal_, json_;
  bool check_ = false;
};

}  // namespace auger::dem_cli
