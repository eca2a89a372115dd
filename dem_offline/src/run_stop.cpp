// The stop request of run_stop.hpp: a flag that a signal handler may set.
#include "auger/dem/run_stop.hpp"

#include <csignal>
#include <sstream>

namespace auger::dem {

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop = 1;
  std::signal(sig, SIG_DFL);  // a second signal ends the process
}

}  // namespace

void install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

void request_stop() { g_stop = 1; }
bool stop_requested() { return g_stop != 0; }
void clear_stop() { g_stop = 0; }

RunStopped run_stopped(double t_s, const std::string& checkpoint) {
  std::ostringstream os;
  os << "stopped on request at t = " << t_s << " s; ";
  if (checkpoint.empty())
    os << "no checkpoint was asked for (--checkpoint FILE), so the run cannot be continued";
  else
    os << "checkpoint " << checkpoint << " written: continue with the same command and --restart " << checkpoint;
  return RunStopped(os.str());
}

}  // namespace auger::dem
