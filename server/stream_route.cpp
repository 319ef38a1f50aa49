#include "stream_route.hpp"

#include <atomic>
#include <memory>
#include <string>

#include "heave/api/json_writer.hpp"
#include "heave/api/problem.hpp"
#include "heave/api/stream_codec.hpp"
#include "setpoint_emitter.hpp"

namespace heave::server {
namespace {

// The Retry-After of a stream beyond --max-streams, as the connection front's own 503s say: a
// refusal costs the server next to nothing, and a slot frees when any stream ends, which the route
// cannot foresee (a stream lasts up to kMaxStreamDurationS).
constexpr int kStreamRetryAfterS = 1;

std::string event(std::string_view name, std::string_view data) {
  std::string e;
  e.reserve(name.size() + data.size() + 16);
  e.append("event: ").append(name).append("\ndata: ").append(data).append("\n\n");
  return e;
}

// Holds one of the concurrent-stream slots until the response (and its producer) is gone.
class StreamSlot {
 public:
  explicit StreamSlot(std::shared_ptr<std::atomic<int>> active) : active_(std::move(active)) {}
  StreamSlot(const StreamSlot&) = delete;
  StreamSlot& operator=(const StreamSlot&) = delete;
  ~StreamSlot() { active_->fetch_sub(1); }

 private:
  std::shared_ptr<std::atomic<int>> active_;
};

}  // namespace

Route stream_route(int max_streams) {
  auto active = std::make_shared<std::atomic<int>>(0);
  auto handler = [active, max_streams](std::string_view body) -> api::Response {
    // The document first: a refused one is answered 422 whatever the streams running.
    auto read = api::read_stream(body, api::StreamTransport::Http);
    if (auto* p = std::get_if<api::Problem>(&read)) return api::problem_response(*p);
    if (active->fetch_add(1) >= max_streams) {
      active->fetch_sub(1);
      api::Response busy = api::problem_response(
          api::Problem::of(503, api::ProblemType::ServiceUnavailable, "Too many streams",
                           "at most " + std::to_string(max_streams) +
                               " set-point streams run at once (--max-streams); retry when one has ended"));
      busy.retry_after_s = kStreamRetryAfterS;
      return busy;
    }
    auto slot = std::make_shared<StreamSlot>(active);
    auto stream = std::make_shared<api::SetpointStream>(std::move(std::get<api::SetpointStream>(read)));
    api::Response r{200, "text/event-stream", ""};
    r.stream = [slot, stream](const api::Response::Writer& write, const std::atomic<bool>& stopping) {
      if (!write(event("start", stream->header()))) return;
      const std::int64_t sent = emit_setpoints(
          *stream, [&](const Sample& s) { return write(event("setpoint", api::SetpointStream::line(s))); }, &stopping);
      const bool complete = sent == stream->count();
      api::JsonWriter end;
      end.begin_object().field("count", static_cast<long long>(sent)).field("complete", complete);
      end.field("reason", complete ? "done" : "shutdown").end_object();
      write(event("end", end.take()));
    };
    return r;
  };
  return {Method::Post, "/api/v1/stream", std::move(handler), api::kMaxBodyBytes};
}

}  // namespace heave::server
