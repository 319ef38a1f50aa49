// Dozens of clients at once, each on its own keep-alive connection, get exactly the answers one
// client gets alone.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "heave/api/handlers.hpp"
#include "metrics.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

TEST(Concurrency, FortyEightClientsGetIdenticalAnswers) {
  constexpr int kClients = 48, kRounds = 10;
  TestServerOptions options;
  options.threads = kClients;
  TestServer server(std::move(options));
  const std::string plan_body = plan_request(25.0, 500).dump();
  const std::string schedule_body = schedule_request(4, 300).dump();
  const std::string plan_expected = api::handle_plan(plan_body).body;
  const std::string schedule_expected = api::handle_schedule(schedule_body).body;
  const std::string bad_expected = api::handle_plan(R"({"target_depth_m":1})").body;

  std::atomic<int> answered{0}, wrong{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      HttpClient client(server.port());
      for (int i = 0; i < kRounds; ++i) {
        HttpResult r;
        const std::string* expected = nullptr;
        switch ((c + i) % 3) {
          case 0: r = client.post("/api/v1/plan", plan_body); expected = &plan_expected; break;
          case 1: r = client.post("/api/v1/schedule", schedule_body); expected = &schedule_expected; break;
          default: r = client.post("/api/v1/plan", R"({"target_depth_m":1})"); expected = &bad_expected; break;
        }
        if (r.ok) ++answered;
        if (!r.ok || r.body != *expected) ++wrong;
      }
    });
  }
  for (std::thread& t : clients) t.join();
  EXPECT_EQ(answered, kClients * kRounds);
  EXPECT_EQ(wrong, 0);
  const Metrics& m = server.server().metrics();
  EXPECT_TRUE(eventually([&] { return m.in_flight() == 0; }));
}

TEST(Concurrency, MoreClientsThanWorkersAreServedInTurn) {
  // Connections beyond the worker count wait in the queue, none is dropped.
  TestServerOptions options;
  options.threads = 2;
  TestServer server(std::move(options));
  std::atomic<int> ok{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 12; ++c) {
    clients.emplace_back([&] {
      HttpClient client(server.port());
      if (client.send("GET", "/healthz", "", "", {{"Connection", "close"}}).status == 200) ++ok;
    });
  }
  for (std::thread& t : clients) t.join();
  EXPECT_EQ(ok, 12);
}

}  // namespace
}  // namespace heave::server::test
