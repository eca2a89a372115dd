// The plant page's HTTP server: Beast sessions on the caller's io_context, database work on one
// worker thread, server-sent events with a bounded queue per client (see server.hpp).
#include "auger/logger/web/server.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "auger/logger/store/store.hpp"
#include "auger/logger/web/request.hpp"

namespace auger::logger::web {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = boost::beast::http;
using tcp = boost::asio::ip::tcp;

namespace {

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

std::string error_body(int status, const std::string& why) {
  std::string msg;
  for (char c : why) {
    if (c == '"' || c == '\\') msg += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) msg += c;
  }
  return "{\"status\":" + std::to_string(status) + ",\"error\":\"" + msg + "\"}\n";
}

}  // namespace

void parse_listen_address(const std::string& text, std::string* address, unsigned short* port) {
  std::string host, port_text;
  if (!text.empty() && text[0] == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      throw WebError("--http " + text + ": expected [IPv6]:PORT");
    }
    host = text.substr(1, close - 1);
    port_text = text.substr(close + 2);
  } else {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string::npos) throw WebError("--http " + text + ": expected ADDRESS:PORT, e.g. 127.0.0.1:8080");
    host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
  }
  if (host == "localhost") host = "127.0.0.1";
  boost::system::error_code ec;
  asio::ip::make_address(host, ec);
  if (ec) throw WebError("--http " + text + ": '" + host + "' is not an IP address");
  if (port_text.empty() || port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port_text) > 65535) {
    throw WebError("--http " + text + ": port must be a number from 0 to 65535");
  }
  *address = host;
  *port = static_cast<unsigned short>(std::stoul(port_text));
}

bool is_loopback_address(const std::string& address) {
  boost::system::error_code ec;
  const asio::ip::address a = asio::ip::make_address(address, ec);
  return !ec && a.is_loopback();
}

class Session;

struct WebServer::Core : std::enable_shared_from_this<WebServer::Core> {
  asio::io_context& io;
  ServerOptions options;
  AccessPolicy policy;
  tcp::acceptor acceptor;
  asio::steady_timer poll_timer;
  std::unique_ptr<PlantData> data;        // used on the worker thread only
  std::unique_ptr<asio::thread_pool> worker;
  ServerCounters counters;
  std::mutex sessions_mutex;
  std::unordered_set<Session*> sessions;  // every open connection
  std::vector<std::shared_ptr<Session>> streams;  // open streams (they hold their sessions); I/O thread only
  bool poll_in_flight = false;
  bool stopped = false;
  double since_status_s = 1e9, since_keepalive_s = 0.0;
  unsigned short port = 0;

  Core(asio::io_context& i, const ServerOptions& o) : io(i), options(o), acceptor(i), poll_timer(i) {}

  void accept();
  void schedule_poll();
  void broadcast(const std::shared_ptr<const std::string>& message);
  // Runs `job` on the worker thread; it must post its result back to `io` itself.
  template <class F>
  void run_on_worker(F&& job) {
    asio::post(*worker, std::forward<F>(job));
  }
};

// One connection: requests and responses until it closes, or a stream of events.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<WebServer::Core> core)
      : stream_(std::move(socket)), core_(std::move(core)) {
    std::lock_guard<std::mutex> lock(core_->sessions_mutex);
    core_->sessions.insert(this);
    ++core_->counters.connections_open;
  }
  ~Session() {
    if (streaming_) --core_->counters.stream_clients;
    std::lock_guard<std::mutex> lock(core_->sessions_mutex);
    core_->sessions.erase(this);
    --core_->counters.connections_open;
  }

  void start() { read_request(); }

  void close() {
    closing_ = true;
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.close();
  }

  // Queues one stream message; drops the client when its queue is full.
  void enqueue(const std::shared_ptr<const std::string>& message) {
    if (closing_) return;
    if (queued_bytes_ + message->size() > core_->options.stream_queue_bytes) {
      ++core_->counters.stream_dropped_slow;
      close();
      return;
    }
    queue_.push_back(message);
    queued_bytes_ += message->size();
    ++core_->counters.stream_messages;
    if (!writing_) write_next();
  }

  bool streaming() const { return streaming_ && !closing_; }

 private:
  void read_request() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(core_->options.max_header_bytes));
    parser_->body_limit(core_->options.max_body_bytes);
    stream_.expires_after(seconds(core_->options.request_timeout_s));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == asio::error::eof || ec == asio::error::operation_aborted ||
        ec == asio::error::connection_reset || closing_) {
      close();
      return;
    }
    if (ec == beast::error::timeout) {
      // Nothing or only part of a request within the limit (a slow or idle client): the stream
      // has closed the socket already.
      close();
      return;
    }
    if (ec == http::error::header_limit) {
      send_error(431, "request header larger than " + std::to_string(core_->options.max_header_bytes) + " bytes", false);
      return;
    }
    if (ec == http::error::body_limit) {
      send_error(413, "request body larger than " + std::to_string(core_->options.max_body_bytes) + " bytes", false);
      return;
    }
    if (ec) {
      send_error(400, "malformed HTTP request: " + ec.message(), false);
      return;
    }
    ++core_->counters.requests;
    const auto& req = parser_->get();
    RequestInfo info;
    info.method = std::string(req.method_string());
    info.target = std::string(req.target());
    info.host = std::string(req[http::field::host]);
    info.authorization = std::string(req[http::field::authorization]);
    info.cookie = std::string(req[http::field::cookie]);
    info.header_fields = static_cast<std::size_t>(std::distance(req.begin(), req.end()));
    keep_alive_ = req.keep_alive();
    version_ = req.version();
    const Routed r = route_request(info, core_->policy);
    head_ = r.head;
    if (r.token_from_query) {
      cookie_ = "auger_token=" + core_->options.token + "; Path=/; HttpOnly; SameSite=Strict";
    } else {
      cookie_.clear();
    }
    switch (r.endpoint) {
      case Endpoint::kError:
        send_error(r.status, r.error, keep_alive_ && r.status != 431);
        return;
      case Endpoint::kAsset:
        send(200, r.asset->content_type,
             std::string(reinterpret_cast<const char*>(r.asset->data), r.asset->size), false);
        return;
      case Endpoint::kStream:
        start_stream();
        return;
      case Endpoint::kSamples:
      case Endpoint::kEvents:
      case Endpoint::kStatus:
        query(r);
        return;
    }
  }

  void query(const Routed& r) {
    std::string live = core_->options.live_status ? core_->options.live_status() : std::string();
    core_->run_on_worker([self = shared_from_this(), r, live = std::move(live)] {
      int status = 200;
      std::string body;
      try {
        PlantData& d = *self->core_->data;
        if (r.endpoint == Endpoint::kSamples) body = d.samples_json(r.range);
        else if (r.endpoint == Endpoint::kEvents) body = d.events_json(r.range);
        else body = d.status_json(live);
      } catch (const std::exception& e) {
        ++self->core_->counters.query_errors;
        status = 503;
        body = error_body(503, std::string("database not readable now: ") + e.what());
      }
      asio::post(self->core_->io, [self, status, body = std::move(body)]() mutable {
        self->send(status, "application/json", std::move(body), true);
      });
    });
  }

  void send_error(int status, const std::string& why, bool keep_alive) {
    if (status >= 400 && status < 500) ++core_->counters.refused;
    keep_alive_ = keep_alive;
    send(status, "application/json", error_body(status, why), true);
  }

  void send(int status, const char* content_type, std::string body, bool api) {
    if (closing_) return;
    auto res = std::make_shared<http::response<http::string_body>>(static_cast<http::status>(status), version_ == 10 ? 10 : 11);
    res->set(http::field::server, "auger");
    res->set(http::field::content_type, content_type);
    res->set(http::field::cache_control, api ? "no-store" : "no-cache");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("X-Frame-Options", "DENY");
    res->set("Referrer-Policy", "no-referrer");
    res->set("Content-Security-Policy",
             "default-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; connect-src 'self'; "
             "frame-ancestors 'none'");
    if (status == 405) res->set(http::field::allow, "GET, HEAD");
    if (!cookie_.empty()) res->set(http::field::set_cookie, cookie_);
    const std::size_t size = body.size();
    if (!head_) res->body() = std::move(body);
    res->keep_alive(keep_alive_);
    res->content_length(size);
    stream_.expires_after(seconds(core_->options.write_timeout_s));
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !self->keep_alive_) {
        self->close();
        return;
      }
      self->read_request();
    });
  }

  void start_stream() {
    streaming_ = true;
    ++core_->counters.stream_clients;
    stream_.expires_never();
    std::string header = "HTTP/1.1 200 OK\r\nServer: auger\r\nContent-Type: text/event-stream\r\n"
                         "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n";
    if (!cookie_.empty()) header += "Set-Cookie: " + cookie_ + "\r\n";
    header += "\r\nretry: 2000\n\n";
    core_->streams.push_back(shared_from_this());
    enqueue(std::make_shared<const std::string>(std::move(header)));
    watch_for_close();
  }

  // A stream client sends nothing more: any read completing means it closed (or misbehaves).
  void watch_for_close() {
    stream_.socket().async_read_some(asio::buffer(discard_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec || self->closing_) {
        self->close();
        return;
      }
      self->watch_for_close();
    });
  }

  void write_next() {
    if (queue_.empty() || closing_) {
      writing_ = false;
      return;
    }
    writing_ = true;
    stream_.expires_after(seconds(core_->options.write_timeout_s));
    const std::shared_ptr<const std::string> front = queue_.front();
    asio::async_write(stream_, asio::buffer(*front),
                      [self = shared_from_this(), front](beast::error_code ec, std::size_t) {
                        self->queued_bytes_ -= front->size();
                        self->queue_.pop_front();
                        if (ec) {
                          self->close();
                          return;
                        }
                        self->write_next();
                      });
  }

  beast::tcp_stream stream_;
  std::shared_ptr<WebServer::Core> core_;
  beast::flat_buffer buffer_{8192};
  std::optional<http::request_parser<http::string_body>> parser_;
  bool keep_alive_ = false, head_ = false, closing_ = false;
  unsigned version_ = 11;
  std::string cookie_;
  bool streaming_ = false, writing_ = false;
  std::deque<std::shared_ptr<const std::string>> queue_;
  std::size_t queued_bytes_ = 0;
  char discard_[256];
};

void WebServer::Core::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (self->stopped) return;
    if (!ec) {
      std::size_t open = 0;
      {
        std::lock_guard<std::mutex> lock(self->sessions_mutex);
        open = self->sessions.size();
      }
      if (open >= self->options.max_connections) {
        ++self->counters.connections_refused;
        // A short answer and close; the socket's buffer takes it without waiting.
        static const std::string kBusy =
            "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\nConnection: close\r\n"
            "Retry-After: 5\r\nContent-Length: 62\r\n\r\n{\"status\":503,\"error\":\"too many connections, try again later\"}";
        beast::error_code ignored;
        socket.non_blocking(true, ignored);
        socket.write_some(asio::buffer(kBusy), ignored);
        socket.shutdown(tcp::socket::shutdown_both, ignored);
        socket.close(ignored);
      } else {
        ++self->counters.connections;
        beast::error_code ignored;
        socket.set_option(tcp::no_delay(true), ignored);
        std::make_shared<Session>(std::move(socket), self)->start();
      }
    }
    if (!self->stopped && ec != asio::error::operation_aborted) self->accept();
  });
}

void WebServer::Core::broadcast(const std::shared_ptr<const std::string>& message) {
  std::vector<std::shared_ptr<Session>> alive;
  alive.reserve(streams.size());
  for (const std::shared_ptr<Session>& s : streams) {
    if (!s->streaming()) continue;
    s->enqueue(message);
    if (s->streaming()) alive.push_back(s);
  }
  streams.swap(alive);
}

void WebServer::Core::schedule_poll() {
  poll_timer.expires_after(seconds(options.poll_interval_s));
  poll_timer.async_wait([self = shared_from_this()](const beast::error_code& ec) {
    if (ec || self->stopped) return;
    self->since_status_s += self->options.poll_interval_s;
    self->since_keepalive_s += self->options.poll_interval_s;
    if (!self->poll_in_flight) {
      const bool want_status = self->since_status_s >= self->options.status_interval_s;
      if (want_status) self->since_status_s = 0.0;
      std::string live = want_status && self->options.live_status ? self->options.live_status() : std::string();
      self->poll_in_flight = true;
      self->run_on_worker([self, want_status, live = std::move(live)] {
        std::vector<std::shared_ptr<const std::string>> out;
        try {
          const PlantUpdate u = self->data->poll();
          if (!u.samples_json.empty()) out.push_back(std::make_shared<const std::string>("event: samples\ndata: " + u.samples_json + "\n\n"));
          if (!u.events_json.empty()) out.push_back(std::make_shared<const std::string>("event: events\ndata: " + u.events_json + "\n\n"));
          if (want_status) out.push_back(std::make_shared<const std::string>("event: status\ndata: " + self->data->status_json(live) + "\n\n"));
        } catch (const std::exception&) {
          ++self->counters.query_errors;
        }
        asio::post(self->io, [self, out = std::move(out)] {
          self->poll_in_flight = false;
          if (self->stopped) return;
          for (const auto& m : out) self->broadcast(m);
          if (out.empty() && self->since_keepalive_s >= self->options.keepalive_s) {
            self->broadcast(std::make_shared<const std::string>(": keepalive\n\n"));
          }
          if (!out.empty() || self->since_keepalive_s >= self->options.keepalive_s) self->since_keepalive_s = 0.0;
        });
      });
    }
    self->schedule_poll();
  });
}

WebServer::WebServer(asio::io_context& io, const std::string& db_path, const ServerOptions& options)
    : core_(std::make_shared<Core>(io, options)) {
  Core& c = *core_;
  c.data = std::make_unique<PlantData>(db_path, options.data);
  c.policy.token = options.token;
  c.policy.max_header_fields = options.max_header_fields;
  beast::error_code ec;
  const asio::ip::address address = asio::ip::make_address(options.address, ec);
  if (ec) throw WebError("--http: '" + options.address + "' is not an IP address");
  const tcp::endpoint endpoint(address, options.port);
  c.acceptor.open(endpoint.protocol(), ec);
  if (!ec) c.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) c.acceptor.bind(endpoint, ec);
  if (!ec) c.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw WebError("cannot listen on " + options.address + ":" + std::to_string(options.port) + ": " + ec.message());
  }
  c.port = c.acceptor.local_endpoint().port();
  if (address.is_loopback()) {
    // A page on another site must not reach this one through a name that resolves to the
    // loopback (DNS rebinding): only the loopback's own names are accepted as Host.
    const std::string p = ":" + std::to_string(c.port);
    c.policy.allowed_hosts = {"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
    if (address.to_string() != "127.0.0.1" && address.to_string() != "::1") {
      c.policy.allowed_hosts.push_back(address.to_string() + p);
    }
  }
  c.worker = std::make_unique<asio::thread_pool>(1);
  // The first poll marks where the store ends, so the stream sends only what comes after.
  c.run_on_worker([core = core_] {
    try {
      core->data->poll();
    } catch (const std::exception&) {
      ++core->counters.query_errors;
    }
  });
  c.accept();
  c.schedule_poll();
}

WebServer::~WebServer() {
  stop();
  core_->worker->stop();
  core_->worker->join();
  core_->worker.reset();
}

unsigned short WebServer::port() const { return core_->port; }

std::string WebServer::url() const {
  const std::string a = core_->options.address;
  const std::string host = a.find(':') != std::string::npos ? "[" + a + "]" : a;
  return "http://" + host + ":" + std::to_string(core_->port) + "/";
}

void WebServer::stop() {
  Core& c = *core_;
  if (c.stopped) return;
  c.stopped = true;
  beast::error_code ignored;
  c.acceptor.close(ignored);
  c.poll_timer.cancel();
  {
    // close() only cancels; no session is destroyed inside this loop.
    std::lock_guard<std::mutex> lock(c.sessions_mutex);
    for (Session* s : c.sessions) s->close();
  }
  c.streams.clear();
}

const ServerCounters& WebServer::counters() const { return core_->counters; }

}  // namespace auger::logger::web
