// The accept loop (listener.hpp): connections the kernel has accepted when the server stops are
// answered, not reset (a client that reconnected after a Connection: close while draining).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "http_server.hpp"
#include "routes.hpp"
#include "support/http_client.hpp"

namespace heave::server::test {
namespace {

bool has_whole_answer(const std::string& r) { return r.find("\"ok\"") != std::string::npos; }

TEST(Listener, ConnectionsTheKernelQueuedWhenTheStopCameAreAnswered) {
  ServerConfig config;
  config.port = 0;
  config.threads = 2;
  HttpServer server(config, api_routes());
  ASSERT_TRUE(server.bind());
  // Nothing accepts yet: the kernel completes these handshakes and queues them, requests and all.
  std::vector<std::unique_ptr<RawConnection>> clients;
  for (int i = 0; i < 8; ++i) {
    clients.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(clients.back()->connected());
    ASSERT_TRUE(clients.back()->send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"));
  }
  server.stop();  // before serving: what the kernel holds is all that is left to answer
  bool ok = false;
  std::thread serving([&] { ok = server.serve(); });
  for (auto& c : clients) {
    const std::string r = c->receive(5000, has_whole_answer);
    EXPECT_EQ(r.rfind("HTTP/1.1 200 ", 0), 0u) << r;
    EXPECT_NE(r.find("\r\nConnection: close\r\n"), std::string::npos) << r;
  }
  serving.join();
  EXPECT_TRUE(ok);
  // The listener is closed now: a new client is refused at once, not left waiting.
  RawConnection late(server.port());
  EXPECT_FALSE(late.connected());
}

}  // namespace
}  // namespace heave::server::test
