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
  // A constructor, not an aggregate: routes written as {method, path, handler[, max_body_bytes]}
  // stay valid (and warning-free) as members are added below.
  Route() = default;
  Route(Method m, std::string p, std::function<api::Response(std::string_view body)> h,
        std::size_t max_body = api::kMaxBodyBytes)
      : method(m), path(std::move(p)), handler(std::move(h)), max_body_bytes(max_body) {}

  Method method = Method::Get;
  std::string path;  // matched exactly; also the `route` label of the metrics
  std::function<api::Response(std::string_view body)> handler;
  std::size_t max_body_bytes = api::kMaxBodyBytes;  // POST: larger bodies get 413
  // Set for the routes that read query parameters (the mission import and export); called instead of
  // `handler`.
  std::function<api::Response(std::string_view body, const api::QueryParams& query)> query_handler;
  // POST bodies that may be text files (a mission import): text/plain, application/octet-stream or no
  // Content-Type are accepted beside application/json, still UTF-8 if a charset is named.
  bool accepts_text = false;
};

// POST of a mission file or request, with query parameters.
inline Route post_with_query(std::string path, api::Response (*handler)(std::string_view, const api::QueryParams&),
                             bool accepts_text) {
  Route r;
  r.method = Method::Post;
  r.path = std::move(path);
  r.query_handler = handler;
  r.accepts_text = accepts_text;
  return r;
}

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
