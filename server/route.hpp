#pragma once
// One endpoint of the service: a method, an exact path and the api handler that answers it. The
// transport (limits, metrics, access log, request ids) is applied to every route alike by
// HttpServer, so a route is only this.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"

namespace heave::server {

enum class Method { Get, Post };  // GET routes answer HEAD too

struct Route {
  Method method = Method::Get;
  std::string path;  // matched exactly; also the `route` label of the metrics
  std::function<api::Response(std::string_view body)> handler;
  std::size_t max_body_bytes = api::kMaxBodyBytes;  // POST: larger bodies get 413
};

// POST with a JSON body: the handler signature of every api endpoint.
inline Route post(std::string path, api::Response (*handler)(std::string_view),
                  std::size_t max_body_bytes = api::kMaxBodyBytes) {
  return {Method::Post, std::move(path), handler, max_body_bytes};
}

// GET without a body.
inline Route get(std::string path, std::function<api::Response()> handler) {
  return {Method::Get, std::move(path), [h = std::move(handler)](std::string_view) { return h(); },
          api::kMaxBodyBytes};
}

}  // namespace heave::server
