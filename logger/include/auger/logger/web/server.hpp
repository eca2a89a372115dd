#pragma once
/// The plant page's HTTP server (Boost.Beast over Boost.Asio): the page itself (built into the
/// binary), the JSON API and live updates by server-sent events, over one logger database.
/// It runs on an io_context it is given: `auger log --http` shares the live logger's, so the
/// page and the bus are served by the same loop; `auger serve` runs one of its own.
///
/// Safe by default: read-only (GET and HEAD; the database is opened read-only), one fixed set
/// of paths, an optional access token, and bounds on everything a client controls: header
/// bytes (431), header fields (431), body bytes (413), connections (503 beyond the limit), time
/// to send a request (closed after request_timeout_s), and per stream client a queue of unsent
/// bytes: a client that reads slower than the data arrive is disconnected (its browser
/// reconnects and reloads), never waited for. Database queries run on one worker thread, not on
/// the I/O thread, so neither a slow client nor a long query holds up the logger.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "auger/logger/web/plant_data.hpp"

namespace boost::asio {
class io_context;
}

namespace auger::logger::web {

class WebError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ServerOptions {
  std::string address = "127.0.0.1";  ///< loopback unless told otherwise
  unsigned short port = 8080;         ///< 0: any free port (see WebServer::port())
  std::string token;                  ///< "" = none; required by the caller for a LAN address
  std::size_t max_connections = 64;
  std::size_t max_header_bytes = 8192;
  std::size_t max_header_fields = 64;
  std::size_t max_body_bytes = 1024;          ///< GET needs none
  std::size_t stream_queue_bytes = 1u << 20;  ///< unsent bytes per stream client before it is dropped
  double request_timeout_s = 10.0;            ///< to send a whole request
  double write_timeout_s = 10.0;              ///< for one response or stream message to leave
  double poll_interval_s = 0.5;               ///< how often the stream looks for new rows
  double status_interval_s = 2.0;             ///< how often the stream sends the status
  double keepalive_s = 15.0;                  ///< a comment line on idle streams
  PlantDataOptions data;
  /// Called on the I/O thread for /api/status and the stream: a JSON object of live counters
  /// (the live logger's frames, drops, restarts) added as bus.live; empty function: none.
  std::function<std::string()> live_status;
};

/// Counters of the server, readable from any thread.
struct ServerCounters {
  std::atomic<std::uint64_t> connections{0};          ///< accepted in all
  std::atomic<std::uint64_t> connections_open{0};     ///< open now
  std::atomic<std::uint64_t> connections_refused{0};  ///< over max_connections (503)
  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> refused{0};              ///< answered with 4xx
  std::atomic<std::uint64_t> stream_clients{0};       ///< open now
  std::atomic<std::uint64_t> stream_dropped_slow{0};  ///< disconnected for a full queue
  std::atomic<std::uint64_t> stream_messages{0};      ///< messages queued to clients
  std::atomic<std::uint64_t> query_errors{0};         ///< database errors answered with 503
};

/// "127.0.0.1:8080", "[::1]:8080", "0.0.0.0:80" -> address and port. Throws WebError.
void parse_listen_address(const std::string& text, std::string* address, unsigned short* port);
/// True for 127.0.0.0/8 and ::1.
bool is_loopback_address(const std::string& address);

class WebServer {
 public:
  /// Opens the database read-only, binds and starts accepting on `io`. Throws StoreError for
  /// the database and WebError when it cannot listen (address in use, bad address).
  WebServer(boost::asio::io_context& io, const std::string& db_path, const ServerOptions& options);
  /// Stops (see stop()) and joins the worker. Destroy it after `io` has stopped running.
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// The port it listens on (the free one chosen for port 0).
  unsigned short port() const;
  /// "http://127.0.0.1:8080/"
  std::string url() const;
  /// Closes the listener and every connection. Call on the I/O thread (or post it there).
  void stop();
  const ServerCounters& counters() const;

  struct Core;  ///< the state that connections share (server.cpp)

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace auger::logger::web
