#pragma once
/// A stop request for long runs: SIGINT or SIGTERM (a session that ends, a Ctrl-C) makes a run
/// write its checkpoint at the next step it can and stop, instead of losing what it ran. The
/// section runs (`periodic_section`, its sweep cases) and the REF-160 runner check it; a run
/// without a checkpoint file just stops. A second signal more than a second after the first ends
/// the process at once (one within a second is the same request, sent to the process and its group).
#include <stdexcept>
#include <string>

namespace auger::dem {

/// Thrown by a run that stopped on request; what() says where it stopped and how to go on.
struct RunStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Installs the SIGINT and SIGTERM handlers that call request_stop(). For programs (auger-dem).
void install_stop_signals();
/// Asks the running loops to stop (async-signal-safe).
void request_stop();
/// Whether a stop was asked for.
bool stop_requested();
/// Forgets a request (tests, and a program that runs again after a stop).
void clear_stop();

/// The RunStopped a loop throws at simulated time t_s: with the checkpoint it wrote (empty:
/// none was asked for) and the command that continues.
RunStopped run_stopped(double t_s, const std::string& checkpoint);

}  // namespace auger::dem
