// The connection front (connection_front.hpp) against raw clients: pipelining, framing that would
// smuggle a request, slow heads, more connections than workers, draining.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <regex>
#include <string>
#include <vector>

#include "connection_front.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

using Clock = std::chrono::steady_clock;

// The status codes of the responses in `raw`, in order.
std::vector<int> statuses(const std::string& raw) {
  std::vector<int> out;
  static const std::regex status_line("HTTP/1\\.1 ([0-9]{3}) ");
  for (auto it = std::sregex_iterator(raw.begin(), raw.end(), status_line); it != std::sregex_iterator(); ++it) {
    out.push_back(std::stoi((*it)[1]));
  }
  return out;
}

long long ms_since(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t).count();
}

TEST(Front, PipelinedRequestsAreAllAnsweredInOrder) {
  TestServer server;
  std::string three = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /readyz HTTP/1.1\r\nHost: x\r\n\r\n"
                      "GET /nothing HTTP/1.1\r\nHost: x\r\n\r\n";
  RawConnection c(server.port());
  ASSERT_TRUE(c.send(three));
  const std::string raw = c.receive(3000, [](const std::string& r) { return statuses(r).size() == 3; });
  EXPECT_EQ(statuses(raw), (std::vector<int>{200, 200, 404}));
  EXPECT_LT(raw.find("\"ok\""), raw.find("\"ready\""));
  std::string hundred;
  for (int i = 0; i < 100; ++i) hundred += "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
  hundred += "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
             std::to_string(plan_request().dump().size()) + "\r\nConnection: close\r\n\r\n" + plan_request().dump();
  const auto t0 = Clock::now();
  const std::string all = raw_exchange(server.port(), hundred, 10000);
  EXPECT_LT(ms_since(t0), 5000) << "the connection was not closed after the last request";
  const std::vector<int> s = statuses(all);
  ASSERT_EQ(s.size(), 101u);
  EXPECT_EQ(std::count(s.begin(), s.end(), 200), 101);
}

// Each of these has bytes that another reader would take for a second request: the front answers
// once (400 or 501), closes, and never answers the smuggled GET.
TEST(Front, AmbiguousFramingIsRefusedOnceAndTheConnectionClosed) {
  TestServer server;
  const std::string smuggled = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
  const std::string head = "POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n";
  const std::vector<std::pair<std::string, int>> cases = {
      {head + "Content-Length: 2\r\nContent-Length: 40\r\n\r\n{}" + smuggled, 400},
      {head + "Content-Length: 2\r\nContent-Length: 2\r\n\r\n{}" + smuggled, 400},
      {head + "Content-Length: 40\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n" + smuggled, 400},
      {head + "Transfer-Encoding : chunked\r\nContent-Length: 2\r\n\r\n{}" + smuggled, 400},
      {head + "Transfer-Encoding: gzip\r\n\r\n" + smuggled, 400},
      {head + "Transfer-Encoding: gzip, chunked\r\n\r\n0\r\n\r\n" + smuggled, 501},
      {head + "Transfer-Encoding: chunked\r\n\r\n2\r\n{}\r\nzz\r\n" + smuggled, 400},
  };
  for (const auto& [request, status] : cases) {
    const auto t0 = Clock::now();
    const std::string raw = raw_exchange(server.port(), request, 5000);
    EXPECT_EQ(statuses(raw), std::vector<int>{status}) << request << "\n---\n" << raw;
    EXPECT_NE(raw.find("Connection: close\r\n"), std::string::npos);
    EXPECT_NE(raw.find("application/problem+json"), std::string::npos);
    EXPECT_LT(ms_since(t0), 3000) << "not closed: " << request;
  }
  // A chunked body that is well formed is answered, and the connection serves on.
  const std::string body = plan_request().dump();
  char size[16];
  std::snprintf(size, sizeof size, "%zx", body.size());
  RawConnection c(server.port());
  ASSERT_TRUE(c.send(head + "Transfer-Encoding: chunked\r\n\r\n" + size + "\r\n" + body + "\r\n0\r\n\r\n" + smuggled));
  const std::string raw = c.receive(5000, [](const std::string& r) { return statuses(r).size() == 2; });
  EXPECT_EQ(statuses(raw), (std::vector<int>{200, 200}));
}

// A client that waits for 100 Continue before its body gets it from the front, then the answer.
TEST(Front, ExpectContinueIsAnsweredBeforeTheBody) {
  TestServer server;
  const std::string body = plan_request().dump();
  RawConnection c(server.port());
  ASSERT_TRUE(c.send("POST /api/v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nExpect: 100-continue\r\n"
                     "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n"));
  const std::string interim = c.receive(3000, [](const std::string& r) { return r.find("\r\n\r\n") != std::string::npos; });
  EXPECT_EQ(interim, "HTTP/1.1 100 Continue\r\n\r\n");
  ASSERT_TRUE(c.send(body));
  const std::string raw = c.receive(3000, [](const std::string& r) { return statuses(r).size() == 1 && r.ends_with("}}"); });
  EXPECT_EQ(statuses(raw), std::vector<int>{200});
  EXPECT_EQ(raw.find("100 Continue"), std::string::npos);  // httplib did not send a second one
}

// A client that shuts down its sending side after a whole request still gets the answer; after a
// part of one, the connection just ends.
TEST(Front, AHalfClosedClientIsAnsweredWhatItSentWhole) {
  TestServer server;
  RawConnection whole(server.port());
  ASSERT_TRUE(whole.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"));
  whole.shutdown_sending();
  EXPECT_EQ(statuses(whole.receive(3000)), std::vector<int>{200});
  RawConnection part(server.port());
  ASSERT_TRUE(part.send("GET /healthz HTTP/1.1\r\nHost: x\r\n"));
  part.shutdown_sending();
  const auto t0 = Clock::now();
  EXPECT_EQ(part.receive(3000), "");
  EXPECT_LT(ms_since(t0), 2000);
}

TEST(Front, TooManyHeaderFieldsAre431) {
  TestServer server;
  std::string request = "GET /healthz HTTP/1.1\r\nHost: x\r\n";
  for (int i = 0; i < 200; ++i) request += "X-" + std::to_string(i) + ": y\r\n";
  const std::string raw = raw_exchange(server.port(), request + "\r\n", 5000);
  EXPECT_EQ(statuses(raw), std::vector<int>{431});
  const std::string big = raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nX-A: " + std::string(20000, 'a') + "\r\n\r\n", 5000);
  EXPECT_EQ(statuses(big), std::vector<int>{431});
}

// A head sent a byte at a time is cut at the request deadline (408), while other clients are
// answered at once; the workers were never involved.
TEST(Front, ASlowHeadIsCutAtTheDeadlineAndHoldsNoWorker) {
  TestServerOptions o;
  o.threads = 2;
  o.request_timeout_s = 1.5;
  TestServer server(o);
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < 8; ++i) {
    slow.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(slow.back()->send("GET /healthz HTTP/1.1\r\nX-Slow: "));
  }
  const auto t0 = Clock::now();
  EXPECT_EQ(HttpClient(server.port()).get("/healthz").status, 200);
  EXPECT_LT(ms_since(t0), 500);
  for (auto& c : slow) c->send("a");
  const std::string cut = slow.front()->receive(4000);
  EXPECT_EQ(statuses(cut), std::vector<int>{408}) << cut;
  EXPECT_GE(ms_since(t0), 1000);
  EXPECT_LT(ms_since(t0), 3500);
}

TEST(Front, MoreIdleConnectionsThanWorkersStillLetNewClientsIn) {
  TestServerOptions o;
  o.threads = 2;
  TestServer server(o);
  std::vector<std::unique_ptr<HttpClient>> idle;
  for (int i = 0; i < 64; ++i) {
    idle.push_back(std::make_unique<HttpClient>(server.port()));
    ASSERT_EQ(idle.back()->get("/healthz").status, 200);  // kept alive, then idle
  }
  const auto t0 = Clock::now();
  EXPECT_EQ(HttpClient(server.port()).get("/healthz").status, 200);
  EXPECT_LT(ms_since(t0), 500);
}

TEST(Front, ConnectionsBeyondTheLimitAreRefusedAtOnceWith503) {
  TestServerOptions o;
  o.max_connections = 4;
  TestServer server(o);
  std::vector<std::unique_ptr<RawConnection>> held;
  for (int i = 0; i < 4; ++i) held.push_back(std::make_unique<RawConnection>(server.port()));
  const auto t0 = Clock::now();
  const std::string raw = raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 3000);
  EXPECT_EQ(statuses(raw), std::vector<int>{503}) << raw;
  EXPECT_NE(raw.find("Retry-After: 1\r\n"), std::string::npos);
  EXPECT_LT(ms_since(t0), 1000);
  held.clear();
  EXPECT_TRUE(eventually([&] { return HttpClient(server.port()).get("/healthz").status == 200; }));
}

TEST(Front, WhileDrainingEveryResponseSaysConnectionClose) {
  TestServer server;
  HttpClient client(server.port());
  EXPECT_FALSE(client.get("/healthz").header("Connection") == "close");
  server.server().begin_drain();
  const HttpResult r = client.get("/healthz");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Connection"), "close");
  const std::string raw = raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /healthz HTTP/1.1\r\nHost: x\r\n\r\n", 3000);
  EXPECT_EQ(statuses(raw), std::vector<int>{200});  // the second is not read: the connection ended with the first
}

// Should a worker's Process ever throw (HttpServer's answers its own failures), the client gets the
// front's rendered refusal (a 500 problem document, with what the head says), not a bare status.
TEST(FrontAlone, AProcessThatThrowsIsAnsweredWithTheRenderedRefusal) {
  FrontConfig config;
  config.workers = 1;
  ConnectionFront front(
      config, [](FrontRequest&) -> FrontResponse { throw std::runtime_error("escaped"); },
      [](const FrontRefusal& r) {
        const std::string body = std::to_string(r.status) + " " + r.method + " " + r.target + " " +
                                 std::string(head_field(r.head, "Origin"));
        return "HTTP/1.1 " + std::to_string(r.status) + " X\r\nContent-Length: " + std::to_string(body.size()) +
               "\r\nConnection: close\r\n\r\n" + body;
      });
  front.start();
  int pair[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair), 0);
  front.adopt(pair[0]);
  const std::string request = "GET /x HTTP/1.1\r\nHost: x\r\nOrigin: https://planner.example\r\n\r\n";
  ASSERT_EQ(::write(pair[1], request.data(), request.size()), static_cast<ssize_t>(request.size()));
  std::string got;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pair[1], buffer, sizeof buffer)) > 0;) got.append(buffer, static_cast<std::size_t>(n));
  ::close(pair[1]);
  EXPECT_TRUE(got.starts_with("HTTP/1.1 500 X\r\n")) << got;
  EXPECT_TRUE(got.ends_with("\r\n\r\n500 GET /x https://planner.example")) << got;
  front.shutdown();
}

// Connections go to the loops in turn: the refusals of six connections are rendered on three loop
// threads (the front's own answers are made on the loop that owns the connection).
TEST(FrontAlone, ConnectionsAreSpreadOverTheLoops) {
  FrontConfig config;
  config.workers = 1;
  config.loops = 3;
  std::mutex mutex;
  std::set<std::thread::id> threads;
  ConnectionFront front(
      config, [](FrontRequest&) { return FrontResponse{}; },
      [&](const FrontRefusal& r) {
        std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
        return "HTTP/1.1 " + std::to_string(r.status) + " X\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
      });
  front.start();
  std::vector<int> clients;
  for (int i = 0; i < 6; ++i) {
    int pair[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair), 0);
    front.adopt(pair[0]);
    clients.push_back(pair[1]);
  }
  EXPECT_EQ(front.open_connections(), 6u);
  for (const int fd : clients) {
    const std::string bad = "GET / HTTP/1.1\r\nX-A : 1\r\n\r\n";  // whitespace before the colon: 400
    ASSERT_EQ(::write(fd, bad.data(), bad.size()), static_cast<ssize_t>(bad.size()));
    std::string got;
    char buffer[256];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) got.append(buffer, static_cast<std::size_t>(n));
    EXPECT_TRUE(got.starts_with("HTTP/1.1 400 X\r\n")) << got;
    ::close(fd);
  }
  front.shutdown();
  EXPECT_EQ(threads.size(), 3u);
  EXPECT_EQ(front.open_connections(), 0u);
}

}  // namespace
}  // namespace heave::server::test
