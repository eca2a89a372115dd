#pragma once
/// Load bench of the plant page (not a timed test): the sample log replayed at full speed
/// through the live path (socket pair -> recvmsg -> pipeline -> SQLite) with the page's server
/// on the logger's io_context, once without clients and once with many concurrent stream and
/// API clients (some of which never read) on the loopback, bounded in count and time; and once
/// without the server, for reference. Prints ingest frames/s and frames lost for each run.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace auger::logger::web {

struct WebBenchOptions {
  std::string log = "logger/sample/conveyor.log";
  std::string plant = "logger/sample/plant.toml";
  std::string db = "web-bench.sqlite";  ///< scratch database (replaced)
  std::size_t frames = 1000000;         ///< frames per run (the log repeats, later in time)
  std::size_t stream_clients = 48;      ///< SSE clients that read
  std::size_t slow_clients = 8;         ///< SSE clients that never read
  std::size_t api_clients = 16;         ///< clients asking /api/samples, /api/status, /api/events in a loop
  double max_seconds = 60.0;            ///< a run stops after this much wall time
};

struct WebBenchRun {
  bool server = false;  ///< the page server ran on the logger's io_context
  std::size_t clients = 0;
  std::size_t frames_sent = 0;
  std::uint64_t frames_stored = 0;
  std::uint64_t frames_lost = 0;
  double seconds = 0.0;
  double frames_per_s = 0.0;
  std::uint64_t api_responses = 0, api_errors = 0;
  std::uint64_t stream_events = 0;    ///< "event:" lines the reading clients received
  std::uint64_t stream_dropped = 0;   ///< slow clients the server disconnected
  std::uint64_t refused = 0;          ///< connections over the limit (503)
  bool timed_out = false;
};

/// Runs the bench without the page server, with it and no clients, then with the clients.
/// Throws on setup errors.
std::vector<WebBenchRun> run_web_bench(const WebBenchOptions& options);
void print_web_bench(const std::vector<WebBenchRun>& runs, std::ostream& out);

}  // namespace auger::logger::web
