#pragma once
// The service's API endpoints, in one list (routes.cpp).
#include <vector>

#include "route.hpp"

namespace heave::server {

// The /api/v1 endpoints. HttpServer adds the operational ones (/healthz, /readyz, /metrics) and the
// static files of --web-root.
std::vector<Route> api_routes();

}  // namespace heave::server
