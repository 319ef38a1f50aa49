#include "transport_problems.hpp"

#include <string>

#include "heave/api/problem.hpp"

namespace heave::server {
namespace {

// Echoed request text is clipped: a problem document stays small whatever the client sent.
std::string clip(std::string_view s) {
  constexpr std::size_t kMax = 200;
  return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
}

}  // namespace

api::Response not_found(std::string_view path) {
  return api::problem_response(api::Problem::of(404, api::ProblemType::NotFound, "Not found", "no resource at " + clip(path) +
                                                                     "; the API is described at /api/v1/openapi.json"));
}

api::Response method_not_allowed(std::string_view method, std::string_view path, std::string_view allow) {
  return api::problem_response(api::Problem::of(405, api::ProblemType::MethodNotAllowed, "Method not allowed",
                                  clip(method) + " is not allowed on " + clip(path) + "; allowed: " + std::string(allow)));
}

api::Response payload_too_large(std::optional<std::size_t> bytes, std::size_t limit) {
  const std::string limit_text = std::to_string(limit) + " bytes";
  api::Problem p = api::Problem::of(413, api::ProblemType::PayloadTooLarge, "The request body is too large",
                                    (bytes ? "the request body has " + std::to_string(*bytes) + " bytes"
                                           : std::string("the request body is longer than the limit")) +
                                        "; the limit is " + limit_text);
  p.errors.push_back({"", "the request body may have at most " + limit_text, api::InputCode::Size});
  return api::problem_response(std::move(p));
}

api::Response unsupported_media_type(BodyType type, std::string_view content_type) {
  std::string detail;
  switch (type) {
    case BodyType::Missing: detail = "the request has no Content-Type; send the body as application/json"; break;
    case BodyType::BadCharset:
      detail = "JSON request bodies are UTF-8; got Content-Type " + clip(content_type);
      break;
    default: detail = "send the request body as application/json, not " + clip(content_type); break;
  }
  return api::problem_response(api::Problem::of(415, api::ProblemType::UnsupportedMediaType, "Unsupported media type", std::move(detail)));
}

api::Response unsupported_content_encoding(std::string_view encoding) {
  return api::problem_response(api::Problem::of(415, api::ProblemType::UnsupportedMediaType, "Unsupported content encoding",
                                  "request bodies are accepted uncompressed only (Content-Encoding " + clip(encoding) +
                                      "); the body limit applies to what is sent"));
}

api::Response bad_request(std::string_view detail) {
  return api::problem_response(api::Problem::of(400, api::ProblemType::BadRequest, "Bad request", std::string(detail)));
}

api::Response internal_error() {
  return api::problem_response(api::Problem::of(500, api::ProblemType::InternalError, "Internal error", "the server failed on this request"));
}

api::Response front_refusal(int status, std::string_view detail, std::size_t body_limit) {
  const auto of = [&](api::ProblemType type, const char* title) {
    return api::problem_response(api::Problem::of(status, type, title, std::string(detail)));
  };
  using T = api::ProblemType;
  switch (status) {
    case 400: return bad_request(detail);
    case 408: return of(T::RequestTimeout, "Request timeout");
    case 413: {
      api::Problem p = api::Problem::of(413, T::PayloadTooLarge, "The request body is too large", std::string(detail));
      p.errors.push_back({"", "the request body may have at most " + std::to_string(body_limit) + " bytes", api::InputCode::Size});
      return api::problem_response(std::move(p));
    }
    case 414: return of(T::UriTooLong, "URI too long");
    case 431: return of(T::RequestHeaderFieldsTooLarge, "Request header fields too large");
    case 500: return internal_error();
    case 501: return of(T::NotImplemented, "Not implemented");
    case 503: return of(T::ServiceUnavailable, "Service unavailable");
    case 505: return of(T::HttpVersionNotSupported, "HTTP version not supported");
    default: return of(T::HttpError, "HTTP error");
  }
}

api::Response http_error(int status, std::size_t body_limit) {
  switch (status) {
    case 400: return bad_request("the request is not valid HTTP/1.1");
    case 413: return payload_too_large(std::nullopt, body_limit);
    case 414:
      return api::problem_response(api::Problem::of(414, api::ProblemType::UriTooLong, "URI too long", "the request line is longer than 8192 bytes"));
    case 416: return api::problem_response(api::Problem::of(416, api::ProblemType::RangeNotSatisfiable, "Range not satisfiable", "the Range header cannot be served"));
    case 500: return internal_error();
    default:
      return api::problem_response(api::Problem::of(status, api::ProblemType::HttpError, "HTTP error", "the request failed with status " + std::to_string(status)));
  }
}

}  // namespace heave::server
