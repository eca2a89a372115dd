#pragma once
// The `auger-dem` subcommands without options of their own class: each registers itself on the
// CLI11 app with a callback that parses, calls auger::dem and prints. A command that must end
// with another status throws auger::cli::CommandExit; a stopped run throws RunStopped (status 3);
// the library's typed errors give their statuses in main (dem_exit.hpp).
#include <CLI/CLI.hpp>

#include "command_exit.hpp"

namespace auger::dem_cli {

void register_bench_command(CLI::App& app);   // bench: REF-160 particle-steps per second
void register_run_command(CLI::App& app);     // run: a scenario file of any kind
void register_sweep_command(CLI::App& app);   // sweep: a grid of cases into a table, sharded or over MPI
void register_export_commands(CLI::App& app); // export liggghts: the same case as a LIGGGHTS deck
void register_series_command(CLI::App& app);  // series: block and batch means of a time series
void register_check_command(CLI::App& app);   // check: scenario files read, faults reported

}  // namespace auger::dem_cli
