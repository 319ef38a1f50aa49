#pragma once
// The head of an HTTP/1.1 request as the service's front (connection_front.hpp) reads it, before any
// handler sees it: the request line, the header fields within their count and size limits, and the
// framing of the body by RFC 9112 section 6. Pure functions of bytes, testable without sockets.
//
// Framing is strict because bytes that one reader takes for a body and another for a request are
// request smuggling: a Content-Length given twice (even twice the same), one that is not a plain
// decimal number, Content-Length together with Transfer-Encoding, whitespace before a field's colon,
// a folded field line or a control byte in a field are 400; a transfer coding other than a single
// final "chunked" is 501 (400 when chunked is not last). Each ends the connection.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace heave::server {

struct HeadLimits {
  std::size_t max_request_line_bytes = 8192;  // 414 beyond
  std::size_t max_head_bytes = 16384;         // request line and header fields together: 431 beyond
  std::size_t max_header_count = 100;         // header field lines: 431 beyond
};

enum class BodyFraming { None, Length, Chunked };

struct RequestHead {
  std::size_t head_bytes = 0;  // of the head in the bytes given, its final empty line included
  std::string method, target, version;
  std::vector<std::pair<std::string, std::string>> fields;  // in order, values without surrounding whitespace
  BodyFraming framing = BodyFraming::None;
  std::uint64_t content_length = 0;  // BodyFraming::Length
  bool expect_continue = false;      // "Expect: 100-continue"
  bool close = false;                // the client ends the connection after this response
};

struct HeadParse {
  enum class State { Incomplete, Complete, Refused };
  State state = State::Incomplete;
  RequestHead head;   // Complete; method and target also when Refused after the request line
  int status = 0;     // Refused: 400, 414, 431, 501 or 505
  std::string detail;  // Refused: why, for the problem document
};

// Parses the request head at the start of `bytes` (empty lines before it are skipped and counted in
// head_bytes). Incomplete while the head has not ended and the limits allow more.
HeadParse parse_request_head(std::string_view bytes, const HeadLimits& limits);

// The value of the first field called `name` (case-insensitive) in what arrived of a request head at
// the start of `bytes`: the head may be partial or refused, and `bytes` may go on with a body (the
// scan stops at the head's empty line; a last line without its LF is not read). "" when absent or
// when the value holds a control byte. For the fields an answer echoes (Origin, X-Request-Id) when
// the front refuses a request it has not parsed whole.
std::string_view head_field(std::string_view bytes, std::string_view name);

// The head handed to cpp-httplib: the request line and the fields as sent, without
// Transfer-Encoding, Content-Length and Expect (the front has read the body and answered the
// expectation), and with the Content-Length of the body as read when the request had a body.
std::string canonical_head(const RequestHead& head, std::uint64_t body_bytes);

// Decodes a chunked body as it arrives (RFC 9112 section 7.1): chunk extensions are ignored, trailer
// fields are read and dropped, every line must end in CRLF.
class ChunkedDecoder {
 public:
  enum class Status { NeedMore, Done, Malformed, TooLarge };
  ChunkedDecoder(std::size_t max_body_bytes, std::size_t max_line_bytes);
  // Consumes bytes of `in` from `pos` on (advancing it) and appends the data to `body`.
  Status feed(std::string_view in, std::size_t& pos, std::string& body);

 private:
  enum class Part { Size, Data, DataEnd, Trailer };
  Part part_ = Part::Size;
  std::uint64_t remaining_ = 0;
  std::size_t max_body_bytes_, max_line_bytes_, trailer_bytes_ = 0;
};

}  // namespace heave::server
