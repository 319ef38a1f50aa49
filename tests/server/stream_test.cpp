// POST /api/v1/stream over HTTP: the events, the set-points against the plan and the CLI's, the
// bounds (duration, concurrent streams), and a stream cut short by the stop but not by the drain.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "heave/api/stream_codec.hpp"
#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

struct Event {
  std::string name;
  json data;
};

std::vector<Event> events(const std::string& body) {
  std::vector<Event> out;
  std::size_t pos = 0;
  while (pos < body.size()) {
    const std::size_t end = body.find("\n\n", pos);
    if (end == std::string::npos) break;
    const std::string block = body.substr(pos, end - pos);
    pos = end + 2;
    const std::size_t nl = block.find('\n');
    EXPECT_EQ(block.rfind("event: ", 0), 0u) << block;
    EXPECT_EQ(block.compare(nl + 1, 6, "data: "), 0) << block;
    out.push_back({block.substr(7, nl - 7), json::parse(block.substr(nl + 7))});
  }
  EXPECT_EQ(pos, body.size()) << "a partial event at the end";
  return out;
}

json stream_request(double target, double rate, bool no_wait) {
  json r = plan_request(target);
  r.erase("samples");
  r["rate_hz"] = rate;
  r["no_wait"] = no_wait;
  return r;
}

TEST(Stream, SendsStartEverySetpointAndEnd) {
  TestServer server;
  HttpClient client(server.port());
  const json req = stream_request(3.0, 20.0, true);
  const HttpResult r = client.post("/api/v1/stream", req.dump(), "application/json", {{"Accept-Encoding", "gzip"}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Content-Type"), "text/event-stream");
  EXPECT_EQ(r.header("Content-Encoding"), "");  // never compressed: events would wait in the compressor
  EXPECT_EQ(r.header("Cache-Control"), "no-store");
  const std::vector<Event> e = events(r.body);
  ASSERT_GE(e.size(), 3u);
  EXPECT_EQ(e.front().name, "start");
  EXPECT_EQ(e.back().name, "end");
  const auto expected = api::read_stream(req.dump(), api::StreamTransport::Http);
  const api::SetpointStream& s = std::get<api::SetpointStream>(expected);
  EXPECT_EQ(e.front().data["count"], s.count());
  ASSERT_EQ(static_cast<std::int64_t>(e.size()), s.count() + 2);
  for (std::int64_t i = 0; i < s.count(); ++i) {
    EXPECT_EQ(e[static_cast<std::size_t>(i) + 1].name, "setpoint");
    EXPECT_EQ(e[static_cast<std::size_t>(i) + 1].data, json::parse(api::SetpointStream::line(s.at(i)))) << i;
  }
  EXPECT_EQ(e.back().data,
            json::parse(R"({"complete": true, "reason": "done", "count": )" + std::to_string(s.count()) + "}"));
  // The same connection serves the next request.
  EXPECT_EQ(client.post("/api/v1/plan", plan_request().dump()).status, 200);
}

TEST(Stream, RefusalsArePlainProblemDocuments) {
  TestServer server;
  HttpClient client(server.port());
  json bad = stream_request(3.0, 0.0, true);
  const HttpResult r = client.post("/api/v1/stream", bad.dump());
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(r.header("Content-Type"), "application/problem+json");
  EXPECT_EQ(json::parse(r.body)["errors"][0]["field"], "/rate_hz");
  // Over HTTP a trajectory may last at most kMaxStreamDurationS (a stream holds a worker that long).
  const HttpResult long_dive = client.post("/api/v1/stream", stream_request(2000.0, 1.0, true).dump());
  EXPECT_EQ(long_dive.status, 422);
  const json e = json::parse(long_dive.body)["errors"][0];
  EXPECT_EQ(e["code"], "too_expensive");
  EXPECT_NE(e["message"].get<std::string>().find("3600 s"), std::string::npos) << e;
  EXPECT_EQ(client.post("/api/v1/stream", "{\"rate_hz\": ").status, 400);
}

TEST(Stream, TheSetpointsAreTheCliStreams) {
  // heave stream prints the data of the setpoint events, line for line.
  TestServer server;
  json req = plan_request(2.0);
  req.erase("samples");
  req["legs"] = json::array({{{"target_depth_m", 1.5}, {"dwell_s", 0.5}}, {{"target_depth_m", 0.25}}});
  req.erase("target_depth_m");
  req["rate_hz"] = 25;
  req["no_wait"] = true;
  const HttpResult r = HttpClient(server.port()).post("/api/v1/stream", req.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const std::vector<Event> e = events(r.body);
  EXPECT_EQ(e.front().data["kind"], "schedule");
  const std::string path = ::testing::TempDir() + "heave_stream_request.json";
  std::ofstream(path) << req.dump();
  FILE* pipe = ::popen((std::string(HEAVE_BINARY) + " stream " + path).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<json> lines;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), static_cast<int>(line.size()), pipe) != nullptr)
    lines.push_back(json::parse(line.data()));
  ::pclose(pipe);
  ASSERT_EQ(lines.size() + 2, e.size());
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(e[i + 1].data, lines[i]) << i;
}

// One request on a raw connection and what arrives of its answer (chunked, as sent), to know when a
// stream has begun.
class RawStream {
 public:
  explicit RawStream(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~RawStream() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawStream(const RawStream&) = delete;
  RawStream& operator=(const RawStream&) = delete;
  bool post(const std::string& path, const std::string& body) {
    const std::string req =
        "POST " + path +
        " HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
        "\r\n\r\n" + body;
    return fd_ >= 0 && ::send(fd_, req.data(), req.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(req.size());
  }
  // Reads until `text` has arrived (true), the server closes, or `timeout_ms` passes.
  bool read_until(const std::string& text, int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (received.find(text) == std::string::npos) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
      pollfd p{fd_, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) return false;
      std::array<char, 4096> buf{};
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n <= 0) return false;
      received.append(buf.data(), static_cast<std::size_t>(n));
    }
    return true;
  }
  std::string received;

 private:
  int fd_;
};

TEST(Stream, RealTimeStreamsArePacedAndLimitedInNumber) {
  TestServerOptions options;
  options.routes = api_routes(1);
  TestServer server(options);
  // A real-time stream of a few seconds holds the only slot from its start event on.
  RawStream first(server.port());
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(first.post("/api/v1/stream", stream_request(1.5, 10.0, false).dump()));
  ASSERT_TRUE(first.read_until("event: start", 10000)) << first.received;
  HttpClient other(server.port());
  const HttpResult refused = other.post("/api/v1/stream", stream_request(3.0, 10.0, true).dump());
  ASSERT_EQ(refused.status, 503) << refused.body;
  const json problem = json::parse(refused.body);
  EXPECT_EQ(problem["type"], "urn:heave:problem:service-unavailable");
  EXPECT_NE(problem["detail"].get<std::string>().find("at most 1 set-point streams"), std::string::npos) << problem;
  EXPECT_EQ(refused.header("Content-Type"), "application/problem+json");
  EXPECT_EQ(refused.header("Retry-After"), "1");  // as the connection front's own 503s
  // A refused document is answered 422 all the same (it is read before a slot is asked for), and
  // other requests are answered meanwhile.
  EXPECT_EQ(other.post("/api/v1/stream", stream_request(3.0, 0.0, true).dump()).status, 422);
  EXPECT_EQ(other.post("/api/v1/plan", plan_request().dump()).status, 200);
  ASSERT_TRUE(first.read_until("event: end", 30000)) << first.received;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::size_t at = first.received.find("\"duration_s\":");
  ASSERT_NE(at, std::string::npos);
  const double duration = std::stod(first.received.substr(at + 13));
  EXPECT_GT(duration, 1.0);
  EXPECT_GE(elapsed, duration);  // paced: the arrival was not sent before it was due
  EXPECT_NE(first.received.find("\"complete\":true"), std::string::npos);
  // The slot is free again once the stream has ended.
  EXPECT_TRUE(
      eventually([&] { return other.post("/api/v1/stream", stream_request(3.0, 10.0, true).dump()).status == 200; }));
}

TEST(Stream, EndsEarlyWhenTheServerStopsNotWhenItBeginsToDrain) {
  auto server = std::make_unique<TestServer>();
  const json slow = stream_request(30.0, 10.0, false);  // about 70 s in real time
  auto stream = std::async(std::launch::async,
                           [&, port = server->port()] { return HttpClient(port).post("/api/v1/stream", slow.dump()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  // The drain (SIGTERM, during --drain-delay) leaves the stream running: it ends at stop().
  server->server().begin_drain();
  EXPECT_EQ(stream.wait_for(std::chrono::milliseconds(600)), std::future_status::timeout);
  const auto stopping = std::chrono::steady_clock::now();
  EXPECT_TRUE(server->stop());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopping).count();
  EXPECT_LT(took, 5.0);  // not the stream's 70 s
  const HttpResult r = stream.get();
  ASSERT_TRUE(r.ok);
  const std::vector<Event> e = events(r.body);
  ASSERT_GE(e.size(), 2u);
  EXPECT_EQ(e.back().name, "end");
  EXPECT_EQ(e.back().data["complete"], false);
  EXPECT_EQ(e.back().data["reason"], "shutdown");
  EXPECT_LT(e.back().data["count"].get<int>(), e.front().data["count"].get<int>());
}

TEST(Stream, MaxStreamsBelowThreadsIsRequired) {
  // Streams must leave a worker to the other requests: --max-streams not below --threads is refused
  // before the server starts.
  const std::string cmd =
      std::string(HEAVE_BINARY) + " serve --host 127.0.0.1 --port 0 --threads 2 --max-streams 2 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out += buf.data();
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("--max-streams: 2 must be below --threads (2)"), std::string::npos) << out;
}

}  // namespace
}  // namespace heave::server::test
