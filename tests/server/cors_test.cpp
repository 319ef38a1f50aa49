// CORS: the allow-list (parsed like --cors-origins), and the answers of a server with one: allowed,
// refused and preflight requests, errors readable by an allowed page, and no headers when disabled.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cors.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server {
namespace {

CorsPolicy policy(std::string_view list) {
  std::string error;
  const std::optional<CorsPolicy> p = CorsPolicy::parse(list, error);
  EXPECT_TRUE(p.has_value()) << list << ": " << error;
  return p.value_or(CorsPolicy{});
}

// The value of `name` in the head of the raw response `raw`, as the server spells it ("" when absent).
std::string raw_header(const std::string& raw, const std::string& name) {
  const std::string head = raw.substr(0, raw.find("\r\n\r\n") + 2);
  const std::string key = "\r\n" + name + ": ";
  std::size_t at = head.find(key);
  if (at == std::string::npos) return "";
  at += key.size();
  return head.substr(at, head.find("\r\n", at) - at);
}

int raw_status(const std::string& raw) { return raw.starts_with("HTTP/1.1 ") ? std::stoi(raw.substr(9, 3)) : 0; }

// A refusal by the connection front: a problem document whose CORS headers let `origin` read it.
void expect_readable_refusal(const std::string& raw, int status, const std::string& origin, const std::string& request_id) {
  EXPECT_EQ(raw_status(raw), status) << raw;
  EXPECT_EQ(raw_header(raw, "Content-Type"), "application/problem+json") << raw;
  EXPECT_EQ(raw_header(raw, "Access-Control-Allow-Origin"), origin) << raw;
  EXPECT_EQ(raw_header(raw, "Access-Control-Expose-Headers"), "X-Request-Id, Allow, Retry-After") << raw;
  EXPECT_EQ(raw_header(raw, "Vary"), "Origin") << raw;
  EXPECT_EQ(raw_header(raw, "X-Request-Id"), request_id) << raw;  // the client's own, as on every answer
  const std::size_t body = raw.find("\r\n\r\n");
  ASSERT_NE(body, std::string::npos);
  const test::json p = test::json::parse(raw.substr(body + 4));
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["type"].get<std::string>().starts_with("urn:heave:problem:"));
  EXPECT_TRUE(p["errors"].is_array());
}

std::string parse_error(std::string_view list) {
  std::string error;
  EXPECT_FALSE(CorsPolicy::parse(list, error).has_value()) << list;
  return error;
}

TEST(CorsPolicy, ParsesACommaSeparatedListOfOrigins) {
  const CorsPolicy p = policy(" https://planner.example:8443 ,http://localhost:3000,,HTTP://Tools.Example");
  EXPECT_EQ(p.origins(), (std::vector<std::string>{"https://planner.example:8443", "http://localhost:3000", "http://tools.example"}));
  EXPECT_TRUE(p.allows("https://planner.example:8443"));
  EXPECT_TRUE(p.allows("http://TOOLS.example"));  // scheme and host are case-insensitive
  EXPECT_FALSE(p.allows("https://planner.example"));  // another port is another origin
  EXPECT_FALSE(p.allows("http://planner.example:8443"));  // another scheme too
  EXPECT_FALSE(p.allows("https://planner.example:8443.evil.example"));
  EXPECT_FALSE(p.allows(""));
  EXPECT_FALSE(p.allows("null"));
  EXPECT_EQ(p.describe(), "https://planner.example:8443,http://localhost:3000,http://tools.example");
  EXPECT_TRUE(policy("http://[::1]:8080").allows("http://[::1]:8080"));
}

TEST(CorsPolicy, NoneByDefaultAndStarForAny) {
  EXPECT_FALSE(CorsPolicy{}.enabled());
  EXPECT_FALSE(policy("").enabled());
  EXPECT_FALSE(policy(" , ").enabled());
  EXPECT_EQ(policy("").describe(), "none");
  EXPECT_TRUE(policy("*").allows("https://anything.example"));
  EXPECT_EQ(policy("*").describe(), "*");
}

TEST(CorsPolicy, RefusesWhatIsNotAnOrigin) {
  for (const char* bad : {"planner.example", "https://planner.example/", "https://planner.example/app", "ftp://x.example",
                          "https://", "https://host:port", "https://host:123456", "null", "https://a b.example"}) {
    EXPECT_NE(parse_error(bad).find("is not an origin"), std::string::npos) << bad;
  }
}

TEST(CorsPolicy, HeadersForAllowedRefusedAndPreflightRequests) {
  using Headers = std::vector<std::pair<std::string, std::string>>;
  const CorsPolicy p = policy("https://planner.example");
  EXPECT_EQ(CorsPolicy{}.headers("https://planner.example", false, ""), Headers{});
  EXPECT_EQ(p.headers("", false, ""), (Headers{{"Vary", "Origin"}}));
  EXPECT_EQ(p.headers("https://other.example", true, "POST, OPTIONS"), (Headers{{"Vary", "Origin"}}));
  EXPECT_EQ(p.headers("https://planner.example", false, ""),
            (Headers{{"Vary", "Origin"}, {"Access-Control-Allow-Origin", "https://planner.example"},
                     {"Access-Control-Expose-Headers", "X-Request-Id, Allow, Retry-After"}}));
  EXPECT_EQ(p.headers("https://planner.example", true, "POST, OPTIONS"),
            (Headers{{"Vary", "Origin"}, {"Access-Control-Allow-Origin", "https://planner.example"},
                     {"Access-Control-Allow-Methods", "POST, OPTIONS"}, {"Access-Control-Allow-Headers", "Content-Type, X-Request-Id"},
                     {"Access-Control-Max-Age", "600"}}));
}

class CorsServer : public ::testing::Test {
 protected:
  static test::TestServerOptions with(std::string_view list) {
    test::TestServerOptions o;
    o.cors = policy(list);
    return o;
  }
  test::TestServer server{with("https://planner.example, http://localhost:3000")};
  test::HttpClient client{server.port()};
  const std::string planner = "https://planner.example";
};

TEST_F(CorsServer, AnAllowedOriginGetsItsAnswerReadable) {
  const test::HttpResult r = client.post("/api/v1/plan", test::plan_request().dump(), "application/json", {{"Origin", planner}});
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Access-Control-Allow-Origin"), planner);
  EXPECT_EQ(r.header("Vary"), "Origin");
  EXPECT_EQ(r.header("Access-Control-Expose-Headers"), "X-Request-Id, Allow, Retry-After");
  EXPECT_FALSE(r.has_header("Access-Control-Allow-Credentials"));
  // ... and its refusals too, so that the page can show the field at fault.
  const test::HttpResult bad = client.post("/api/v1/plan", R"({"vehicle":{"preset":"remus-like"}})", "application/json", {{"Origin", planner}});
  EXPECT_EQ(bad.status, 422);
  EXPECT_EQ(bad.header("Access-Control-Allow-Origin"), planner);
  const test::HttpResult missing = client.get("/api/v1/nothing", {{"Origin", planner}});
  EXPECT_EQ(missing.status, 404);
  EXPECT_EQ(missing.header("Access-Control-Allow-Origin"), planner);
  const test::HttpResult other = client.get("/healthz", {{"Origin", "http://localhost:3000"}});
  EXPECT_EQ(other.header("Access-Control-Allow-Origin"), "http://localhost:3000");
}

TEST_F(CorsServer, ARefusedOriginIsAnsweredWithoutCorsHeaders) {
  // heave answers; the browser withholds the answer from the page for want of Access-Control-Allow-Origin.
  for (const char* origin : {"https://evil.example", "https://planner.example:8443", "null"}) {
    const test::HttpResult r = client.post("/api/v1/plan", test::plan_request().dump(), "application/json", {{"Origin", origin}});
    EXPECT_EQ(r.status, 200) << origin;
    EXPECT_FALSE(r.has_header("Access-Control-Allow-Origin")) << origin;
    EXPECT_EQ(r.header("Vary"), "Origin") << origin;  // a cache keys the answer by Origin
  }
  const test::HttpResult none = client.get("/healthz");
  EXPECT_FALSE(none.has_header("Access-Control-Allow-Origin"));
  EXPECT_EQ(none.header("Vary"), "Origin");
}

TEST_F(CorsServer, PreflightNamesTheMethodsHeadersAndMaxAge) {
  const test::HttpResult r = client.send("OPTIONS", "/api/v1/simulate", "", "",
                                         {{"Origin", planner}, {"Access-Control-Request-Method", "POST"},
                                          {"Access-Control-Request-Headers", "content-type, x-request-id"}});
  EXPECT_EQ(r.status, 204);
  EXPECT_EQ(r.body, "");
  EXPECT_EQ(r.header("Allow"), "POST, OPTIONS");
  EXPECT_EQ(r.header("Access-Control-Allow-Origin"), planner);
  EXPECT_EQ(r.header("Access-Control-Allow-Methods"), "POST, OPTIONS");
  EXPECT_EQ(r.header("Access-Control-Allow-Headers"), "Content-Type, X-Request-Id");
  EXPECT_EQ(r.header("Access-Control-Max-Age"), std::to_string(kCorsMaxAgeSeconds));
  EXPECT_EQ(r.header("Vary"), "Origin");
  const test::HttpResult get = client.send("OPTIONS", "/api/v1/vehicles", "", "", {{"Origin", planner}, {"Access-Control-Request-Method", "GET"}});
  EXPECT_EQ(get.header("Access-Control-Allow-Methods"), "GET, HEAD, OPTIONS");
}

TEST_F(CorsServer, PreflightFromARefusedOriginGetsNoPermission) {
  const test::HttpResult r = client.send("OPTIONS", "/api/v1/plan", "", "",
                                         {{"Origin", "https://evil.example"}, {"Access-Control-Request-Method", "POST"}});
  EXPECT_EQ(r.status, 204);
  EXPECT_EQ(r.header("Allow"), "POST, OPTIONS");
  for (const char* h : {"Access-Control-Allow-Origin", "Access-Control-Allow-Methods", "Access-Control-Allow-Headers", "Access-Control-Max-Age"}) {
    EXPECT_FALSE(r.has_header(h)) << h;
  }
  // A plain OPTIONS from an allowed origin is no preflight: no preflight headers.
  const test::HttpResult plain = client.send("OPTIONS", "/api/v1/plan", "", "", {{"Origin", planner}});
  EXPECT_EQ(plain.header("Access-Control-Allow-Origin"), planner);
  EXPECT_FALSE(plain.has_header("Access-Control-Allow-Methods"));
}

// The connection front refuses these before any handler sees them; a page on an allowed origin
// still reads why (and its own request id), as it does a handler's refusal.
TEST_F(CorsServer, TheFrontsOwnRefusalsAreReadableByAnAllowedOrigin) {
  const std::string fields = "Origin: " + planner + "\r\nX-Request-Id: page-7\r\n";
  std::string flood = "GET /healthz HTTP/1.1\r\nHost: x\r\n" + fields;
  for (int i = 0; i < 200; ++i) flood += "X-" + std::to_string(i) + ": y\r\n";
  const std::string post = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n" + fields;
  const std::vector<std::pair<std::string, int>> cases = {
      {flood + "\r\n", 431},
      {"GET /healthz HTTP/1.1\r\n" + fields + "X-Big: " + std::string(20000, 'a') + "\r\n\r\n", 431},
      {post + "Content-Length: 2\r\nContent-Length: 2\r\n\r\n{}", 400},
      {post + "Content-Length: 100000000\r\n\r\n", 413},
      {post + "Transfer-Encoding: gzip, chunked\r\n\r\n0\r\n\r\n", 501},
      {post + "Transfer-Encoding: chunked\r\n\r\n2\r\n{}\r\nzz\r\n", 400},
      {"GET /healthz HTTP/1.0\r\nHost: x\r\n" + fields + "Host: y\r\n\r\n", 400},
  };
  for (const auto& [request, status] : cases) {
    SCOPED_TRACE(request.substr(0, 200));
    expect_readable_refusal(test::raw_exchange(server.port(), request, 5000), status, planner, "page-7");
  }
  // An origin outside the list: the refusal varies by Origin and grants nothing.
  const std::string other = test::raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nOrigin: https://evil.example\r\nX-A : 1\r\n\r\n", 5000);
  EXPECT_EQ(raw_status(other), 400);
  EXPECT_EQ(raw_header(other, "Vary"), "Origin");
  EXPECT_EQ(raw_header(other, "Access-Control-Allow-Origin"), "");
}

TEST(CorsFront, ARequestCutAtItsDeadlineIsReadableByAnAllowedOrigin) {
  test::TestServerOptions o;
  o.cors = policy("https://planner.example");
  o.request_timeout_s = 1;
  test::TestServer server(o);
  // A body that stops short, and a head that stops short (its Origin line whole).
  test::RawConnection body(server.port()), head(server.port());
  ASSERT_TRUE(body.send("POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nOrigin: https://planner.example\r\n"
                        "Content-Type: application/json\r\nContent-Length: 10\r\n\r\n{\""));
  ASSERT_TRUE(head.send("GET /healthz HTTP/1.1\r\nOrigin: https://planner.example\r\nX-Request-Id: slow-1\r\nX-Slow: "));
  const std::string cut = body.receive(4000);
  expect_readable_refusal(cut, 408, "https://planner.example", raw_header(cut, "X-Request-Id"));
  EXPECT_EQ(raw_header(cut, "X-Request-Id").size(), 32u);  // none was sent: a fresh one
  expect_readable_refusal(head.receive(4000), 408, "https://planner.example", "slow-1");
}

// Beyond the connection limit the front refuses before reading a byte: there is no Origin to answer,
// and the refusal says so (Vary: Origin, no Access-Control-Allow-Origin).
TEST(CorsFront, ARefusalBeforeTheHeadArrivedVariesByOriginOnly) {
  test::TestServerOptions o;
  o.cors = policy("https://planner.example");
  o.max_connections = 1;
  test::TestServer server(o);
  test::RawConnection held(server.port());
  ASSERT_TRUE(held.connected());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // (adopted before the next one)
  const std::string raw = test::raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nOrigin: https://planner.example\r\n\r\n", 3000);
  EXPECT_EQ(raw_status(raw), 503) << raw;
  EXPECT_EQ(raw_header(raw, "Content-Type"), "application/problem+json");
  EXPECT_EQ(raw_header(raw, "Vary"), "Origin");
  EXPECT_EQ(raw_header(raw, "Access-Control-Allow-Origin"), "");
}

TEST(CorsDisabled, NoCorsHeadersAndTheSameOriginPageIsServed) {
  test::TestServer server;  // the default: no --cors-origins
  test::HttpClient client(server.port());
  const std::string self = "http://127.0.0.1:" + std::to_string(server.port());
  // A same-origin POST from the page carries Origin too: it is answered as any other.
  const test::HttpResult r = client.post("/api/v1/plan", test::plan_request().dump(), "application/json", {{"Origin", self}});
  EXPECT_EQ(r.status, 200);
  for (const char* h : {"Access-Control-Allow-Origin", "Vary", "Access-Control-Expose-Headers"}) EXPECT_FALSE(r.has_header(h)) << h;
  const test::HttpResult pre = client.send("OPTIONS", "/api/v1/plan", "", "", {{"Origin", "https://planner.example"}, {"Access-Control-Request-Method", "POST"}});
  EXPECT_EQ(pre.status, 204);
  EXPECT_FALSE(pre.has_header("Access-Control-Allow-Origin"));
}

TEST(CorsAny, StarAllowsEveryOrigin) {
  test::TestServerOptions o;
  o.cors = policy("*");
  test::TestServer server(o);
  test::HttpClient client(server.port());
  const test::HttpResult r = client.get("/api/v1/vehicles", {{"Origin", "https://anyone.example"}});
  EXPECT_EQ(r.header("Access-Control-Allow-Origin"), "*");
}

}  // namespace
}  // namespace heave::server
