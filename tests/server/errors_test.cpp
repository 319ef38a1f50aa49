// Every refusal is a problem document (RFC 9457) with the right status, and bad input never costs
// more than the limits allow nor gives a 500.
#include <gtest/gtest.h>

#include "heave/api/limits.hpp"
#include "heave/limits.hpp"
#include "support/http_client.hpp"
#include "transport_problems.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

json expect_problem(const HttpResult& r, int status) {
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.header("Content-Type"), "application/problem+json");
  const json p = json::parse(r.body);
  EXPECT_EQ(p["status"], status);
  EXPECT_TRUE(p["type"].get<std::string>().starts_with("urn:heave:problem:"));
  EXPECT_FALSE(p["title"].get<std::string>().empty());
  EXPECT_FALSE(p["detail"].get<std::string>().empty());
  EXPECT_TRUE(p["errors"].is_array());
  return p;
}

// The response head and body of a raw exchange, and how many responses it holds.
int count_responses(const std::string& raw) {
  int n = 0;
  for (std::size_t at = raw.find("HTTP/1.1 "); at != std::string::npos; at = raw.find("HTTP/1.1 ", at + 1)) ++n;
  return n;
}

// The whole response (head and Content-Length body) has arrived.
bool response_complete(const std::string& r) {
  const std::size_t head_end = r.find("\r\n\r\n");
  const std::size_t at = r.find("Content-Length: ");
  if (head_end == std::string::npos || at == std::string::npos) return false;
  return r.size() >= head_end + 4 + std::stoul(r.substr(at + 16));
}

class Errors : public ::testing::Test {
 protected:
  TestServer server;
  HttpClient client{server.port()};
};

TEST_F(Errors, MalformedJsonIs400) {
  const json p = expect_problem(client.post("/api/v1/plan", "{\"vehicle\": "), 400);
  EXPECT_EQ(p["type"], "urn:heave:problem:malformed-json");
  EXPECT_NE(p["detail"].get<std::string>().find("byte"), std::string::npos);
}

TEST_F(Errors, EmptyBodyIs400) { expect_problem(client.post("/api/v1/schedule", ""), 400); }

TEST_F(Errors, NestingDeeperThanTheLimitIs400) {
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  const json p = expect_problem(client.post("/api/v1/plan", "{\"a\":" + deep + "}"), 400);
  EXPECT_NE(p["detail"].get<std::string>().find(std::to_string(api::kMaxJsonDepth)), std::string::npos);
}

TEST_F(Errors, InvalidValuesAre422WithEveryField) {
  json req = plan_request();
  req["thrust"]["min_n"] = "thirty";
  req["target_depth_m"] = 1e9;
  req["max_speed"] = 1;  // misspelt
  const json p = expect_problem(client.post("/api/v1/plan", req.dump()), 422);
  std::vector<std::string> fields;
  for (const auto& e : p["errors"]) fields.push_back(e["field"]);
  EXPECT_EQ(fields.size(), 3u) << p.dump();
  EXPECT_NE(std::find(fields.begin(), fields.end(), "/thrust/min_n"), fields.end());
  EXPECT_NE(std::find(fields.begin(), fields.end(), "/target_depth_m"), fields.end());
  EXPECT_NE(std::find(fields.begin(), fields.end(), "/max_speed"), fields.end());
}

TEST_F(Errors, SampleAndLegLimitsAreNamedInThe422) {
  const json samples = expect_problem(client.post("/api/v1/plan", plan_request(10, api::kMaxSamples + 1).dump()), 422);
  EXPECT_EQ(samples["errors"][0]["field"], "/samples");
  EXPECT_NE(samples["errors"][0]["message"].get<std::string>().find(std::to_string(api::kMaxSamples)), std::string::npos);
  const json legs = expect_problem(client.post("/api/v1/schedule", schedule_request(kValidRange.max_legs + 1).dump()), 422);
  EXPECT_EQ(legs["errors"][0]["field"], "/legs");
  EXPECT_NE(legs["errors"][0]["message"].get<std::string>().find(std::to_string(kValidRange.max_legs)), std::string::npos);
  // At the limits themselves the requests are served.
  EXPECT_EQ(client.post("/api/v1/plan", plan_request(10, api::kMaxSamples).dump()).status, 200);
  EXPECT_EQ(client.post("/api/v1/schedule", schedule_request(kValidRange.max_legs, 10).dump()).status, 200);
}

TEST_F(Errors, UnknownPathsAre404) {
  const json p = expect_problem(client.get("/api/v1/nothing"), 404);
  EXPECT_NE(p["detail"].get<std::string>().find("/api/v1/nothing"), std::string::npos);
  expect_problem(client.post("/api/v2/plan", plan_request().dump()), 404);
  expect_problem(client.get("/"), 404);  // no --web-root
  expect_problem(client.get("/api/v1/plan/"), 404);
}

TEST_F(Errors, KnownPathsWithTheWrongMethodAre405WithAllow) {
  for (const char* method : {"GET", "DELETE", "PUT", "PATCH"}) {
    const HttpResult r = client.send(method, "/api/v1/plan", method[0] == 'P' ? "{}" : "", method[0] == 'P' ? "application/json" : "");
    expect_problem(r, 405);
    EXPECT_EQ(r.header("Allow"), "POST, OPTIONS") << method;
  }
  const HttpResult post = client.post("/api/v1/vehicles", "{}");
  expect_problem(post, 405);
  EXPECT_EQ(post.header("Allow"), "GET, HEAD, OPTIONS");
  EXPECT_EQ(client.get("/healthz").status, 200);  // the connection is still usable
}

TEST_F(Errors, WrongContentTypesAre415) {
  const std::string body = plan_request().dump();
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "application/jsonx", "application/json; charset=latin1"}) {
    const json p = expect_problem(client.post("/api/v1/plan", body, type), 415);
    EXPECT_EQ(p["type"], "urn:heave:problem:unsupported-media-type") << type;
  }
  const json missing = expect_problem(client.send("POST", "/api/v1/plan", body), 415);  // no Content-Type
  EXPECT_NE(missing["detail"].get<std::string>().find("application/json"), std::string::npos);
  expect_problem(client.post("/api/v1/plan", body, "application/json", {{"Content-Encoding", "gzip"}}), 415);
}

TEST_F(Errors, BodiesOverTheLimitAre413NamingIt) {
  const std::string big(api::kMaxBodyBytes + 1, ' ');
  const json p = expect_problem(client.post("/api/v1/plan", big), 413);
  EXPECT_NE(p["detail"].get<std::string>().find(std::to_string(big.size()) + " bytes"), std::string::npos);
  const std::string limit = std::to_string(api::kMaxBodyBytes);
  EXPECT_NE(p["detail"].get<std::string>().find(limit), std::string::npos);
  EXPECT_EQ(p["errors"][0]["code"], "size");
  // Exactly at the limit the body is read (and refused for what it is: not JSON).
  expect_problem(client.post("/api/v1/plan", std::string(api::kMaxBodyBytes, ' ')), 400);
}

TEST_F(Errors, ChunkedBodiesOverTheLimitAre413) {
  // httplib 0.11 does not bound chunked bodies; the server does while reading.
  const std::size_t size = api::kMaxBodyBytes + 1;
  char chunk_head[32];
  std::snprintf(chunk_head, sizeof chunk_head, "%zx\r\n", size);
  const std::string request = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                              "Transfer-Encoding: chunked\r\n\r\n" +
                              std::string(chunk_head) + std::string(size, ' ') + "\r\n0\r\n\r\n";
  RawConnection c(server.port());
  c.send(request);
  const std::string raw = c.receive(3000, response_complete);
  EXPECT_EQ(raw.rfind("HTTP/1.1 413 ", 0), 0u) << raw.substr(0, 200);
  EXPECT_NE(raw.find(std::to_string(api::kMaxBodyBytes)), std::string::npos);
}

TEST_F(Errors, ChunkedBodiesWithinTheLimitAreServed) {
  const std::string body = plan_request().dump();
  char head[32];
  std::snprintf(head, sizeof head, "%zx\r\n", body.size());
  const std::string request = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                              "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n" +
                              std::string(head) + body + "\r\n0\r\n\r\n";
  const std::string raw = raw_exchange(server.port(), request);
  EXPECT_EQ(raw.rfind("HTTP/1.1 200 ", 0), 0u) << raw.substr(0, 200);
  EXPECT_NE(raw.find("\"duration_s\""), std::string::npos);
}

TEST_F(Errors, ARefusedBodyIsDrainedNeverParsedAsTheNextRequest) {
  // The body of a refused request (here a whole second request) is read and discarded: the
  // connection stays usable and the body is never taken for a request.
  const std::string smuggled = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
  RawConnection c(server.port());
  ASSERT_TRUE(c.send("POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: text/plain\r\nContent-Length: " +
                     std::to_string(smuggled.size()) + "\r\n\r\n" + smuggled));
  const std::string first = c.receive(3000, response_complete);
  EXPECT_EQ(first.rfind("HTTP/1.1 415 ", 0), 0u) << first;
  EXPECT_EQ(count_responses(first), 1) << first;
  EXPECT_EQ(first.find("Connection: close"), std::string::npos);
  ASSERT_TRUE(c.send("GET /readyz HTTP/1.1\r\nHost: x\r\n\r\n"));
  const std::string second = c.receive(3000, response_complete);
  EXPECT_EQ(second.rfind("HTTP/1.1 200 ", 0), 0u) << second;
  EXPECT_NE(second.find("ready"), std::string::npos);
}

TEST_F(Errors, ABodyTooLargeToDrainIsRefusedAtOnceAndTheConnectionClosed) {
  RawConnection c(server.port());
  ASSERT_TRUE(c.send("POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     "Content-Length: 104857600\r\n\r\n{\"vehicle\":"));
  const std::string raw = c.receive(3000);  // until the server closes
  EXPECT_EQ(raw.rfind("HTTP/1.1 413 ", 0), 0u) << raw;
  EXPECT_NE(raw.find("Connection: close"), std::string::npos);
  EXPECT_NE(raw.find("104857600 bytes"), std::string::npos);
  EXPECT_TRUE(response_complete(raw));
}

TEST_F(Errors, KeepAliveGoesOnAfterARefusal) {
  RawConnection c(server.port());
  ASSERT_TRUE(c.send("GET /nowhere HTTP/1.1\r\nHost: x\r\n\r\n"));
  EXPECT_EQ(c.receive(3000, response_complete).rfind("HTTP/1.1 404 ", 0), 0u);
  ASSERT_TRUE(c.send("DELETE /api/v1/plan HTTP/1.1\r\nHost: x\r\n\r\n"));
  EXPECT_EQ(c.receive(3000, response_complete).rfind("HTTP/1.1 405 ", 0), 0u);
  ASSERT_TRUE(c.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"));
  EXPECT_EQ(c.receive(3000, response_complete).rfind("HTTP/1.1 200 ", 0), 0u);
}

TEST_F(Errors, BrokenHttpIs400AsAProblem) {
  RawConnection c(server.port());
  c.send("BREW /pot HTTP/1.1\r\n\r\n");
  const std::string raw = c.receive(3000, response_complete);
  EXPECT_EQ(raw.rfind("HTTP/1.1 400 ", 0), 0u) << raw;
  EXPECT_NE(raw.find("application/problem+json"), std::string::npos);
  EXPECT_NE(raw.find("X-Request-Id: "), std::string::npos);
}

TEST_F(Errors, ABadContentLengthIs400) {
  const std::string raw = raw_exchange(server.port(), "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                                      "Content-Length: 12abc\r\n\r\n{}");
  EXPECT_EQ(raw.rfind("HTTP/1.1 400 ", 0), 0u) << raw;
}

TEST_F(Errors, HostileInputsNeverGive500) {
  const std::vector<std::string> bodies = {
      "null", "[]", "\"plan\"", "1e999", "{\"vehicle\":null}", "{\"samples\":1.5}", "{\"samples\":-1}",
      "{\"samples\":99999999999999999999999}", "{\"target_depth_m\":\"NaN\"}", std::string("{\"a\":\"\xff\xfe\"}"),
      "{\"vehicle\":{\"preset\":\"" + std::string(10000, 'x') + "\"}}", std::string(5000, '{'), "{\"legs\":{}}",
  };
  for (const std::string& b : bodies) {
    for (const char* path : {"/api/v1/plan", "/api/v1/schedule"}) {
      const HttpResult r = client.post(path, b);
      ASSERT_TRUE(r.ok) << b.substr(0, 80);
      EXPECT_TRUE(r.status == 400 || r.status == 422) << r.status << " " << b.substr(0, 80);
      EXPECT_EQ(r.header("Content-Type"), "application/problem+json");
    }
  }
}

}  // namespace
}  // namespace heave::server::test

namespace heave::server::test {
namespace {

TEST(HandlerFailures, AThrowingHandlerGivesA500ProblemAndAnErrorLine) {
  TestServerOptions options;
  options.log_format = LogFormat::Json;
  options.routes.push_back(post("/test/throws", [](std::string_view) -> api::Response { throw std::runtime_error("boom"); }));
  TestServer server(std::move(options));
  HttpClient client(server.port());
  const json p = expect_problem(client.post("/test/throws", "{}"), 500);
  EXPECT_EQ(p["type"], "urn:heave:problem:internal-error");
  EXPECT_EQ(p["detail"].get<std::string>().find("boom"), std::string::npos);  // internals stay in the log
  EXPECT_TRUE(eventually([&] {
    for (const std::string& l : server.log_lines()) {
      const json j = json::parse(l);
      if (j["event"] == "handler_exception" && j["what"] == "boom" && j["level"] == "error") return true;
    }
    return false;
  }));
  EXPECT_EQ(client.get("/healthz").status, 200);
}

}  // namespace
}  // namespace heave::server::test

namespace heave::server::test {
namespace {

TEST(RouteLimits, ARouteMayHaveItsOwnBodyLimit) {
  TestServerOptions options;
  options.routes.push_back(post("/test/small", [](std::string_view body) {
    return api::Response{200, "application/json", std::to_string(body.size())};
  }, 100));
  TestServer server(std::move(options));
  HttpClient client(server.port());
  EXPECT_EQ(client.post("/test/small", std::string(100, ' ')).body, "100");
  const json p = expect_problem(client.post("/test/small", std::string(101, ' ')), 413);
  EXPECT_NE(p["detail"].get<std::string>().find("the limit is 100 bytes"), std::string::npos);
  EXPECT_EQ(client.post("/api/v1/plan", std::string(101, ' ')).status, 400);  // others keep theirs
}

// Every status the connection front writes itself has its own problem type (none is the catch-all
// http-error), so a client narrows it by type as it does a handler's refusal.
TEST(TransportProblems, EveryFrontRefusalHasItsOwnProblemType) {
  for (const int status : {400, 408, 413, 414, 431, 500, 501, 503, 505}) {
    const api::Response r = front_refusal(status, "why", 1024);
    EXPECT_EQ(r.status, status);
    EXPECT_EQ(r.content_type, "application/problem+json");
    const json p = json::parse(r.body);
    EXPECT_EQ(p["status"], status);
    EXPECT_NE(p["type"], "urn:heave:problem:http-error") << status;
    EXPECT_TRUE(p["errors"].is_array());
  }
  EXPECT_EQ(json::parse(front_refusal(500, "why", 1024).body)["type"], "urn:heave:problem:internal-error");
}

}  // namespace
}  // namespace heave::server::test
