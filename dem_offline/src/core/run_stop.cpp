// The stop request of run_stop.hpp: a flag that a signal handler may set.
#include "auger/dem/core/run_stop.hpp"

#include <csignal>
#include <ctime>
#include <sstream>

namespace auger::dem {

namespace {

volatile std::sig_atomic_t g_stop = 0;
// When the first signal came (CLOCK_MONOTONIC, whole seconds and nanoseconds).
volatile std::sig_atomic_t g_first_s = 0;
volatile std::sig_atomic_t g_first_ns = 0;

// One request often arrives twice: `timeout` signals its child and then the child's process
// group, and a terminal's Ctrl-C reaches every process of the group. So a repeat within a
// second is the same request; a later one ends the process at once.
constexpr long kRepeatWindowNs = 1'000'000'000;

extern "C" void on_stop_signal(int sig) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe (POSIX)
  if (g_stop == 0) {
    g_first_s = static_cast<std::sig_atomic_t>(now.tv_sec);
    g_first_ns = static_cast<std::sig_atomic_t>(now.tv_nsec);
    g_stop = 1;
    return;
  }
  const long since_ns = (static_cast<long>(now.tv_sec) - g_first_s) * 1'000'000'000L +
                        (static_cast<long>(now.tv_nsec) - g_first_ns);
  if (since_ns < kRepeatWindowNs) return;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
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
