// The streaming path through the connection front (connection_front.hpp ResponseOutput, api::Response
// ::stream): a test route whose producer writes server-sent events, against raw clients that read
// at once, slowly, not at all, or leave; and the stop.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

using Clock = std::chrono::steady_clock;

// What the test route's producer did, read by the tests while it runs.
struct Probe {
  std::atomic<long long> accepted_bytes{0};  // of writes that answered true
  std::atomic<int> events{0};                // written and accepted
  std::atomic<int> released{0};              // gated streams: event i waits until released > i
  std::atomic<bool> refused{false};          // a write answered false
  std::atomic<bool> saw_stopping{false};
  std::atomic<bool> returned{false};
};

// POST /test/stream {"events": N, "bytes": B, "interval_ms": I, "gated": bool, "forever": bool,
// "ignore_stop": bool}: "event: tick" with B bytes of data N times (or until the stop, or for ever),
// then "event: end" with data "done" or "shutdown". Gated: each tick waits for the test's release.
Route stream_route(std::shared_ptr<Probe> probe) {
  auto handler = [probe](std::string_view body) {
    const json spec = json::parse(body);
    api::Response r{200, "text/event-stream", ""};
    r.stream = [probe, spec](const api::Response::Writer& write, const std::atomic<bool>& stopping) {
      const int n = spec.value("events", 3), bytes = spec.value("bytes", 8), interval_ms = spec.value("interval_ms", 0);
      const bool gated = spec.value("gated", false), forever = spec.value("forever", false),
                 ignore_stop = spec.value("ignore_stop", false);
      const auto send = [&](const std::string& event) {
        if (!write(event)) {
          probe->refused = true;
          return false;
        }
        probe->accepted_bytes += static_cast<long long>(event.size());
        return true;
      };
      std::string reason = "done";
      for (int i = 0; forever || i < n; ++i) {
        while (gated && probe->released.load() <= i && !stopping) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        if (interval_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(interval_ms));
        if (stopping && !ignore_stop) {
          probe->saw_stopping = true;
          reason = "shutdown";
          break;
        }
        if (!send("event: tick\ndata: " + std::to_string(i) + " " + std::string(static_cast<std::size_t>(bytes), 'x') + "\n\n")) {
          probe->returned = true;
          return;
        }
        ++probe->events;
      }
      send("event: end\ndata: " + reason + "\n\n");
      probe->returned = true;
    };
    return r;
  };
  return {Method::Post, "/test/stream", std::move(handler), api::kMaxBodyBytes};
}

TestServerOptions options_with(const std::shared_ptr<Probe>& probe, double request_timeout_s = 10, int threads = 4) {
  TestServerOptions o;
  o.routes = api_routes();
  o.routes.push_back(stream_route(probe));
  o.request_timeout_s = request_timeout_s;
  o.threads = threads;
  return o;
}

std::string stream_request(const json& spec, const std::string& extra_headers = "") {
  const std::string body = spec.dump();
  return "POST /test/stream HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n" + extra_headers +
         "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

// A client socket on 127.0.0.1 with a small receive buffer (so that a client that reads nothing
// soon stops taking bytes), read until a given text arrives.
class Client {
 public:
  explicit Client(int port, int receive_buffer = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) close();
  }
  ~Client() { close(); }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool send(const std::string& bytes) { return fd_ >= 0 && ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size()); }
  // Reads until `text` is in what was received (true), the server closes, or `timeout_ms` passes.
  bool read_until(const std::string& text, int timeout_ms = 5000) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (received.find(text) == std::string::npos) {
      if (!read_some(deadline)) return false;
    }
    return true;
  }
  // Reads until the server closes the connection (true) or `timeout_ms` passes.
  bool read_until_closed(int timeout_ms = 5000) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!closed) {
      if (!read_some(deadline) && !closed) return false;
    }
    return true;
  }
  std::string received;
  bool closed = false;

 private:
  bool read_some(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    if (fd_ < 0 || left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) return false;
    char buf[65536];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) {
      closed = true;
      return false;
    }
    received.append(buf, static_cast<std::size_t>(n));
    return true;
  }
  int fd_ = -1;
};

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

TEST(StreamTransport, EachEventReachesTheClientAsItIsWrittenThenTheConnectionServesOn) {
  auto probe = std::make_shared<Probe>();
  TestServer server(options_with(probe));
  Client c(server.port());
  ASSERT_TRUE(c.send(stream_request({{"events", 3}, {"gated", true}}, "Accept-Encoding: gzip, br\r\n")));
  probe->released = 1;
  // Event 0 arrives while the producer waits before event 1: it was sent when written, not at the end.
  ASSERT_TRUE(c.read_until("data: 0 ")) << c.received;
  EXPECT_EQ(c.received.find("data: 1 "), std::string::npos);
  const std::string head = lower(c.received.substr(0, c.received.find("\r\n\r\n")));
  EXPECT_EQ(head.rfind("http/1.1 200 ", 0), 0u) << head;
  EXPECT_NE(head.find("\r\ncontent-type: text/event-stream"), std::string::npos) << head;
  EXPECT_NE(head.find("\r\ntransfer-encoding: chunked"), std::string::npos) << head;
  EXPECT_NE(head.find("\r\ncache-control: no-store"), std::string::npos) << head;
  EXPECT_EQ(head.find("content-encoding"), std::string::npos) << "a stream is never compressed: " << head;
  probe->released = 2;
  ASSERT_TRUE(c.read_until("data: 1 ")) << c.received;
  EXPECT_EQ(c.received.find("data: 2 "), std::string::npos);
  probe->released = 3;
  // The last event, then the last chunk of the chunked body.
  ASSERT_TRUE(c.read_until("event: end\ndata: done\n\n\r\n0\r\n\r\n")) << c.received;
  EXPECT_TRUE(eventually([&] { return probe->returned.load(); }));
  EXPECT_FALSE(probe->refused);
  // Kept alive: the next request on the same connection.
  c.received.clear();
  ASSERT_TRUE(c.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n"));
  ASSERT_TRUE(c.read_until("\"ok\"")) << c.received;
  EXPECT_EQ(c.received.rfind("HTTP/1.1 200 ", 0), 0u) << c.received;
}

TEST(StreamTransport, ALongStreamOutlivesTheRequestTimeout) {
  auto probe = std::make_shared<Probe>();
  TestServer server(options_with(probe, 1.0));
  HttpClient client(server.port());
  const auto t0 = Clock::now();
  // 25 events 100 ms apart: 2.5 s, over twice the 1 s request timeout.
  const HttpResult r = client.post("/test/stream", json{{"events", 25}, {"interval_ms", 100}}.dump());
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.status, 200);
  EXPECT_GE(took, 2.4);
  EXPECT_EQ(probe->events.load(), 25);
  EXPECT_NE(r.body.find("data: 24 "), std::string::npos);
  EXPECT_NE(r.body.find("event: end\ndata: done\n\n"), std::string::npos);
  EXPECT_FALSE(probe->refused);
}

TEST(StreamTransport, AReaderThatStopsHoldsTheWriterBackAndIsDroppedAfterTheTimeout) {
  auto probe = std::make_shared<Probe>();
  // One worker: once the stream is dropped, it must be free for the next request.
  TestServer server(options_with(probe, 1.0, 1));
  Client c(server.port(), 4096);
  // 16 MiB of 4 KiB events as fast as the producer can; the client reads nothing.
  ASSERT_TRUE(c.send(stream_request({{"events", 4096}, {"bytes", 4096}})));
  ASSERT_TRUE(eventually([&] { return probe->accepted_bytes.load() > 0; }));
  // The producer is held back: what its writes took stops growing, far below the 16 MiB.
  long long before = -1, now = 0;
  ASSERT_TRUE(eventually(
      [&] {
        before = probe->accepted_bytes.load();
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        now = probe->accepted_bytes.load();
        return now == before && !probe->refused;
      },
      std::chrono::milliseconds(900)))
      << "the writer was not held back: " << now << " bytes";
  // Two pieces of 128 KiB and a write each in the server, the 2 x 128 KiB send buffer and the
  // client's receive buffer in the kernel (FrontConfig::max_stream_buffered_bytes): under 1 MiB.
  EXPECT_LT(now, 1ll << 20) << "bytes taken from the producer for a client that reads nothing";
  EXPECT_GT(now, 128ll << 10) << "the producer was held back before its first piece was full";
  const auto held = Clock::now();
  // Dropped after the 1 s (request timeout) without progress: the writer is refused, the worker free.
  ASSERT_TRUE(eventually([&] { return probe->returned.load(); }, std::chrono::seconds(4)));
  const double waited = std::chrono::duration<double>(Clock::now() - held).count();
  EXPECT_TRUE(probe->refused);
  EXPECT_LT(waited, 3.0);
  EXPECT_LT(probe->events.load(), 4096);
  HttpClient other(server.port());
  EXPECT_EQ(other.get("/healthz").status, 200);
  // The dropped client finds its connection ended.
  EXPECT_TRUE(c.read_until_closed(5000));
  EXPECT_FALSE(c.received.find("event: end") != std::string::npos);
}

TEST(StreamTransport, AReaderThatReadsSlowlyGetsEveryEvent) {
  auto probe = std::make_shared<Probe>();
  TestServer server(options_with(probe, 1.0));
  Client c(server.port(), 4096);
  // 2 MiB through a 4 KiB receive buffer, read in pieces with pauses (each shorter than the timeout).
  ASSERT_TRUE(c.send(stream_request({{"events", 512}, {"bytes", 4096}})));
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (c.received.find("event: end") == std::string::npos && Clock::now() < deadline) {
    c.read_until("event: end", 20);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(c.read_until("event: end\ndata: done\n\n\r\n0\r\n\r\n")) << c.received.size();
  EXPECT_EQ(probe->events.load(), 512);
  EXPECT_FALSE(probe->refused);
  EXPECT_NE(c.received.find("data: 511 "), std::string::npos);
}

TEST(StreamTransport, AClientThatLeavesEndsTheStream) {
  auto probe = std::make_shared<Probe>();
  TestServer server(options_with(probe, 10.0, 1));
  {
    Client c(server.port());
    ASSERT_TRUE(c.send(stream_request({{"forever", true}, {"interval_ms", 10}})));
    ASSERT_TRUE(c.read_until("data: 2 "));
  }  // closed
  // The next write or the one after fails (the first may still be taken by the kernel).
  ASSERT_TRUE(eventually([&] { return probe->returned.load(); }, std::chrono::seconds(2)));
  EXPECT_TRUE(probe->refused);
  HttpClient other(server.port());
  EXPECT_EQ(other.get("/healthz").status, 200);  // the only worker is free again
}

TEST(StreamTransport, TheStopEndsAStreamWithItsLastEvent) {
  auto probe = std::make_shared<Probe>();
  auto server = std::make_unique<TestServer>(options_with(probe, 10.0));
  Client c(server->port());
  ASSERT_TRUE(c.send(stream_request({{"forever", true}, {"interval_ms", 20}})));
  ASSERT_TRUE(c.read_until("data: 3 "));
  const auto t0 = Clock::now();
  EXPECT_TRUE(server->stop());
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_LT(took, 2.0) << "the stop waited for the stream instead of ending it";
  EXPECT_TRUE(probe->saw_stopping);
  EXPECT_FALSE(probe->refused);
  // The whole last event and the end of the chunked body, then the connection closes.
  ASSERT_TRUE(c.read_until_closed(3000));
  EXPECT_NE(c.received.find("event: end\ndata: shutdown\n\n\r\n0\r\n\r\n"), std::string::npos) << c.received.substr(c.received.size() - 200);
}

TEST(StreamTransport, AStreamThatIgnoresTheStopIsCutAtTheRequestTimeout) {
  auto probe = std::make_shared<Probe>();
  auto server = std::make_unique<TestServer>(options_with(probe, 1.0));
  Client c(server->port());
  ASSERT_TRUE(c.send(stream_request({{"forever", true}, {"interval_ms", 10}, {"ignore_stop", true}})));
  ASSERT_TRUE(c.read_until("data: 3 "));
  const auto t0 = Clock::now();
  EXPECT_TRUE(server->stop());
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GE(took, 0.9);  // the stream had its request timeout to end
  EXPECT_LT(took, 3.0);
  EXPECT_TRUE(probe->refused);
  EXPECT_TRUE(probe->returned);
}

}  // namespace
}  // namespace heave::server::test
