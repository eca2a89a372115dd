// `auger logger-bench` (bench.hpp): generated frames timed through the candump parser, into the
// store, and over a socket pair through the live path; it replaces only databases it wrote.
#include "auger/logger/plant/bench.hpp"

#include <sqlite3.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "auger/logger/can/can_source.hpp"
#include "auger/logger/can/candump.hpp"
#include "auger/logger/plant/replay.hpp"
#include "auger/logger/store/store.hpp"
#include "auger/logger/store/store_schema.hpp"

namespace auger::logger {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

CanFrame bench_frame(std::size_t i) {
  CanFrame f;
  f.ts_s = 1765000000.0 + static_cast<double>(i) * 1e-5;
  switch (i % 8) {
    case 0:
    case 1:
    case 2:
    case 3:
    case 4:
      f.id = static_cast<std::uint32_t>(0x100 + i % 32);
      f.len = 8;
      break;
    case 5:
    case 6:
      f.id = static_cast<std::uint32_t>(0x18FF0000u + i % 256);
      f.flags = kFrameExtended;
      f.len = 8;
      break;
    default:
      f.id = 0x321;
      f.flags = kFrameFd | kFrameBrs;
      f.len = 16;
      break;
  }
  for (std::size_t b = 0; b < f.len; ++b) f.data[b] = static_cast<std::uint8_t>(i * 31 + b * 7);
  return f;
}

std::uint64_t count_rows(const std::string& path) {
  sqlite3* db = nullptr;
  std::uint64_t n = 0;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    const std::string count = schema::sql("SELECT COUNT(*) FROM ", schema::messages::kTable);
    if (sqlite3_prepare_v2(db, count.c_str(), -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      n = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return n;
}

// True when `path` is absent, or a database that an earlier bench wrote (its plant key
// written_by = logger-bench): the only files the bench may replace without --force.
bool bench_may_replace(const std::string& path) {
  if (access(path.c_str(), F_OK) != 0) return true;
  sqlite3* db = nullptr;
  bool ours = false;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    namespace plant = schema::plant;
    const std::string writer =
        schema::sql("SELECT ", plant::kValue, " FROM ", plant::kTable, " WHERE ", plant::kKey, " = '", plant::kWrittenBy, "'");
    if (sqlite3_prepare_v2(db, writer.c_str(), -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      const unsigned char* v = sqlite3_column_text(s, 0);
      ours = v != nullptr && std::strcmp(reinterpret_cast<const char*>(v), "logger-bench") == 0;
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return ours;
}

void refuse_foreign(const std::string& path, bool force) {
  if (force || bench_may_replace(path)) return;
  throw std::runtime_error(path + ": exists and is not a logger-bench scratch database; not replaced "
                           "(pick another --db, or --force to replace it)");
}

void remove_db(const std::string& path) {
  std::remove(path.c_str());
  std::remove((path + "-wal").c_str());
  std::remove((path + "-shm").c_str());
}

}  // namespace

BenchResult run_logger_bench(std::size_t frames, const std::string& db_path, bool live, bool force) {
  refuse_foreign(db_path, force);
  if (live) refuse_foreign(db_path + "-live", force);
  BenchResult r;
  r.frames = frames;
  // Parse: a log in memory, as the file reader hands it over in chunks.
  std::string text;
  text.reserve(frames * 48);
  for (std::size_t i = 0; i < frames; ++i) {
    text += format_candump_line(bench_frame(i), (i % 2) ? "can0" : "can1");
    text += '\n';
  }
  r.parse_bytes = text.size();
  {
    CandumpParser parser;
    std::size_t seen = 0;
    std::uint32_t checksum = 0;
    const auto t0 = Clock::now();
    parser.parse_buffer(text, [&](const CanFrame& f) {
      ++seen;
      checksum += f.id + f.data[0];
    });
    r.parse_s = seconds_since(t0);
    if (seen != frames || parser.stats().bad_lines != 0) {
      throw std::runtime_error("bench: parsed " + std::to_string(seen) + " of " + std::to_string(frames) +
                               " frames (checksum " + std::to_string(checksum) + ")");
    }
    r.parse_frames_per_s = static_cast<double>(frames) / r.parse_s;
  }
  text.clear();
  text.shrink_to_fit();

  // Ingest: frames straight into the store, with the logger's defaults (WAL, commit each 1 s,
  // synchronous=FULL), then count what is in the file.
  remove_db(db_path);
  {
    Store store(db_path);
    store.set_plant(schema::plant::kWrittenBy, "logger-bench");
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < frames; ++i) {
      store.add_frame(bench_frame(i));
      if ((i & 1023u) == 0) store.commit_if_due();
    }
    store.close();
    r.ingest_s = seconds_since(t0);
  }
  r.ingest_stored = count_rows(db_path);
  r.ingest_lost = frames - r.ingest_stored;
  r.ingest_frames_per_s = static_cast<double>(frames) / r.ingest_s;

  if (live) {
    // Live path: a socket pair carries kernel frame structs; the io_context reads them with
    // recvmsg into the pipeline and the store; the writer blocks when the queue is full.
    const std::size_t live_frames = frames < 200000 ? frames : 200000;  // the socket pair queues 10 datagrams
    const std::string live_path = db_path + "-live";
    remove_db(live_path);
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0) {
      throw std::runtime_error(std::string("bench: socketpair: ") + std::strerror(errno));
    }
    const int big = 4 << 20;
    setsockopt(sv[0], SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
    setsockopt(sv[1], SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    {
      Store store(live_path);
      store.set_plant(schema::plant::kWrittenBy, "logger-bench");
      PipelineOptions po;
      Pipeline pipeline(&store, nullptr, po);
      LiveOptions lo;
      lo.handle_signals = false;
      lo.stop_after_frames = live_frames;
      bool first = true;
      const int reader_fd = sv[1];
      LiveLogger logger([&first, reader_fd]() -> int {
        if (!first) return -1;
        first = false;
        return reader_fd;
      }, &pipeline, &store, lo);
      std::thread writer([&] {
        std::uint8_t buf[kCanFdMtu];
        for (std::size_t i = 0; i < live_frames; ++i) {
          const std::size_t n = pack_kernel_frame(bench_frame(i), buf);
          while (send(sv[0], buf, n, 0) < 0 && errno == EINTR) {
          }
        }
      });
      const auto t0 = Clock::now();
      logger.run();
      r.live_s = seconds_since(t0);
      writer.join();
      store.close();
    }
    close(sv[0]);
    r.live_stored = count_rows(live_path);
    r.live_lost = live_frames - r.live_stored;
    r.live_frames_per_s = static_cast<double>(live_frames) / r.live_s;
    r.live_frames = live_frames;
    r.live_run = true;
  }
  return r;
}

void print_bench(const BenchResult& r, std::ostream& out) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "candump parse : %zu frames, %.1f MB in %.3f s = %.2f M frames/s\n",
                r.frames, static_cast<double>(r.parse_bytes) / 1e6, r.parse_s, r.parse_frames_per_s / 1e6);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "sqlite ingest : %zu frames in %.3f s = %.0f frames/s, stored %llu, lost %llu\n", r.frames,
                r.ingest_s, r.ingest_frames_per_s, static_cast<unsigned long long>(r.ingest_stored),
                static_cast<unsigned long long>(r.ingest_lost));
  out << buf;
  if (r.live_run) {
    std::snprintf(buf, sizeof buf,
                  "live path     : %zu frames (socket pair -> recvmsg -> sqlite) in %.3f s = %.0f frames/s, "
                  "stored %llu, lost %llu\n",
                  r.live_frames, r.live_s, r.live_frames_per_s, static_cast<unsigned long long>(r.live_stored),
                  static_cast<unsigned long long>(r.live_lost));
    out << buf;
  }
}

}  // namespace auger::logger
