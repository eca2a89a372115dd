// The plant page's server on the loopback: the API over a small database, malformed HTTP,
// oversized headers, too many fields, traversal, unknown endpoints, the token, the connection
// limit, the live stream, and nothing stored changed by any of it.
#include <doctest/doctest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>

#include "auger/logger/store/store.hpp"
#include "auger/logger/web/server.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;
using namespace auger::logger::web;
using auger::logger::test::ScratchDir;

namespace {

void fill_db(const std::string& path, std::size_t samples) {
  Store store(path);
  store.set_plant("name", "test conveyor");
  store.set_plant("Q_band_tph", "0.3");
  store.set_plant("P_band_kW", "0.15");
  store.set_plant("table", "/nonexistent/table.augtab");
  for (std::size_t i = 0; i < samples; ++i) {
    Sample s;
    s.t_s = 1000.0 + 0.1 * static_cast<double>(i);
    s.n_rpm = 40.0;
    s.Q_tph = 10.0 + std::sin(0.01 * static_cast<double>(i));
    s.Q_pred_tph = 10.0;
    s.P_kW = 1.0;
    s.P_pred_kW = 1.1;
    s.n_suggested_rpm = 42.5;
    store.add_sample(s);
  }
  Sample late;  // stored last, but earlier in time than every other row
  late.t_s = 999.5;
  late.Q_tph = 3.25;
  store.add_sample(late);
  CanFrame f;
  f.ts_s = 1000.0;
  f.id = 0x123;
  f.len = 2;
  store.add_frame(f);
  store.add_event(1000.0, "start", "logger started");
  store.add_event(1050.0, "Q_out_of_band", "flow residual out of band");
  store.close();
}

// Runs a server on its own io_context thread until destroyed.
struct TestServer {
  boost::asio::io_context io;
  std::unique_ptr<WebServer> server;
  std::thread thread;
  TestServer(const std::string& db, ServerOptions o) {
    o.port = 0;
    o.poll_interval_s = 0.1;
    server = std::make_unique<WebServer>(io, db, o);
    thread = std::thread([this] { io.run(); });
  }
  ~TestServer() {
    boost::asio::post(io, [this] { server->stop(); io.stop(); });
    thread.join();
    server.reset();
  }
  unsigned short port() const { return server->port(); }
};

int connect_to(unsigned short port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval tv{3, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  REQUIRE(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  return fd;
}

// Sends raw bytes and reads until the server closes (or 3 s pass).
std::string roundtrip(unsigned short port, const std::string& bytes) {
  const int fd = connect_to(port);
  send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  return out;
}

std::string get(unsigned short port, const std::string& target, const std::string& extra = "") {
  return roundtrip(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                            "\r\nConnection: close\r\n" + extra + "\r\n");
}

int status_of(const std::string& response) {
  return response.size() > 12 && response.rfind("HTTP/1.", 0) == 0 ? std::stoi(response.substr(9, 3)) : -1;
}

std::string body_of(const std::string& response) {
  const std::size_t p = response.find("\r\n\r\n");
  return p == std::string::npos ? std::string() : response.substr(p + 4);
}

// Waits for a state the server reaches on its own thread (a connection accepted, a stream
// open): the loop's bound is a watchdog, not a speed limit.
template <class Pred>
bool reached(Pred pred) {
  for (int k = 0; k < 3000 && !pred(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return pred();
}

}  // namespace

TEST_CASE("the page and the API over a small database") {
  ScratchDir dir("web-server");
  const std::string db = dir.file("plant.sqlite");
  fill_db(db, 5000);
  TestServer ts(db, {});
  const unsigned short port = ts.port();

  std::string r = get(port, "/");
  CHECK(status_of(r) == 200);
  CHECK(r.find("Content-Type: text/html") != std::string::npos);
  CHECK(r.find("Content-Security-Policy") != std::string::npos);
  CHECK(body_of(r).find("/app.js") != std::string::npos);
  CHECK(status_of(get(port, "/app.js")) == 200);

  r = get(port, "/api/samples?max_points=100");
  REQUIRE(status_of(r) == 200);
  const nlohmann::json s = nlohmann::json::parse(body_of(r));
  CHECK(s["rows"] == 5001);
  for (const char* name : {"Q_tph", "Q_pred_tph", "P_kW", "n_rpm", "n_suggested_rpm"}) {
    CAPTURE(name);
    CHECK(s["series"][name]["points"].get<int>() > 0);
    CHECK(s["series"][name]["points"].get<int>() <= 100);
    CHECK(s["series"][name]["t"].size() == s["series"][name]["v"].size());
  }
  r = get(port, "/api/samples?from=1100&to=1109.95&max_points=1000");
  CHECK(nlohmann::json::parse(body_of(r))["series"]["Q_tph"]["points"] == 100);

  r = get(port, "/api/samples?from=999&to=1001&max_points=1000");
  {
    // The row stored last (t = 999.5, out of time order) comes first.
    const nlohmann::json early = nlohmann::json::parse(body_of(r));
    REQUIRE(early["series"]["Q_tph"]["points"] == 12);  // 999.5 and 1000.0 .. 1001.0
    CHECK(early["series"]["Q_tph"]["v"][0] == 3.25);
  }

  r = get(port, "/api/events");
  REQUIRE(status_of(r) == 200);
  const nlohmann::json e = nlohmann::json::parse(body_of(r));
  REQUIRE(e["events"].size() == 2);
  CHECK(e["events"][1]["kind"] == "Q_out_of_band");

  r = get(port, "/api/status");
  REQUIRE(status_of(r) == 200);
  const nlohmann::json st = nlohmann::json::parse(body_of(r));
  CHECK(st["plant"]["name"] == "test conveyor");
  CHECK(st["bands"]["Q_band_tph"] == 0.3);
  CHECK(st["suggested_speed"]["n_rpm"] == 42.5);
  CHECK(st["latest_event"]["kind"] == "Q_out_of_band");
  CHECK(st["table"].contains("error"));  // the table path does not resolve: said, not fatal
  CHECK(st["bus"]["frames"] == 1);
  CHECK(st["diagnosis"].is_null());

  r = roundtrip(port, "HEAD / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\nConnection: close\r\n\r\n");
  CHECK(status_of(r) == 200);
  CHECK(body_of(r).empty());

  // Keep-alive: two requests on one connection.
  r = roundtrip(port, "GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                         "\r\n\r\nGET /style.css HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                         "\r\nConnection: close\r\n\r\n");
  CHECK(r.find("HTTP/1.1 200", 10) != std::string::npos);
  CHECK(r.find("text/css") != std::string::npos);
}

TEST_CASE("bad input gets a clear status and changes nothing stored") {
  ScratchDir dir("web-bad");
  const std::string db = dir.file("plant.sqlite");
  fill_db(db, 100);
  const std::vector<Sample> before = read_samples(db);
  ServerOptions o;
  o.request_timeout_s = 1.0;
  TestServer ts(db, o);
  const unsigned short port = ts.port();
  const std::string host = "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";

  CHECK(status_of(roundtrip(port, "HELLO THERE\r\n\r\n")) == 400);
  CHECK(status_of(roundtrip(port, "GET / HTTP/9.9\r\n\r\n")) == 400);
  CHECK(status_of(roundtrip(port, "GET / HTTP/1.1\r\nBad Header Line\r\n\r\n")) == 400);
  const std::string malformed = roundtrip(port, "GET / HTTP/1.1\r\n\x01\x02\r\n\r\n");
  CHECK(status_of(malformed) == 400);
  CHECK(body_of(malformed).find("malformed HTTP") != std::string::npos);

  // Oversized header: 431, and the connection is closed.
  CHECK(status_of(roundtrip(port, "GET / HTTP/1.1\r\n" + host + "X-Big: " + std::string(9000, 'a') + "\r\n\r\n")) == 431);
  std::string many;
  for (int i = 0; i < 80; ++i) many += "X-" + std::to_string(i) + ": 1\r\n";
  CHECK(status_of(roundtrip(port, "GET / HTTP/1.1\r\n" + host + many + "Connection: close\r\n\r\n")) == 431);
  // A body on a GET beyond the limit.
  CHECK(status_of(roundtrip(port, "GET / HTTP/1.1\r\n" + host + "Content-Length: 5000\r\n\r\n" + std::string(5000, 'x'))) == 413);
  // A request that never ends is cut off (the connection closed, so roundtrip returns; a server
  // that never closed it would hold the test to ctest's timeout), and not before request_timeout_s:
  // a lower bound, which a loaded machine cannot break.
  const auto t0 = std::chrono::steady_clock::now();
  const std::string partial = roundtrip(port, "GET / HTTP/1.1\r\nHost: x");
  CHECK(std::chrono::steady_clock::now() - t0 >= std::chrono::milliseconds(950));
  CHECK(partial.empty());

  CHECK(status_of(get(port, "/../../etc/passwd")) == 400);
  CHECK(status_of(get(port, "/%2e%2e/%2e%2e/etc/passwd")) == 400);
  CHECK(status_of(get(port, "/etc/passwd")) == 404);
  CHECK(status_of(get(port, "/api/nothing")) == 404);
  CHECK(status_of(get(port, "/api/samples?from=yesterday")) == 400);
  CHECK(status_of(get(port, "/api/samples?max_points=0")) == 400);
  CHECK(status_of(get(port, "/api/samples?bogus=1")) == 400);
  const std::string post = roundtrip(port, "POST /api/status HTTP/1.1\r\n" + host + "Content-Length: 0\r\nConnection: close\r\n\r\n");
  CHECK(status_of(post) == 405);
  CHECK(post.find("Allow: GET, HEAD") != std::string::npos);
  CHECK(status_of(roundtrip(port, "DELETE /api/samples HTTP/1.1\r\n" + host + "Connection: close\r\n\r\n")) == 405);
  CHECK(status_of(roundtrip(port, "GET / HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n")) == 403);

  const std::vector<Sample> after = read_samples(db);
  CHECK(after.size() == before.size());
  CHECK(read_events(db).size() == 2);
}

TEST_CASE("a token guards everything; the page's query token becomes a cookie") {
  ScratchDir dir("web-token");
  const std::string db = dir.file("plant.sqlite");
  fill_db(db, 10);
  ServerOptions o;
  o.token = "t0ken";
  TestServer ts(db, o);
  const unsigned short port = ts.port();
  CHECK(status_of(get(port, "/")) == 401);
  CHECK(status_of(get(port, "/api/status")) == 401);
  CHECK(status_of(get(port, "/api/status", "Authorization: Bearer nope\r\n")) == 401);
  CHECK(status_of(get(port, "/api/status", "Authorization: Bearer t0ken\r\n")) == 200);
  const std::string r = get(port, "/?token=t0ken");
  CHECK(status_of(r) == 200);
  CHECK(r.find("Set-Cookie: auger_token=t0ken; Path=/; HttpOnly; SameSite=Strict") != std::string::npos);
  CHECK(status_of(get(port, "/api/samples", "Cookie: auger_token=t0ken\r\n")) == 200);
}

TEST_CASE("connections over the limit get 503 at once") {
  ScratchDir dir("web-limit");
  const std::string db = dir.file("plant.sqlite");
  fill_db(db, 10);
  ServerOptions o;
  o.max_connections = 2;
  TestServer ts(db, o);
  const int a = connect_to(ts.port());
  const int b = connect_to(ts.port());
  REQUIRE(reached([&] { return ts.server->counters().connections_open.load() == 2; }));
  const std::string r = get(ts.port(), "/api/status");
  CHECK(status_of(r) == 503);
  close(a);
  close(b);
  REQUIRE(reached([&] { return ts.server->counters().connections_open.load() == 0; }));
  CHECK(status_of(get(ts.port(), "/api/status")) == 200);
  CHECK(ts.server->counters().connections_refused.load() == 1);
}

TEST_CASE("the stream sends rows committed after it opened; a client that does not read is dropped") {
  ScratchDir dir("web-stream");
  const std::string db = dir.file("plant.sqlite");
  fill_db(db, 10);
  ServerOptions o;
  o.stream_queue_bytes = 64 * 1024;
  TestServer ts(db, o);
  const unsigned short port = ts.port();
  const int fd = connect_to(port);
  const std::string req = "GET /api/stream HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n\r\n";
  send(fd, req.data(), req.size(), MSG_NOSIGNAL);
  REQUIRE(reached([&] { return ts.server->counters().stream_clients.load() == 1; }));
  {
    Store store(db);
    Sample s;
    s.t_s = 2000.0;
    s.Q_tph = 7.5;
    store.add_sample(s);
    store.add_event(2000.0, "bus_off", "bus off");
    store.close();
  }
  std::string got;
  char buf[65536];
  const auto t0 = std::chrono::steady_clock::now();
  while ((got.find("event: samples") == std::string::npos || got.find("event: events") == std::string::npos) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {  // a watchdog
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  CHECK(got.find("Content-Type: text/event-stream") != std::string::npos);
  CHECK(got.find("event: samples") != std::string::npos);
  CHECK(got.find("7.5") != std::string::npos);
  CHECK(got.find("\"kind\":\"bus_off\"") != std::string::npos);

  // A client that never reads: its queue fills with status messages and it is dropped.
  const int slow = socket(AF_INET, SOCK_STREAM, 0);
  const int small = 2048;
  setsockopt(slow, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(connect(slow, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  send(slow, req.data(), req.size(), MSG_NOSIGNAL);
  {
    Store store(db);
    // Enough data to fill the kernel's socket buffers (megabytes on the loopback) and the queue.
    for (int k = 0; k < 300; ++k) {
      for (int i = 0; i < 2000; ++i) {
        Sample s;
        s.t_s = 3000.0 + k * 200 + i * 0.1;
        s.Q_tph = 1.0;
        store.add_sample(s);
      }
      store.commit();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (ts.server->counters().stream_dropped_slow.load() > 0) break;
    }
    store.close();
  }
  CHECK(reached([&] { return ts.server->counters().stream_dropped_slow.load() >= 1; }));
  close(slow);
}

TEST_CASE("listen addresses") {
  std::string a;
  unsigned short p = 0;
  parse_listen_address("127.0.0.1:8080", &a, &p);
  CHECK(a == "127.0.0.1");
  CHECK(p == 8080);
  parse_listen_address("[::1]:9", &a, &p);
  CHECK(a == "::1");
  parse_listen_address("localhost:80", &a, &p);
  CHECK(a == "127.0.0.1");
  CHECK_THROWS_AS(parse_listen_address("127.0.0.1", &a, &p), WebError);
  CHECK_THROWS_AS(parse_listen_address("example.com:80", &a, &p), WebError);
  CHECK_THROWS_AS(parse_listen_address("127.0.0.1:99999", &a, &p), WebError);
  CHECK(is_loopback_address("127.0.0.1"));
  CHECK(is_loopback_address("::1"));
  CHECK(!is_loopback_address("0.0.0.0"));
  CHECK(!is_loopback_address("192.168.1.10"));
  ScratchDir dir("web-missing");
  boost::asio::io_context io;
  CHECK_THROWS_AS(WebServer(io, dir.file("none.sqlite"), ServerOptions{}), StoreError);
}
