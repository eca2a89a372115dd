#pragma once
// The exit status of auger-dem for what a command threw: the kinds of auger/dem/errors.hpp, so
// that a script tells bad input from an I/O failure from an unstable run without reading the
// message. The statuses are listed in the program's --help and in docs/dem.md.
#include <exception>

#include "auger/dem/errors.hpp"
#include "auger/dem/core/run_stop.hpp"

namespace auger::dem_cli {

constexpr int kExitFailed = 1;    ///< anything else: a run that did not settle, an internal error
constexpr int kExitBadInput = 2;  ///< auger::dem::InputError (LimitError too), a bad option
constexpr int kExitStopped = 3;   ///< auger::dem::RunStopped: stopped on request, checkpoint written
constexpr int kExitUnstable = 4;  ///< auger::dem::UnstableRun
constexpr int kExitIo = 5;        ///< auger::dem::IoError

/// The status for `e`.
inline int exit_status(const std::exception& e) {
  if (dynamic_cast<const auger::dem::RunStopped*>(&e)) return kExitStopped;
  if (dynamic_cast<const auger::dem::InputError*>(&e)) return kExitBadInput;
  if (dynamic_cast<const auger::dem::UnstableRun*>(&e)) return kExitUnstable;
  if (dynamic_cast<const auger::dem::IoError*>(&e)) return kExitIo;
  return kExitFailed;
}

/// The statuses as the --help text lists them.
inline const char* exit_status_help() {
  return "Exit status: 0 done; 1 failed otherwise (a run that did not settle, an internal error); 2 bad input\n"
         "(a scenario, sweep, calibration, STL, checkpoint or start-state file or an option says something wrong\n"
         "or impossible, or beyond a limit); 3 stopped on request (SIGINT, SIGTERM, --stop-at-s) with its\n"
         "checkpoint; 4 the run went unstable (overlap or non-finite state); 5 a file could not be opened, read\n"
         "or written.";
}

}  // namespace auger::dem_cli
