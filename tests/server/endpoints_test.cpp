// Every endpoint over HTTP answers exactly what the api handler answers for the same body: the
// server adds transport, never changes a byte.
#include <gtest/gtest.h>

#include "heave/api/handlers.hpp"
#include "heave/api/missions.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

class Endpoints : public ::testing::Test {
 protected:
  TestServer server;
  HttpClient client{server.port()};
};

TEST_F(Endpoints, PlanIsByteIdenticalToTheApiHandler) {
  const std::string body = plan_request().dump();
  const HttpResult r = client.post("/api/v1/plan", body);
  ASSERT_TRUE(r.ok);
  const api::Response expected = api::handle_plan(body);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Content-Type"), "application/json");
  EXPECT_EQ(r.body, expected.body);
  EXPECT_EQ(json::parse(r.body)["samples"]["count"], 200);
}

// Regression: cpp-httplib 0.11 sliced every answer to a Range header, under a 200: a client with
// Range: bytes=0-9 got `{"plan":{"` as its plan.
TEST_F(Endpoints, ARangeHeaderDoesNotSliceAnApiAnswer) {
  const std::string body = plan_request().dump();
  const HttpResult r = client.post("/api/v1/plan", body, "application/json", {{"Range", "bytes=0-9"}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.status, 200);
  EXPECT_FALSE(r.has_header("Content-Range"));
  EXPECT_EQ(r.body, api::handle_plan(body).body);
  const HttpResult doc = client.get("/api/v1/openapi.json", {{"Range", "bytes=0-9"}});
  EXPECT_EQ(doc.status, 200);
  EXPECT_EQ(doc.body, api::openapi_document());
}

TEST_F(Endpoints, ScheduleIsByteIdenticalToTheApiHandler) {
  const std::string body = schedule_request(5).dump();
  const HttpResult r = client.post("/api/v1/schedule", body);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.body, api::handle_schedule(body).body);
  EXPECT_EQ(json::parse(r.body)["schedule"]["legs"].size(), 5u);
}

// A mission file as the body (as text, as a browser's picked file, without a type), the format forced in
// the query; an export with its query parameters, byte for byte the handler's answer.
TEST_F(Endpoints, MissionImportAndExport) {
  const std::string wpl = "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n1\t0\t3\t16\t4\t0\t0\t0\t0\t0\t-6\t1\n";
  for (const char* type : {"text/plain", "application/octet-stream", "text/plain; charset=utf-8", ""}) {
    const HttpResult r = client.send("POST", "/api/v1/import", wpl, type);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.status, 200) << type << r.body;
    EXPECT_EQ(r.body, api::handle_import(wpl).body) << type;
  }
  const HttpResult forced = client.post("/api/v1/import?format=moos", wpl, "text/plain");
  EXPECT_EQ(forced.status, 422);
  EXPECT_EQ(json::parse(forced.body)["errors"][0]["code"], "no_depth_change");
  EXPECT_EQ(client.post("/api/v1/import", wpl, "image/png").status, 415);
  EXPECT_EQ(client.post("/api/v1/import", wpl, "text/plain; charset=latin1").status, 415);

  const std::string body = schedule_request(3).dump();
  const HttpResult csv = client.post("/api/v1/export?format=csv&rate_hz=2", body);
  ASSERT_TRUE(csv.ok);
  EXPECT_EQ(csv.status, 200);
  EXPECT_EQ(csv.header("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_EQ(csv.body, api::handle_export(body, {{"format", "csv"}, {"rate_hz", "2"}}).body);
  const HttpResult moos = client.post("/api/v1/export?format=moos&moos_part=bhv", body);
  EXPECT_EQ(moos.status, 200);
  EXPECT_NE(moos.body.find("Behavior = BHV_GoToDepth"), std::string::npos);
  EXPECT_EQ(client.post("/api/v1/export", body).status, 422);  // format is required
  EXPECT_EQ(client.post("/api/v1/export?format=moos", body, "text/plain").status, 415);  // a request is JSON
}

TEST_F(Endpoints, VehiclesAndOpenApiAreTheLibrarysDocuments) {
  const HttpResult vehicles = client.get("/api/v1/vehicles");
  EXPECT_EQ(vehicles.status, 200);
  EXPECT_EQ(vehicles.body, api::handle_vehicles().body);
  const HttpResult openapi = client.get("/api/v1/openapi.json");
  EXPECT_EQ(openapi.status, 200);
  EXPECT_EQ(openapi.header("Content-Type"), "application/json");
  EXPECT_EQ(openapi.body, std::string(api::openapi_document()));
  EXPECT_EQ(json::parse(openapi.body)["openapi"], "3.1.0");
}

TEST_F(Endpoints, HealthAndReadiness) {
  const HttpResult health = client.get("/healthz");
  EXPECT_EQ(health.status, 200);
  EXPECT_EQ(json::parse(health.body)["status"], "ok");
  const HttpResult ready = client.get("/readyz");
  EXPECT_EQ(ready.status, 200);
  EXPECT_EQ(json::parse(ready.body)["status"], "ready");
}

TEST_F(Endpoints, MetricsInPrometheusTextFormat) {
  const HttpResult r = client.get("/metrics");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
  EXPECT_NE(r.body.find("# TYPE heave_http_requests_total counter\n"), std::string::npos);
  EXPECT_NE(r.body.find("# TYPE heave_http_request_duration_seconds histogram\n"), std::string::npos);
  EXPECT_NE(r.body.find("heave_http_requests_in_flight 1\n"), std::string::npos);  // this scrape
  EXPECT_NE(r.body.find("heave_build_info{version=\"test\"} 1\n"), std::string::npos);
  EXPECT_NE(r.body.find("heave_ready 1\n"), std::string::npos);
}

TEST_F(Endpoints, HeadAnswersTheHeadersOfGet) {
  const HttpResult r = client.send("HEAD", "/api/v1/vehicles");
  EXPECT_EQ(r.status, 200);
  EXPECT_TRUE(r.body.empty());
  EXPECT_EQ(r.header("Content-Length"), std::to_string(api::handle_vehicles().body.size()));
}

TEST_F(Endpoints, OptionsListsTheAllowedMethods) {
  const HttpResult post = client.send("OPTIONS", "/api/v1/plan");
  EXPECT_EQ(post.status, 204);
  EXPECT_EQ(post.header("Allow"), "POST, OPTIONS");
  EXPECT_EQ(client.send("OPTIONS", "/healthz").header("Allow"), "GET, HEAD, OPTIONS");
}

TEST_F(Endpoints, QueryStringsDoNotChangeTheRoute) {
  EXPECT_EQ(client.get("/healthz?probe=1").status, 200);
}

TEST_F(Endpoints, LargeBodiesAreGzippedNeverBrotliAndSmallOnesAreSentAsIs) {
  const std::string body = plan_request(10.0, 2000).dump();
  // The client decompresses; the body must still be the handler's, byte for byte.
  const HttpResult big = client.post("/api/v1/plan", body, "application/json", {{"Accept-Encoding", "br, gzip"}});
  EXPECT_EQ(big.status, 200);
  EXPECT_EQ(big.header("Content-Encoding"), "gzip");
  EXPECT_EQ(big.body, api::handle_plan(body).body);
  const HttpResult small = client.get("/healthz", {{"Accept-Encoding", "br, gzip"}});
  EXPECT_FALSE(small.has_header("Content-Encoding"));
  const HttpResult refused = client.post("/api/v1/plan", body, "application/json", {{"Accept-Encoding", "gzip;q=0, br"}});
  EXPECT_FALSE(refused.has_header("Content-Encoding"));
  EXPECT_EQ(refused.body, big.body);
}

TEST_F(Endpoints, CharsetUtf8IsAccepted) {
  const std::string body = plan_request().dump();
  for (const char* type : {"application/json; charset=utf-8", "Application/JSON;charset=\"UTF-8\""}) {
    const HttpResult r = client.post("/api/v1/plan", body, type);
    EXPECT_EQ(r.status, 200) << type;
    EXPECT_EQ(r.body, api::handle_plan(body).body) << type;
  }
}

TEST_F(Endpoints, EveryResponseHasNoSniffAndARequestId) {
  for (const HttpResult& r : {client.get("/healthz"), client.get("/nowhere"), client.post("/api/v1/plan", "{")}) {
    EXPECT_EQ(r.header("X-Content-Type-Options"), "nosniff");
    EXPECT_FALSE(r.header("X-Request-Id").empty());
  }
}

}  // namespace
}  // namespace heave::server::test
