#pragma once
// The request headers the service interprets, as pure functions of their values (testable without
// sockets): the media type of a request body, the encodings a client accepts, request ids.
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

namespace heave::server {

// Optional whitespace (spaces and tabs, RFC 9110 section 5.6.3) removed from both ends: how every
// header value and list element the service reads is trimmed.
std::string_view trim_ows(std::string_view s);

// A Content-Type value read once: its media type and its charset parameter, unquoted, both as sent
// (compared case-insensitively by the callers); other parameters are ignored, and of several charsets
// the last counts.
struct MediaType {
  bool present = false;        // the value is not empty or blank
  std::string_view type;       // "application/json"
  bool has_charset = false;
  std::string_view charset;    // "utf-8"
};
MediaType parse_media_type(std::string_view content_type);  // views into content_type

enum class BodyType {
  Json,        // application/json, with no charset or charset=utf-8 (JSON is UTF-8, RFC 8259)
  Missing,     // no Content-Type
  NotJson,     // another media type
  BadCharset,  // application/json with a charset other than UTF-8
};
BodyType classify_body_type(const MediaType& media_type);
// A body a text file may come as: no Content-Type, text/plain or application/octet-stream (what a
// browser gives a picked file), with no charset or charset=utf-8 (or us-ascii).
bool is_text_body(const MediaType& media_type);
inline BodyType classify_body_type(std::string_view content_type) { return classify_body_type(parse_media_type(content_type)); }
inline bool is_text_body(std::string_view content_type) { return is_text_body(parse_media_type(content_type)); }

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
