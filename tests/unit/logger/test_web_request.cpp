// Request checks and routing of the plant page without sockets: bad queries, traversal,
// unknown endpoints, methods, header counts, hosts and tokens.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "auger/logger/web/request.hpp"

using namespace auger::logger::web;

namespace {
Routed get(const std::string& target, const AccessPolicy& policy = {}) {
  RequestInfo r;
  r.method = "GET";
  r.target = target;
  r.host = "127.0.0.1:8080";
  return route_request(r, policy);
}
}  // namespace

TEST_CASE("the page and its files are built in") {
  REQUIRE(find_asset("/") != nullptr);
  CHECK(std::string(find_asset("/")->path) == "/index.html");
  CHECK(find_asset("/app.js") != nullptr);
  CHECK(find_asset("/style.css") != nullptr);
  CHECK(find_asset("/nothing.js") == nullptr);
  const Asset* html = find_asset("/index.html");
  const std::string text(reinterpret_cast<const char*>(html->data), html->size);
  CHECK(text.find("/app.js") != std::string::npos);
  CHECK(std::string(html->content_type).find("text/html") == 0);
  CHECK(get("/").endpoint == Endpoint::kAsset);
  CHECK(get("/?last=300").endpoint == Endpoint::kAsset);
}

TEST_CASE("endpoints and their queries") {
  Routed r = get("/api/samples?from=10.5&to=20&max_points=500");
  REQUIRE(r.endpoint == Endpoint::kSamples);
  CHECK(r.range.from_s == 10.5);
  CHECK(r.range.to_s == 20.0);
  CHECK(r.range.max_points == 500);
  r = get("/api/samples");
  CHECK(r.endpoint == Endpoint::kSamples);
  CHECK(r.range.max_points == 1000);
  CHECK(!std::isfinite(r.range.from_s));
  r = get("/api/events?limit=5&from=1");
  CHECK(r.endpoint == Endpoint::kEvents);
  CHECK(r.range.limit == 5);
  CHECK(get("/api/status").endpoint == Endpoint::kStatus);
  CHECK(get("/api/stream").endpoint == Endpoint::kStream);
}

TEST_CASE("bad query parameters are 400 with the parameter named") {
  for (const char* target : {"/api/samples?from=abc", "/api/samples?to=1e999", "/api/samples?from=nan",
                             "/api/samples?max_points=1", "/api/samples?max_points=20001", "/api/samples?max_points=-5",
                             "/api/samples?max_points=12abc", "/api/samples?from=5&to=1", "/api/samples?from=1&from=2",
                             "/api/samples?colour=red", "/api/samples?limit=3", "/api/events?max_points=3",
                             "/api/events?limit=0", "/api/status?from=1", "/api/samples?from=%zz", "/api/samples?from=%00"}) {
    CAPTURE(target);
    const Routed r = get(target);
    CHECK(r.endpoint == Endpoint::kError);
    CHECK(r.status == 400);
    CHECK(!r.error.empty());
  }
  CHECK(get("/api/samples?from=abc").error.find("from") != std::string::npos);
  CHECK(get("/api/samples?max_points=1").error.find("max_points") != std::string::npos);
}

TEST_CASE("paths outside the served set are refused") {
  for (const char* target : {"/../etc/passwd", "/%2e%2e/etc/passwd", "/..%2fetc", "/./index.html", "//etc/passwd",
                             "/static/..\\..\\x", "/.git/config", "/api/../index.html", "/index.html%00"}) {
    CAPTURE(target);
    const Routed r = get(target);
    CHECK(r.endpoint == Endpoint::kError);
    CHECK(r.status == 400);
  }
  for (const char* target : {"/etc/passwd", "/index.htm", "/app.js.map", "/api", "/api/", "/api/samples/x", "/api/config"}) {
    CAPTURE(target);
    const Routed r = get(target);
    CHECK(r.endpoint == Endpoint::kError);
    CHECK(r.status == 404);
  }
  CHECK(get("http://example.com/").status == 400);  // absolute form is not served
  CHECK(get("*").status == 400);
}

TEST_CASE("read-only: only GET and HEAD") {
  RequestInfo r;
  r.target = "/api/status";
  r.host = "h";
  for (const char* m : {"POST", "PUT", "DELETE", "PATCH", "OPTIONS", "CONNECT", "TRACE"}) {
    r.method = m;
    const Routed out = route_request(r, {});
    CHECK(out.status == 405);
  }
  r.method = "HEAD";
  const Routed head = route_request(r, {});
  CHECK(head.endpoint == Endpoint::kStatus);
  CHECK(head.head);
}

TEST_CASE("too many header fields, a foreign Host") {
  RequestInfo r;
  r.method = "GET";
  r.target = "/";
  r.host = "127.0.0.1:8080";
  r.header_fields = 65;
  CHECK(route_request(r, {}).status == 431);
  r.header_fields = 3;
  AccessPolicy p;
  p.allowed_hosts = {"127.0.0.1:8080", "localhost:8080"};
  CHECK(route_request(r, p).endpoint == Endpoint::kAsset);
  r.host = "evil.example:8080";
  CHECK(route_request(r, p).status == 403);
  r.host = "";
  CHECK(route_request(r, p).status == 403);
}

TEST_CASE("the token: header, query (then a cookie) or cookie") {
  AccessPolicy p;
  p.token = "s3cret";
  RequestInfo r;
  r.method = "GET";
  r.target = "/api/status";
  CHECK(route_request(r, p).status == 401);
  r.authorization = "Bearer wrong";
  CHECK(route_request(r, p).status == 401);
  r.authorization = "Bearer s3cret";
  CHECK(route_request(r, p).endpoint == Endpoint::kStatus);
  r.authorization.clear();
  r.target = "/?token=s3cret";
  const Routed q = route_request(r, p);
  CHECK(q.endpoint == Endpoint::kAsset);
  CHECK(q.token_from_query);
  r.target = "/api/samples?token=s3cre";
  CHECK(route_request(r, p).status == 401);
  r.target = "/api/samples";
  r.cookie = "theme=dark; auger_token=s3cret";
  CHECK(route_request(r, p).endpoint == Endpoint::kSamples);
  r.cookie = "auger_token=s3cret2";
  CHECK(route_request(r, p).status == 401);
  CHECK(equal_constant_time("abc", "abc"));
  CHECK(!equal_constant_time("abc", "abd"));
  CHECK(!equal_constant_time("abc", "abcd"));
  CHECK(!equal_constant_time("", "a"));
}

TEST_CASE("query decoding") {
  std::string out;
  CHECK(percent_decode("a%20b+c", &out));
  CHECK(out == "a b c");
  CHECK(!percent_decode("%2", &out));
  CHECK(!percent_decode("%g0", &out));
  CHECK(!percent_decode("%00", &out));
  std::vector<std::pair<std::string, std::string>> kv;
  CHECK(parse_query("a=1&&b=&c", &kv));
  REQUIRE(kv.size() == 3);
  CHECK(kv[0] == std::make_pair(std::string("a"), std::string("1")));
  CHECK(kv[1].second.empty());
  CHECK(kv[2].first == "c");
}
