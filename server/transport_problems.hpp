#pragma once
// Problem documents for what the transport refuses before an api handler sees the request: unknown
// paths and methods, bodies that are too large or not JSON, HTTP it cannot parse. Each names the limit
// or the expectation it enforces.
#include <cstddef>
#include <optional>
#include <string_view>

#include "heave/api/handlers.hpp"
#include "http_headers.hpp"

namespace heave::server {

api::Response not_found(std::string_view path);
api::Response method_not_allowed(std::string_view method, std::string_view path, std::string_view allow);
// `bytes`: the declared size, when the request declared one.
api::Response payload_too_large(std::optional<std::size_t> bytes, std::size_t limit);
api::Response unsupported_media_type(BodyType type, std::string_view content_type);
api::Response unsupported_content_encoding(std::string_view encoding);
api::Response bad_request(std::string_view detail);
api::Response internal_error();
// What the connection front (connection_front.hpp) refuses before a worker sees the request: 400
// framing, 408 too slow, 413, 414, 431 header fields, 500 a worker failed outside its handlers, 501
// transfer coding, 503 busy, 505 version.
api::Response front_refusal(int status, std::string_view detail, std::size_t body_limit);
// Any other status httplib sets by itself (414 URI too long, 416 range, ...).
api::Response http_error(int status, std::size_t body_limit);

}  // namespace heave::server
