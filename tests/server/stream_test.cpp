// POST /api/v1/stream over HTTP: the events, the set-points against the plan, the limit on concurrent
// streams, and a stream cut short by the shutdown.
#include <gtest/gtest.h>

#include <chrono>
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
}

TEST(Stream, RealTimeStreamsArePacedAndLimitedInNumber) {
  TestServerOptions options;
  options.routes = api_routes(1);
  TestServer server(options);
  // A real-time stream of about 2.3 s (a 0.5 m move at 10 Hz) holds the only slot.
  const json slow = stream_request(1.5, 10.0, false);
  const auto started = std::chrono::steady_clock::now();
  auto first =
      std::async(std::launch::async, [&] { return HttpClient(server.port()).post("/api/v1/stream", slow.dump()); });
  HttpClient other(server.port());
  HttpResult refused;
  ASSERT_TRUE(eventually(
      [&] {
        refused = other.post("/api/v1/stream", stream_request(3.0, 10.0, true).dump());
        return refused.status == 429;
      },
      std::chrono::seconds(2)));
  const json problem = json::parse(refused.body);
  EXPECT_EQ(problem["type"], "urn:heave:problem:too-many-streams");
  EXPECT_EQ(refused.header("Content-Type"), "application/problem+json");
  const HttpResult r = first.get();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(r.status, 200);
  const std::vector<Event> e = events(r.body);
  const double duration = e.front().data["duration_s"];
  EXPECT_GE(elapsed, duration - 0.05);  // paced: not sent faster than real time
  EXPECT_EQ(e.back().data["complete"], true);
  // The slot is free again.
  EXPECT_TRUE(
      eventually([&] { return other.post("/api/v1/stream", stream_request(3.0, 10.0, true).dump()).status == 200; }));
}

TEST(Stream, EndsEarlyWhenTheServerStops) {
  auto server = std::make_unique<TestServer>();
  const json slow = stream_request(30.0, 10.0, false);  // about 70 s in real time
  auto stream = std::async(std::launch::async,
                           [&, port = server->port()] { return HttpClient(port).post("/api/v1/stream", slow.dump()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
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

}  // namespace
}  // namespace heave::server::test
