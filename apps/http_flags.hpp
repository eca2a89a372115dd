#pragma once
// The plant page's command-line options, shared by `auger serve` and `auger log --http`.
#include <cstddef>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "auger/logger/web/server.hpp"

namespace auger::cli {

struct HttpFlags {
  std::string http;  ///< ADDRESS:PORT; "" = no page (log) / the default (serve)
  std::string token, diagnosis, table;
  bool allow_no_token = false;
  std::size_t max_connections = 64;

  /// Adds --http (with `http_help`), --token, --allow-no-token, --diagnosis, --table-file,
  /// --max-connections.
  void add(CLI::App* cmd, const std::string& http_help);
  /// Throws WebError for a bad --http or a LAN address without --token (or --allow-no-token).
  void check() const;
  /// Checks the flags and starts the server
  /// on `io` over `db`. Throws WebError / StoreError.
  std::unique_ptr<logger::web::WebServer> start(boost::asio::io_context& io, const std::string& db,
                                                std::function<std::string()> live_status) const;
  /// "plant page: http://127.0.0.1:8080/ (...)"
  void print_url(const logger::web::WebServer& server, std::ostream& out) const;
};

}  // namespace auger::cli
