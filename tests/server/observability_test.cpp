// Metrics count what was served, request ids are echoed or made, every request is logged once.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "metrics.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

// The value of one series in a scrape, or -1 when the series is absent.
double series(const std::string& scrape, const std::string& name_and_labels) {
  const std::string prefix = name_and_labels + " ";
  for (std::size_t at = scrape.find(prefix); at != std::string::npos; at = scrape.find(prefix, at + 1)) {
    if (at == 0 || scrape[at - 1] == '\n') return std::stod(scrape.substr(at + prefix.size()));
  }
  return -1;
}

TEST(Metrics, ARequestIncrementsItsRouteMethodAndStatus) {
  TestServer server;
  HttpClient client(server.port());
  const std::string ok = R"(heave_http_requests_total{route="/api/v1/plan",method="POST",status="200"})";
  const std::string bad = R"(heave_http_requests_total{route="/api/v1/plan",method="POST",status="422"})";
  const std::string count = R"(heave_http_request_duration_seconds_count{route="/api/v1/plan"})";
  EXPECT_EQ(series(client.get("/metrics").body, ok), -1);  // no such request yet
  ASSERT_EQ(client.post("/api/v1/plan", plan_request().dump()).status, 200);
  ASSERT_EQ(client.post("/api/v1/plan", plan_request().dump()).status, 200);
  ASSERT_EQ(client.post("/api/v1/plan", R"({"target_depth_m":1})").status, 422);
  // Same connection, so the same worker: the previous requests are recorded before this one starts.
  const std::string scrape = client.get("/metrics").body;
  EXPECT_EQ(series(scrape, ok), 2);
  EXPECT_EQ(series(scrape, bad), 1);
  EXPECT_EQ(series(scrape, count), 3);
  EXPECT_EQ(series(scrape, R"(heave_http_request_duration_seconds_bucket{route="/api/v1/plan",le="+Inf"})"), 3);
  EXPECT_EQ(series(scrape, R"(heave_http_requests_total{route="/metrics",method="GET",status="200"})"), 1);
  EXPECT_GT(series(scrape, R"(heave_http_response_bytes_total{route="/api/v1/plan"})"), 0);
}

TEST(Metrics, UnknownPathsShareOneLabel) {
  TestServer server;
  HttpClient client(server.port());
  for (int i = 0; i < 5; ++i) client.get("/probe/" + std::to_string(i));
  const std::string scrape = client.get("/metrics").body;
  EXPECT_EQ(series(scrape, R"(heave_http_requests_total{route="unmatched",method="GET",status="404"})"), 5);
  EXPECT_EQ(scrape.find("/probe/"), std::string::npos);
}

TEST(Metrics, HistogramBucketsAreCumulative) {
  Metrics m({"/a"});
  m.request_started();
  m.request_finished(0, Metrics::method_index("GET"), 200, 50'000, 10);       // 50 us
  m.request_started();
  m.request_finished(0, Metrics::method_index("GET"), 200, 3'000'000, 10);    // 3 ms
  m.request_started();
  m.request_finished(0, Metrics::method_index("BREW"), 777, 60'000'000'000, 10);  // 60 s, odd status
  const std::string s = m.render("v");
  EXPECT_EQ(series(s, R"(heave_http_request_duration_seconds_bucket{route="/a",le="0.0001"})"), 1);
  EXPECT_EQ(series(s, R"(heave_http_request_duration_seconds_bucket{route="/a",le="0.005"})"), 2);
  EXPECT_EQ(series(s, R"(heave_http_request_duration_seconds_bucket{route="/a",le="10"})"), 2);
  EXPECT_EQ(series(s, R"(heave_http_request_duration_seconds_bucket{route="/a",le="+Inf"})"), 3);
  EXPECT_NEAR(series(s, R"(heave_http_request_duration_seconds_sum{route="/a"})"), 60.00305, 1e-9);
  EXPECT_EQ(series(s, R"(heave_http_requests_total{route="/a",method="other",status="500"})"), 1);
  EXPECT_EQ(series(s, "heave_http_requests_in_flight"), 0);
  EXPECT_EQ(series(s, R"(heave_http_response_bytes_total{route="/a"})"), 30);
}

TEST(RequestId, ASaneClientIdIsEchoedAndLogged) {
  TestServer server;
  HttpClient client(server.port());
  const HttpResult r = client.get("/healthz", {{"X-Request-Id", "planner-42.run:7"}});
  EXPECT_EQ(r.header("X-Request-Id"), "planner-42.run:7");
  EXPECT_TRUE(eventually([&] {
    for (const std::string& line : server.log_lines()) {
      if (line.find("request_id=planner-42.run:7") != std::string::npos) return true;
    }
    return false;
  }));
}

TEST(RequestId, AnInsaneClientIdIsReplacedByAGeneratedOne) {
  TestServer server;
  HttpClient client(server.port());
  for (const std::string& bad : {std::string(200, 'a'), std::string("a b"), std::string("x\"y"), std::string("<script>")}) {
    const std::string id = client.get("/healthz", {{"X-Request-Id", bad}}).header("X-Request-Id");
    EXPECT_NE(id, bad);
    EXPECT_TRUE(std::regex_match(id, std::regex("[0-9a-f]{32}"))) << id;
  }
}

TEST(RequestId, GeneratedIdsAreUnique) {
  TestServer server;
  HttpClient client(server.port());
  std::set<std::string> ids;
  for (int i = 0; i < 50; ++i) ids.insert(client.get("/healthz").header("X-Request-Id"));
  EXPECT_EQ(ids.size(), 50u);
}

TEST(AccessLog, OneTextLinePerRequestWithItsFields) {
  TestServer server;
  HttpClient client(server.port());
  const HttpResult r = client.post("/api/v1/plan", plan_request().dump(), "application/json", {{"X-Request-Id", "t-1"}});
  ASSERT_EQ(r.status, 200);
  std::string line;
  ASSERT_TRUE(eventually([&] {
    for (const std::string& l : server.log_lines()) {
      if (l.find(" access ") != std::string::npos) line = l;
    }
    return !line.empty();
  }));
  EXPECT_TRUE(std::regex_search(line, std::regex(R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{6}Z info access )"))) << line;
  EXPECT_NE(line.find("method=POST path=/api/v1/plan status=200 duration_ms="), std::string::npos) << line;
  EXPECT_NE(line.find(" bytes=" + std::to_string(r.body.size()) + " "), std::string::npos) << line;
  EXPECT_NE(line.find(" request_id=t-1 "), std::string::npos) << line;
}

TEST(AccessLog, JsonLinesAreJsonWithEscapedClientText) {
  TestServerOptions options;
  options.log_format = LogFormat::Json;
  TestServer server(std::move(options));
  HttpClient client(server.port());
  client.get("/a%22b%0Ac");  // a quote and a newline in the path
  json entry;
  ASSERT_TRUE(eventually([&] {
    for (const std::string& l : server.log_lines()) {
      const json j = json::parse(l);  // every line is one JSON object
      if (j["event"] == "access") entry = j;
    }
    return !entry.is_null();
  }));
  EXPECT_EQ(entry["level"], "info");
  EXPECT_EQ(entry["method"], "GET");
  EXPECT_EQ(entry["path"], "/a\"b\nc");
  EXPECT_EQ(entry["status"], 400);  // a control byte in the path
  EXPECT_TRUE(entry["duration_ms"].is_number());
  EXPECT_TRUE(entry["bytes"].is_number());
  EXPECT_EQ(entry["request_id"].get<std::string>().size(), 32u);
  EXPECT_TRUE(entry["time"].get<std::string>().ends_with("Z"));
}

TEST(AccessLog, StartupLineNamesVersionAddressThreadsAndLimits) {
  TestServerOptions options;
  options.log_format = LogFormat::Json;
  options.threads = 3;
  TestServer server(std::move(options));
  server.server().log_startup();
  const json start = json::parse(server.log_lines().back());
  EXPECT_EQ(start["event"], "listening");
  EXPECT_EQ(start["version"], "test");
  EXPECT_EQ(start["port"], server.port());
  EXPECT_EQ(start["address"], "http://127.0.0.1:" + std::to_string(server.port()));
  EXPECT_EQ(start["threads"], 3);
  EXPECT_EQ(start["max_body_bytes"], 1 << 20);
  EXPECT_EQ(start["max_samples"], 20000);
  EXPECT_EQ(start["max_legs"], 1000);
}

}  // namespace
}  // namespace heave::server::test
