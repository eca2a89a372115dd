#pragma once
/// Request checks and routing of the plant page's HTTP server, without sockets: what a request
/// may see, which endpoint answers it, and its parsed query. Runs on the I/O thread, so it
/// never touches the database. Every refusal is a status code with one readable sentence:
///   400 malformed target, percent-encoded or dot segments, bad or unknown query parameters
///   401 a token is configured and the request does not carry it
///   403 a Host header that is not the server's own (DNS rebinding guard)
///   404 a path outside the served set        405 a method other than GET or HEAD
///   431 too many header fields               (oversized headers and bodies: see server.hpp)
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace auger::logger::web {

/// One file of the page, built into the binary (assets.cpp is generated from logger/web/).
struct Asset {
  const char* path;          ///< e.g. "/app.js"
  const char* content_type;  ///< e.g. "text/javascript; charset=utf-8"
  const unsigned char* data;
  std::size_t size;
};
/// The asset served at `path` ("/" is "/index.html"), or nullptr.
const Asset* find_asset(std::string_view path);
/// Every built-in asset (for tests and the server's listing).
const std::vector<Asset>& all_assets();

/// Who may ask. Empty token: none needed. Empty allowed_hosts: any Host header.
struct AccessPolicy {
  std::string token;
  std::vector<std::string> allowed_hosts;  ///< exact Host header values, e.g. "127.0.0.1:8080"
  std::size_t max_header_fields = 64;
};

/// What the server read from the request line and headers.
struct RequestInfo {
  std::string method;         ///< "GET"
  std::string target;         ///< "/api/samples?from=1&to=2"
  std::string host;           ///< Host header ("" when absent)
  std::string authorization;  ///< Authorization header
  std::string cookie;         ///< Cookie header
  std::size_t header_fields = 0;
};

enum class Endpoint { kError, kAsset, kSamples, kEvents, kStatus, kStream };

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// /api/samples and /api/events: a time range in the store's seconds (t_s), absent ends open.
struct RangeQuery {
  double from_s = -kNoLimit;
  double to_s = kNoLimit;
  std::size_t max_points = 1000;  ///< samples: points per series (2..20000)
  std::size_t limit = 1000;       ///< events: the latest this many (1..10000)
};

struct Routed {
  Endpoint endpoint = Endpoint::kError;
  int status = 200;               ///< for kError, the status to answer with
  std::string error;              ///< for kError, one sentence
  const Asset* asset = nullptr;   ///< for kAsset
  RangeQuery range;
  bool head = false;              ///< HEAD: headers only
  bool token_from_query = false;  ///< answer with a cookie so that the page's requests carry it
};

/// Decodes %XX and '+' of a query component. False on a bad escape or a NUL byte.
bool percent_decode(std::string_view in, std::string* out);
/// Splits "a=1&b=2" into decoded pairs. False on a bad escape.
bool parse_query(std::string_view query, std::vector<std::pair<std::string, std::string>>* out);

/// Checks and routes one request. Pure: the same input always gives the same answer.
Routed route_request(const RequestInfo& request, const AccessPolicy& policy);

/// Compares without an early exit, so the time taken does not tell how much of a token matched.
bool equal_constant_time(std::string_view a, std::string_view b);

}  // namespace auger::logger::web
