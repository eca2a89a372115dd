#pragma once
/// The logger's benchmarks (run by `auger logger-bench`, not by the tests): candump parsing
/// speed, SQLite ingest speed with the count of frames lost, and the live descriptor path
/// (a socket pair carrying kernel frame structs into the store through the io_context).
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>

namespace auger::logger {

struct BenchResult {
  std::size_t frames = 0;
  double parse_s = 0.0, parse_frames_per_s = 0.0;
  std::size_t parse_bytes = 0;
  double ingest_s = 0.0, ingest_frames_per_s = 0.0;
  std::uint64_t ingest_stored = 0, ingest_lost = 0;
  double live_s = 0.0, live_frames_per_s = 0.0;
  std::uint64_t live_stored = 0, live_lost = 0;
  std::size_t live_frames = 0;  ///< at most 200000: a socket pair queues only 10 datagrams
  bool live_run = false;
};

/// Runs the benchmarks on `frames` generated frames (a mix of 11-bit, 29-bit and CAN FD);
/// the databases go to `db_path` and `db_path`-live, replaced only when absent or written by an
/// earlier bench (plant key written_by = logger-bench), or with `force`; any other file is
/// refused (std::runtime_error naming it). Lost = sent - rows stored.
BenchResult run_logger_bench(std::size_t frames, const std::string& db_path, bool live, bool force = false);

/// Prints a result, one line per benchmark, with frames/s and frames lost.
void print_bench(const BenchResult& result, std::ostream& out);

}  // namespace auger::logger
