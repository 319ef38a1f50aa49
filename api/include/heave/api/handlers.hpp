#pragma once
// One pure function per endpoint: request body in, {status, content type, body} out. The CLI and the
// HTTP server both call these, so a test can exercise every endpoint with a string.
#include <atomic>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace heave::api {

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  // A 503's Retry-After header, in seconds (0: none): the HTTP server sends it with the answer.
  int retry_after_s = 0;
  // A body produced while it is sent (text/event-stream, say) instead of `body`: the HTTP server
  // calls it once, on its worker thread, with a writer and a flag. Each write goes to the client at
  // once (one chunk of a chunked response, never compressed) and blocks while the client is slow to
  // read; it answers false once the client is gone (stop writing then). The flag is raised when the
  // server begins to stop: end the stream then, with a last event.
  using Writer = std::function<bool(std::string_view chunk)>;
  std::function<void(const Writer& write, const std::atomic<bool>& stopping)> stream = {};
};

Response problem_response(const struct Problem& p);

// The query parameters of a request (name, value), in their order; the CLI passes its options as these.
using QueryParams = std::vector<std::pair<std::string, std::string>>;

Response handle_plan(std::string_view body);      // POST /api/v1/plan
Response handle_schedule(std::string_view body);  // POST /api/v1/schedule
// The closed-loop simulator (docs/simulation.md section 8); each is bounded in cost by limits.hpp.
Response handle_simulate(std::string_view body);    // POST /api/v1/simulate
Response handle_compare(std::string_view body);     // POST /api/v1/compare
Response handle_montecarlo(std::string_view body);  // POST /api/v1/montecarlo
Response handle_vehicles();                       // GET /api/v1/vehicles
Response handle_openapi();                        // GET /api/v1/openapi.json

std::string_view openapi_document();

}  // namespace heave::api
