#pragma once
// Cross-origin requests (CORS, the Fetch standard): which other origins' pages may call the API from a
// browser. An allow-list of origins, none by default; heave never refuses a request for its Origin (the
// browser does, when the answer lacks Access-Control-Allow-Origin), and the page heave serves itself is
// same-origin and needs nothing. Pure functions of header values, testable without sockets; HttpServer
// adds headers() to every answer.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace heave::server {

// How long a browser may cache a preflight answer (Chromium caps it at 7200 s).
inline constexpr int kCorsMaxAgeSeconds = 600;
// The request headers a cross-origin page may send besides the safelisted ones: Content-Type
// (application/json is not safelisted) and the client's own request id.
inline constexpr std::string_view kCorsAllowHeaders = "Content-Type, X-Request-Id";
// The response headers it may read besides the safelisted ones.
inline constexpr std::string_view kCorsExposeHeaders = "X-Request-Id, Allow, Retry-After";

class CorsPolicy {
 public:
  CorsPolicy() = default;  // no origin allowed: no CORS headers at all

  // `list`: comma-separated origins, "scheme://host[:port]" with scheme http or https (no path, no
  // trailing slash), or "*" for any origin; spaces around commas are ignored; "" for none. nullopt
  // with `error` set when an entry is not an origin.
  static std::optional<CorsPolicy> parse(std::string_view list, std::string& error);

  bool enabled() const { return any_ || !origins_.empty(); }
  bool allows(std::string_view origin) const;
  const std::vector<std::string>& origins() const { return origins_; }
  std::string describe() const;  // for the startup line: "none", "*" or the list

  // The headers to add to an answer to a request with this Origin ("" when it sent none). A preflight
  // is an OPTIONS with Access-Control-Request-Method; `allow` is the path's Allow value (empty when
  // the path has no routes). When enabled every answer varies by Origin (Vary: Origin), so that a
  // cache never gives one origin's answer to another.
  std::vector<std::pair<std::string, std::string>> headers(std::string_view origin, bool preflight,
                                                           std::string_view allow) const;

 private:
  bool any_ = false;
  std::vector<std::string> origins_;  // lower case
};

}  // namespace heave::server
