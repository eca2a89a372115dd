// `auger serve`: the plant page over a stored or replayed logger database, on an io_context of
// its own; `auger web-bench`, its load bench; and the page's options that `auger log --http` shares.
#include <csignal>
#include <iostream>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "auger/logger/web/server.hpp"
#include "auger/logger/web/web_bench.hpp"
#include "commands.hpp"
#include "http_flags.hpp"

namespace auger::cli {

void HttpFlags::add(CLI::App* cmd, const std::string& http_help) {
  cmd->add_option("--http", http, http_help);
  cmd->add_option("--token", token, "access token the page must present (needed for a non-loopback address)");
  cmd->add_flag("--allow-no-token", allow_no_token, "serve a non-loopback address without a token (not recommended)");
  cmd->add_option("--diagnosis", diagnosis, "diagnosis result to show (auger diagnose --json FILE)");
  cmd->add_option("--table-file", table, "table for the provenance when the database's path does not resolve here");
  cmd->add_option("--max-connections", max_connections, "most open connections (default 64)")->check(CLI::Range(1, 1024));
}

void HttpFlags::check() const {
  using namespace auger::logger::web;
  std::string address;
  unsigned short port = 0;
  parse_listen_address(http.empty() ? "127.0.0.1:8080" : http, &address, &port);
  if (!is_loopback_address(address) && token.empty() && !allow_no_token) {
    throw WebError("--http " + http + ": a non-loopback address needs --token (or --allow-no-token)");
  }
}

std::unique_ptr<logger::web::WebServer> HttpFlags::start(boost::asio::io_context& io, const std::string& db,
                                                         std::function<std::string()> live_status) const {
  using namespace auger::logger::web;
  check();
  ServerOptions so;
  parse_listen_address(http.empty() ? "127.0.0.1:8080" : http, &so.address, &so.port);
  so.token = token;
  so.max_connections = max_connections;
  so.data.diagnosis_path = diagnosis;
  so.data.table_path = table;
  so.live_status = std::move(live_status);
  return std::make_unique<WebServer>(io, db, so);
}

void HttpFlags::print_url(const logger::web::WebServer& server, std::ostream& out) const {
  out << "plant page: " << server.url() << (token.empty() ? "" : "?token=" + token)
      << "  (read-only; open it in a browser" << (token.empty() ? "" : "; the token is then kept in a cookie")
      << ")\n";
}

void register_serve_commands(CLI::App& app) {
  struct Opts {
    std::string db;
    HttpFlags flags;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("serve", "serve the plant page over a logger database (read-only)");
  cmd->add_option("--db", o->db, "logger database (SQLite), e.g. from auger replay or auger log")->required();
  o->flags.add(cmd, "ADDRESS:PORT to listen on (default 127.0.0.1:8080)");
  cmd->callback([o] {
    boost::asio::io_context io;
    std::unique_ptr<logger::web::WebServer> server = o->flags.start(io, o->db, {});
    // Ctrl-C or SIGTERM stops this command only: the signal set lives on its own io_context.
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int) {
      if (ec) return;
      server->stop();
      io.stop();
    });
    o->flags.print_url(*server, std::cout);
    std::cout << "serving " << o->db << "; Ctrl-C stops" << std::endl;
    io.run();
    server.reset();
    std::cout << "stopped" << std::endl;
  });

  auto b = std::make_shared<logger::web::WebBenchOptions>();
  CLI::App* bench = app.add_subcommand(
      "web-bench", "load bench: a live replay at full speed with and without many page clients on the loopback");
  bench->add_option("--log", b->log, "candump log to replay (default logger/sample/conveyor.log)");
  bench->add_option("--plant", b->plant, "plant file (default logger/sample/plant.toml)");
  bench->add_option("--db", b->db, "scratch database (replaced)");
  bench->add_option("--frames", b->frames, "frames per run (default 1000000)");
  bench->add_option("--stream-clients", b->stream_clients, "SSE clients that read (default 48)");
  bench->add_option("--slow-clients", b->slow_clients, "SSE clients that never read (default 8)");
  bench->add_option("--api-clients", b->api_clients, "clients looping over the JSON API (default 16)");
  bench->add_option("--max-seconds", b->max_seconds, "time limit per run (default 60)")->check(CLI::PositiveNumber);
  bench->callback([b] {
    const auto runs = logger::web::run_web_bench(*b);
    logger::web::print_web_bench(runs, std::cout);
    for (const auto& r : runs) {
      if (r.frames_lost != 0) throw CommandExit{2};
    }
  });
}

}  // namespace auger::cli
