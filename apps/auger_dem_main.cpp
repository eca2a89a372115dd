// auger-dem: the workstation DEM simulator. Thin: every subcommand registers itself (apps/dem_*_cmd)
// and calls auger::dem; here only the exit status of what they throw (dem_exit.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "auger_dem_version.h"
#include "dem_calibrate_cmd.hpp"
#include "dem_calibrate_conveyor_cmd.hpp"
#include "dem_commands.hpp"
#include "dem_contacts_cmd.hpp"
#include "dem_exit.hpp"
#include "dem_mesh_cmd.hpp"

int main(int argc, char** argv) {
  CLI::App app{"auger-dem: DEM simulation of screw conveyors"};
  app.set_version_flag("--version", AUGER_DEM_VERSION);
  app.require_subcommand(1);
  app.footer(auger::dem_cli::exit_status_help());
  auger::dem_cli::register_bench_command(app);
  auger::dem_cli::register_run_command(app);
  auger::dem_cli::register_sweep_command(app);
  auger::dem_cli::register_export_commands(app);
  auger::dem_cli::register_series_command(app);
  auger::dem_cli::register_check_command(app);
  // Commands with their own option classes; each object outlives the parse that runs it.
  const auger::dem_cli::MeshCommand mesh(app);
  const auger::dem_cli::CalibrateCommand calibrate(app);
  const auger::dem_cli::CalibrateConveyorCommand calibrate_conveyor(app);
  const auger::dem_cli::ContactsCommand contacts(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with 0; a bad option is bad input, like a bad key in a file.
    return app.exit(e) == 0 ? 0 : auger::dem_cli::kExitBadInput;
  } catch (const auger::cli::CommandExit& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auger-dem: %s\n", e.what());
    return auger::dem_cli::exit_status(e);
  }
  return 0;
}
