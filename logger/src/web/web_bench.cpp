// Load bench of the plant page against a live replay on the loopback (see web_bench.hpp).
#include "auger/logger/web/web_bench.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

#include "auger/logger/can/can_source.hpp"
#include "auger/logger/plant/replay.hpp"
#include "auger/logger/store/store.hpp"
#include "auger/logger/store/store_schema.hpp"
#include "auger/logger/web/server.hpp"

namespace auger::logger::web {

namespace {

using Clock = std::chrono::steady_clock;

void remove_db(const std::string& path) {
  std::remove(path.c_str());
  std::remove((path + "-wal").c_str());
  std::remove((path + "-shm").c_str());
}

std::uint64_t count_frames(const std::string& path) {
  sqlite3* db = nullptr;
  std::uint64_t n = 0;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    const std::string count = schema::sql("SELECT COUNT(*) FROM ", schema::messages::kTable);
    if (sqlite3_prepare_v2(db, count.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW) {
      n = static_cast<std::uint64_t>(sqlite3_column_int64(s, 0));
    }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return n;
}

// A blocking loopback client socket with a 1 s receive timeout, or -1.
int connect_loopback(unsigned short port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval tv{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

bool send_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::string request(const std::string& target, unsigned short port, bool keep_alive) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
         (keep_alive ? "\r\n\r\n" : "\r\nConnection: close\r\n\r\n");
}

// Reads one response with a Content-Length from a keep-alive connection. Returns the status or -1.
int read_response(int fd, std::string* pending) {
  for (;;) {
    const std::size_t end = pending->find("\r\n\r\n");
    if (end != std::string::npos) {
      const int status = pending->size() > 12 ? std::atoi(pending->c_str() + 9) : -1;
      std::size_t length = 0;
      const std::size_t cl = pending->find("Content-Length: ");
      if (cl != std::string::npos && cl < end) length = std::strtoul(pending->c_str() + cl + 16, nullptr, 10);
      if (pending->size() >= end + 4 + length) {
        pending->erase(0, end + 4 + length);
        return status;
      }
    }
    char buf[65536];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return -1;
    pending->append(buf, static_cast<std::size_t>(n));
  }
}

struct ClientStats {
  std::atomic<std::uint64_t> api_responses{0}, api_errors{0}, stream_events{0};
};

void stream_client(unsigned short port, bool read_it, const std::atomic<bool>* stop, ClientStats* stats) {
  while (!stop->load()) {
    const int fd = connect_loopback(port);
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    if (!read_it) {
      // Never reads: small receive buffer so that the server's queue for it fills.
      const int small = 4096;
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    }
    send_all(fd, request("/api/stream", port, false));
    char buf[65536];
    while (!stop->load()) {
      if (!read_it) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        char probe;
        // Only to see whether the server closed us (a drop): peek without taking data.
        const ssize_t n = recv(fd, &probe, 1, MSG_PEEK | MSG_DONTWAIT);
        if (n == 0) break;
        continue;
      }
      const ssize_t n = recv(fd, buf, sizeof buf, 0);
      if (n == 0) break;
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
        break;
      }
      for (ssize_t i = 0; i + 6 <= n; ++i) {
        if (std::memcmp(buf + i, "event:", 6) == 0) ++stats->stream_events;
      }
    }
    close(fd);
  }
}

void api_client(unsigned short port, const std::atomic<bool>* stop, ClientStats* stats) {
  static const char* kTargets[] = {"/api/samples?max_points=1000", "/api/status", "/api/events?limit=200", "/app.js"};
  std::size_t k = 0;
  while (!stop->load()) {
    const int fd = connect_loopback(port);
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      continue;
    }
    std::string pending;
    for (int i = 0; i < 50 && !stop->load(); ++i) {
      if (!send_all(fd, request(kTargets[k++ % 4], port, true))) break;
      const int status = read_response(fd, &pending);
      if (status == 200) ++stats->api_responses;
      else if (!(status < 0 && stop->load())) ++stats->api_errors;  // not the request cut off at the end
      if (status < 0) break;
    }
    close(fd);
  }
}

WebBenchRun run_once(const WebBenchOptions& o, const std::vector<CanFrame>& log, double log_span_s, bool with_server,
                     bool with_clients) {
  WebBenchRun r;
  r.server = with_server;
  remove_db(o.db);
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0) {
    throw std::runtime_error(std::string("web-bench: socketpair: ") + std::strerror(errno));
  }
  const int big = 4 << 20;
  setsockopt(sv[0], SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
  setsockopt(sv[1], SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  PlantRuntime plant(load_plant(o.plant));
  ClientStats stats;
  std::atomic<bool> stop_clients{false}, stop_writer{false};
  std::vector<std::thread> clients;
  {
    Store store(o.db);
    plant.write_plant_keys(&store);
    store.commit();
    PipelineOptions po;
    Pipeline pipeline(&store, &plant, po);
    LiveOptions lo;
    lo.handle_signals = false;
    lo.stop_after_frames = o.frames;
    bool first = true;
    const int reader_fd = sv[1];
    LiveLogger logger([&first, reader_fd]() -> int {
      if (!first) return -1;
      first = false;
      return reader_fd;
    }, &pipeline, &store, lo);
    ServerOptions so;
    so.port = 0;
    so.max_connections = 256;
    std::unique_ptr<WebServer> server;
    if (with_server) server = std::make_unique<WebServer>(logger.io_context(), o.db, so);
    const unsigned short port = server ? server->port() : 0;
    // The run's time limit: stop the logger from its own loop.
    boost::asio::steady_timer limit(logger.io_context());
    limit.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.max_seconds)));
    limit.async_wait([&](const boost::system::error_code& ec) {
      if (ec) return;
      r.timed_out = true;
      stop_writer = true;
      logger.stop();
    });
    if (with_server && with_clients) {
      for (std::size_t i = 0; i < o.stream_clients; ++i) clients.emplace_back(stream_client, port, true, &stop_clients, &stats);
      for (std::size_t i = 0; i < o.slow_clients; ++i) clients.emplace_back(stream_client, port, false, &stop_clients, &stats);
      for (std::size_t i = 0; i < o.api_clients; ++i) clients.emplace_back(api_client, port, &stop_clients, &stats);
      r.clients = clients.size();
    }
    std::atomic<std::size_t> sent{0};
    std::thread writer([&] {
      std::uint8_t buf[kCanFdMtu];
      for (std::size_t i = 0; i < o.frames && !stop_writer.load(); ++i) {
        CanFrame f = log[i % log.size()];
        f.ts_s += static_cast<double>(i / log.size()) * log_span_s;  // each pass later in time
        const std::size_t n = pack_kernel_frame(f, buf);
        while (send(sv[0], buf, n, 0) < 0 && errno == EINTR) {
        }
        sent = i + 1;
      }
    });
    const auto t0 = Clock::now();
    logger.run();
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    stop_writer = true;
    shutdown(sv[0], SHUT_RDWR);
    writer.join();
    r.frames_sent = sent.load();
    stop_clients = true;
    if (server) {
      server->stop();
      r.stream_dropped = server->counters().stream_dropped_slow.load();
      r.refused = server->counters().connections_refused.load();
    }
    for (std::thread& t : clients) t.join();
    server.reset();
    store.close();
  }
  close(sv[0]);
  r.frames_stored = count_frames(o.db);
  const std::size_t expected = r.timed_out ? r.frames_sent : o.frames;
  r.frames_lost = expected > r.frames_stored ? expected - r.frames_stored : 0;
  r.frames_per_s = static_cast<double>(r.frames_stored) / r.seconds;
  r.api_responses = stats.api_responses.load();
  r.api_errors = stats.api_errors.load();
  r.stream_events = stats.stream_events.load();
  return r;
}

}  // namespace

std::vector<WebBenchRun> run_web_bench(const WebBenchOptions& o) {
  if (o.stream_clients + o.slow_clients + o.api_clients > 240) {
    throw std::runtime_error("web-bench: at most 240 clients (the server's connection limit is 256)");
  }
  std::vector<CanFrame> log;
  read_frames(o.log, [&log](const CanFrame& f) { log.push_back(f); });
  if (log.empty()) throw std::runtime_error("web-bench: " + o.log + ": no frames");
  const double span = log.back().ts_s - log.front().ts_s + 0.01;
  std::vector<WebBenchRun> runs;
  runs.push_back(run_once(o, log, span, false, false));
  runs.push_back(run_once(o, log, span, true, false));
  runs.push_back(run_once(o, log, span, true, true));
  return runs;
}

void print_web_bench(const std::vector<WebBenchRun>& runs, std::ostream& out) {
  char buf[512];
  for (const WebBenchRun& r : runs) {
    char who[64];
    if (r.server) std::snprintf(who, sizeof who, "server, %3zu clients", r.clients);
    else std::snprintf(who, sizeof who, "no page server     ");
    std::snprintf(buf, sizeof buf, "%s : %zu frames (live path -> sqlite) in %.3f s = %.0f frames/s, stored %llu, lost %llu%s\n",
                  who, r.frames_sent, r.seconds, r.frames_per_s, static_cast<unsigned long long>(r.frames_stored),
                  static_cast<unsigned long long>(r.frames_lost), r.timed_out ? " (stopped by the time limit)" : "");
    out << buf;
    if (r.clients > 0) {
      std::snprintf(buf, sizeof buf,
                    "                      API responses %llu (errors %llu), stream events received %llu, slow clients dropped "
                    "%llu, connections refused %llu\n",
                    static_cast<unsigned long long>(r.api_responses), static_cast<unsigned long long>(r.api_errors),
                    static_cast<unsigned long long>(r.stream_events), static_cast<unsigned long long>(r.stream_dropped),
                    static_cast<unsigned long long>(r.refused));
      out << buf;
    }
  }
}

}  // namespace auger::logger::web
