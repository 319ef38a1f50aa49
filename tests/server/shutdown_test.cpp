// Graceful shutdown: readiness flips to 503 while draining, requests in flight are answered, new
// connections are refused, and serve() returns success.
#include <gtest/gtest.h>

#include <atomic>
#include <future>

#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

TEST(Shutdown, InFlightRequestsCompleteWhileReadinessSays503) {
  std::promise<void> entered, release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> in_handler{0};
  TestServerOptions options;
  options.routes.push_back(Route{Method::Post, "/test/slow", [&](std::string_view body) {
                                   if (in_handler++ == 0) entered.set_value();
                                   released.wait();
                                   return api::Response{200, "application/json", std::string(body)};
                                 }});
  TestServer server(std::move(options));
  const int port = server.port();

  HttpResult slow;
  std::atomic<bool> returned{false};  // the client's call came back (answered, or cut off)
  std::thread client([&] {
    slow = HttpClient(port).post("/test/slow", R"({"n":1})");
    returned = true;
  });
  entered.get_future().wait();  // the request is in the handler now

  server.server().begin_drain();
  const HttpResult ready = HttpClient(port).get("/readyz", {{"Connection", "close"}});
  EXPECT_EQ(ready.status, 503);
  EXPECT_EQ(json::parse(ready.body)["status"], "draining");
  EXPECT_NE(HttpClient(port).get("/metrics", {{"Connection", "close"}}).body.find("heave_ready 0\n"), std::string::npos);

  bool stopped_ok = false;
  std::thread stopper([&] { stopped_ok = server.stop(); });
  // Once the listener is closed, new connections are refused, while the slow request still waits.
  EXPECT_TRUE(eventually([&] { return !HttpClient(port).get("/healthz", {{"Connection", "close"}}).ok; }));
  EXPECT_FALSE(returned.load());  // not cut off by the closing listener

  release.set_value();
  client.join();
  stopper.join();
  EXPECT_TRUE(slow.ok);
  EXPECT_EQ(slow.status, 200);
  EXPECT_EQ(slow.body, R"({"n":1})");
  EXPECT_TRUE(stopped_ok);
}

TEST(Shutdown, StopBeforeServeMakesServeReturnAtOnce) {
  ServerConfig config;
  config.port = 0;
  HttpServer server(config, api_routes());
  ASSERT_TRUE(server.bind());
  server.stop();
  EXPECT_TRUE(server.serve());
  EXPECT_FALSE(server.is_ready());
}

TEST(Shutdown, StopTwiceAndDestroyIsHarmless) {
  TestServer server;
  EXPECT_TRUE(server.stop());
  EXPECT_TRUE(server.stop());
}

TEST(Routes, TheSameMethodAndPathTwiceIsRefused) {
  std::vector<Route> routes = api_routes();
  routes.push_back(post("/api/v1/plan", api::handle_plan));
  EXPECT_THROW(HttpServer(ServerConfig{}, routes), std::invalid_argument);
  std::vector<Route> healthz = {get("/healthz", [] { return api::Response{}; })};  // clashes with the server's own
  EXPECT_THROW(HttpServer(ServerConfig{}, healthz), std::invalid_argument);
}

TEST(Shutdown, BindFailsOnAPortInUse) {
  TestServer first;
  ServerConfig config;
  config.port = first.port();
  HttpServer second(config, api_routes());
  EXPECT_FALSE(second.bind());
}

}  // namespace
}  // namespace heave::server::test
