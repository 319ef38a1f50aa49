#pragma once
// The service's API endpoints, in one list (routes.cpp).
#include <vector>

#include "route.hpp"

namespace heave::server {

// The /api/v1 endpoints. HttpServer adds the operational ones (/healthz, /readyz, /metrics) and the
// static files of --web-root. `max_streams`: concurrent POST /api/v1/stream responses (stream_route.hpp).
std::vector<Route> api_routes(int max_streams = api::kDefaultMaxStreams);

}  // namespace heave::server
