#include "routes.hpp"

#include "heave/api/missions.hpp"
#include "stream_route.hpp"

namespace heave::server {

// Adding an endpoint is one line here (and its operation in api/openapi.json, which the tests
// enforce): limits, metrics, the access log and problem documents apply to it automatically.
std::vector<Route> api_routes(int max_streams) {
  return {
      post("/api/v1/plan", api::handle_plan),
      post("/api/v1/schedule", api::handle_schedule),
      post("/api/v1/simulate", api::handle_simulate),
      post("/api/v1/compare", api::handle_compare),
      post("/api/v1/montecarlo", api::handle_montecarlo),
      post_with_query("/api/v1/import", api::handle_import, true),
      post_with_query("/api/v1/export", api::handle_export, false),
      stream_route(max_streams),
      get("/api/v1/vehicles", api::handle_vehicles),
      get("/api/v1/openapi.json", api::handle_openapi),
  };
}

}  // namespace heave::server
