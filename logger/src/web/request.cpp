// Request checks and routing of the plant page (see request.hpp): no sockets, no database.
#include "auger/logger/web/request.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace auger::logger::web {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Routed refuse(int status, std::string why) {
  Routed r;
  r.endpoint = Endpoint::kError;
  r.status = status;
  r.error = std::move(why);
  return r;
}

bool parse_number(const std::string& text, double* out) {
  if (text.empty() || text.size() > 40) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parse_count(const std::string& text, std::size_t low, std::size_t high, std::size_t* out) {
  if (text.empty() || text.size() > 9) return false;
  std::size_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  if (v < low || v > high) return false;
  *out = v;
  return true;
}

// The token from a "Cookie: a=b; auger_token=T" header, or "".
std::string cookie_token(std::string_view cookie) {
  constexpr std::string_view kName = "auger_token=";
  std::size_t pos = 0;
  while (pos < cookie.size()) {
    while (pos < cookie.size() && (cookie[pos] == ' ' || cookie[pos] == ';')) ++pos;
    const std::size_t end = cookie.find(';', pos);
    const std::string_view item = cookie.substr(pos, end == std::string_view::npos ? end : end - pos);
    if (item.substr(0, kName.size()) == kName) return std::string(item.substr(kName.size()));
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return {};
}

}  // namespace

bool equal_constant_time(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  for (std::size_t i = 0; i < n; ++i) diff |= static_cast<unsigned>(static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]));
  return diff == 0;
}

bool percent_decode(std::string_view in, std::string* out) {
  out->clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    char c = in[i];
    if (c == '+') {
      c = ' ';
    } else if (c == '%') {
      if (i + 2 >= in.size()) return false;
      const int hi = hex_digit(in[i + 1]), lo = hex_digit(in[i + 2]);
      if (hi < 0 || lo < 0) return false;
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    }
    if (c == '\0') return false;
    out->push_back(c);
  }
  return true;
}

bool parse_query(std::string_view query, std::vector<std::pair<std::string, std::string>>* out) {
  out->clear();
  std::size_t pos = 0;
  while (pos <= query.size()) {
    const std::size_t end = query.find('&', pos);
    const std::string_view item = query.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      std::string key, value;
      if (!percent_decode(item.substr(0, eq), &key)) return false;
      if (eq != std::string_view::npos && !percent_decode(item.substr(eq + 1), &value)) return false;
      out->emplace_back(std::move(key), std::move(value));
    }
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return true;
}

Routed route_request(const RequestInfo& request, const AccessPolicy& policy) {
  const bool head = request.method == "HEAD";
  if (request.method != "GET" && !head) {
    return refuse(405, "method " + request.method + " not allowed: this server is read-only (GET, HEAD)");
  }
  if (request.header_fields > policy.max_header_fields) {
    return refuse(431, "too many header fields (" + std::to_string(request.header_fields) + ", at most " +
                           std::to_string(policy.max_header_fields) + ")");
  }
  if (!policy.allowed_hosts.empty()) {
    bool ok = false;
    for (const std::string& h : policy.allowed_hosts) ok = ok || h == request.host;
    if (!ok) return refuse(403, "Host '" + request.host.substr(0, 100) + "' is not this server's address");
  }
  const std::string& target = request.target;
  if (target.empty() || target[0] != '/') return refuse(400, "request target must be a path starting with /");
  const std::size_t qmark = target.find('?');
  const std::string path = target.substr(0, qmark);
  const std::string_view query =
      qmark == std::string::npos ? std::string_view() : std::string_view(target).substr(qmark + 1);
  // The served set is a fixed list of names: anything that could name another file is refused
  // before the lookup, so no decoding can turn it into one.
  for (char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F || c == '\\' || c == '%') {
      return refuse(400, "path with escapes or control characters refused");
    }
  }
  if (path.find("/.") != std::string::npos || path.find("//") != std::string::npos) {
    return refuse(400, "path with dot segments or empty segments refused");
  }
  if (target.find('#') != std::string::npos) return refuse(400, "fragment in the request target");

  std::vector<std::pair<std::string, std::string>> params;
  if (!parse_query(query, &params)) return refuse(400, "bad percent-escape in the query");

  std::string query_token;
  bool have_query_token = false;
  Routed r;
  r.head = head;
  if (path.rfind("/api/", 0) == 0) {
    if (path == "/api/samples") r.endpoint = Endpoint::kSamples;
    else if (path == "/api/events") r.endpoint = Endpoint::kEvents;
    else if (path == "/api/status") r.endpoint = Endpoint::kStatus;
    else if (path == "/api/stream") r.endpoint = Endpoint::kStream;
    else return refuse(404, "unknown endpoint " + path + " (known: /api/samples, /api/events, /api/status, /api/stream)");
  } else {
    r.asset = find_asset(path);
    if (r.asset == nullptr) return refuse(404, "no such page: " + path);
    r.endpoint = Endpoint::kAsset;
  }

  bool seen_from = false, seen_to = false, seen_max = false, seen_limit = false;
  for (const auto& [key, value] : params) {
    auto once = [&](bool* seen) -> bool {
      if (*seen) return false;
      *seen = true;
      return true;
    };
    if (key == "token") {
      if (have_query_token) return refuse(400, "query parameter 'token' given twice");
      have_query_token = true;
      query_token = value;
      continue;
    }
    const bool range_endpoint = r.endpoint == Endpoint::kSamples || r.endpoint == Endpoint::kEvents;
    if (range_endpoint && key == "from") {
      if (!once(&seen_from)) return refuse(400, "query parameter 'from' given twice");
      if (!parse_number(value, &r.range.from_s)) return refuse(400, "from: not a finite number of seconds: '" + value.substr(0, 40) + "'");
    } else if (range_endpoint && key == "to") {
      if (!once(&seen_to)) return refuse(400, "query parameter 'to' given twice");
      if (!parse_number(value, &r.range.to_s)) return refuse(400, "to: not a finite number of seconds: '" + value.substr(0, 40) + "'");
    } else if (r.endpoint == Endpoint::kSamples && key == "max_points") {
      if (!once(&seen_max)) return refuse(400, "query parameter 'max_points' given twice");
      if (!parse_count(value, 2, 20000, &r.range.max_points)) return refuse(400, "max_points: an integer from 2 to 20000, not '" + value.substr(0, 40) + "'");
    } else if (r.endpoint == Endpoint::kEvents && key == "limit") {
      if (!once(&seen_limit)) return refuse(400, "query parameter 'limit' given twice");
      if (!parse_count(value, 1, 10000, &r.range.limit)) return refuse(400, "limit: an integer from 1 to 10000, not '" + value.substr(0, 40) + "'");
    } else if (r.endpoint == Endpoint::kAsset || r.endpoint == Endpoint::kStream) {
      // The page's own address may carry view settings (range, follow) that only the script reads.
      continue;
    } else {
      return refuse(400, "unknown query parameter '" + key.substr(0, 40) + "' for " + path);
    }
  }
  if (r.range.from_s > r.range.to_s) return refuse(400, "from is after to");

  if (!policy.token.empty()) {
    std::string presented;
    const std::string& auth = request.authorization;
    if (auth.rfind("Bearer ", 0) == 0) presented = auth.substr(7);
    else if (have_query_token) presented = query_token;
    else presented = cookie_token(request.cookie);
    if (!equal_constant_time(presented, policy.token)) {
      return refuse(401, "a token is needed: open the page as /?token=... or send 'Authorization: Bearer ...'");
    }
    r.token_from_query = have_query_token;
  }
  return r;
}

}  // namespace auger::logger::web
