#pragma once
// The request headers the service interprets, as pure functions of their values (testable without
// sockets): the media type of a request body, the encodings a client accepts, request ids.
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

namespace heave::server {

enum class BodyType {
  Json,        // application/json, with no charset or charset=utf-8 (JSON is UTF-8, RFC 8259)
  Missing,     // no Content-Type
  NotJson,     // another media type
  BadCharset,  // application/json with a charset other than UTF-8
};
BodyType classify_body_type(std::string_view content_type);
// A body a text file may come as: no Content-Type, text/plain or application/octet-stream (what a
// browser gives a picked file), with no charset or charset=utf-8.
bool is_text_body(std::string_view content_type);

// Whether `accept_encoding` admits gzip (named or by "*", with q > 0).
bool accepts_gzip(std::string_view accept_encoding);

// Request ids are echoed in a response header and written to the log, so a client's own id is used
// only when it is short and plain.
inline constexpr std::size_t kMaxRequestIdLength = 128;
bool is_sane_request_id(std::string_view id);  // 1..128 of A-Z a-z 0-9 - _ . : @ / + =

// Fresh ids: 32 hex digits, a random per-process prefix and a counter, unique within the process
// and across processes with high probability. Thread-safe.
class RequestIdGenerator {
 public:
  RequestIdGenerator();
  std::string next();

 private:
  std::uint64_t prefix_;
  std::atomic<std::uint64_t> counter_{0};
};

}  // namespace heave::server
