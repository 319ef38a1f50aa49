#include "request_head.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "http_headers.hpp"

namespace heave::server {
namespace {

// RFC 9110 section 5.6.2: token characters.
bool is_tchar(unsigned char c) {
  if (c >= '0' && c <= '9') return true;
  if ((c | 0x20) >= 'a' && (c | 0x20) <= 'z') return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(static_cast<char>(c)) != std::string_view::npos;
}
bool is_token(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return is_tchar(static_cast<unsigned char>(c)); });
}
char lower_ascii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c | 0x20) : c; }
bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return lower_ascii(x) == lower_ascii(y); });
}
std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = lower_ascii(c);
  return r;
}
// The comma-separated elements of a list field, trimmed, empty ones dropped (RFC 9110 section 5.6.1).
std::vector<std::string> list_elements(std::string_view value) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= value.size()) {
    const std::size_t comma = std::min(value.find(',', from), value.size());
    const std::string_view e = trim_ows(value.substr(from, comma - from));
    if (!e.empty()) out.push_back(lower(e));
    from = comma + 1;
  }
  return out;
}

// The end of the line starting at `from` (the index of its LF) or npos. A bare CR is not a line end.
std::size_t line_end(std::string_view bytes, std::size_t from) { return bytes.find('\n', from); }
std::string_view line_at(std::string_view bytes, std::size_t from, std::size_t lf) {
  std::string_view line = bytes.substr(from, lf - from);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

HeadParse refused(int status, std::string detail, RequestHead head = {}) {
  HeadParse p;
  p.state = HeadParse::State::Refused;
  p.status = status;
  p.detail = std::move(detail);
  p.head = std::move(head);
  return p;
}

// Field values may hold visible characters, spaces, tabs and obs-text; never NUL, CR or another
// control byte (RFC 9110 section 5.5).
bool valid_field_value(std::string_view v) {
  return std::none_of(v.begin(), v.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return (c < 0x20 && c != '\t') || c == 0x7f;
  });
}
bool valid_target(std::string_view t) {
  return !t.empty() && std::none_of(t.begin(), t.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c <= 0x20 || c == 0x7f;
  });
}

bool parse_request_line(std::string_view line, RequestHead& head, int& status, std::string& detail) {
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos) {
    status = 400;
    detail = "the request line is not METHOD TARGET HTTP/1.1";
    return false;
  }
  const std::string_view method = line.substr(0, sp1), target = line.substr(sp1 + 1, sp2 - sp1 - 1),
                         version = line.substr(sp2 + 1);
  if (!is_token(method)) {
    status = 400;
    detail = "the request method is not a token";
    return false;
  }
  head.method = std::string(method);
  if (!valid_target(target)) {
    status = 400;
    detail = "the request target is empty or holds a control byte";
    return false;
  }
  head.target = std::string(target);
  if (version.size() != 8 || version.substr(0, 5) != "HTTP/" || version[6] != '.' || version[5] < '0' || version[5] > '9' ||
      version[7] < '0' || version[7] > '9') {
    status = 400;
    detail = "the request line does not end in an HTTP version";
    return false;
  }
  if (version[5] != '1') {
    status = 505;
    detail = "only HTTP/1.0 and HTTP/1.1 are served";
    return false;
  }
  head.version = std::string(version);
  return true;
}

// RFC 9112 section 6: the body's framing from Transfer-Encoding and Content-Length.
bool parse_framing(RequestHead& head, int& status, std::string& detail) {
  std::vector<std::string> codings;
  bool has_te = false;
  int lengths = 0;
  std::string_view length;
  for (const auto& [name, value] : head.fields) {
    if (iequals(name, "Transfer-Encoding")) {
      has_te = true;
      for (std::string& c : list_elements(value)) codings.push_back(std::move(c));
    } else if (iequals(name, "Content-Length")) {
      ++lengths;
      length = value;
    }
  }
  status = 400;
  if (has_te) {
    if (lengths > 0) {
      detail = "the request has both Transfer-Encoding and Content-Length";
      return false;
    }
    if (head.version == "HTTP/1.0") {
      detail = "an HTTP/1.0 request cannot use Transfer-Encoding";
      return false;
    }
    if (codings.empty() || codings.back() != "chunked") {
      detail = "the final transfer coding is not chunked, so the body's length is unknown";
      return false;
    }
    if (std::count(codings.begin(), codings.end(), "chunked") > 1) {
      detail = "the chunked transfer coding is applied more than once";
      return false;
    }
    if (codings.size() > 1) {
      status = 501;
      detail = "transfer coding " + codings.front() + " is not implemented; only chunked is";
      return false;
    }
    head.framing = BodyFraming::Chunked;
    return true;
  }
  if (lengths > 1) {
    detail = "the request has more than one Content-Length";
    return false;
  }
  if (lengths == 1) {
    std::uint64_t n = 0;
    const auto r = std::from_chars(length.data(), length.data() + length.size(), n);
    const bool digits = !length.empty() && std::all_of(length.begin(), length.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || r.ec != std::errc() || r.ptr != length.data() + length.size()) {
      detail = "the Content-Length is not a decimal number of bytes";
      return false;
    }
    head.content_length = n;
    head.framing = n > 0 ? BodyFraming::Length : BodyFraming::None;
  }
  return true;
}

}  // namespace

HeadParse parse_request_head(std::string_view bytes, const HeadLimits& limits) {
  // Empty lines before the request line are ignored (RFC 9112 section 2.2), a few of them.
  std::size_t pos = 0;
  for (int i = 0; i < 4; ++i) {
    if (bytes.substr(pos, 2) == "\r\n") pos += 2;
    else if (bytes.substr(pos, 1) == "\n") pos += 1;
    else break;
  }
  const std::size_t start = pos;
  const std::size_t first_lf = line_end(bytes, pos);
  if (first_lf == std::string_view::npos) {
    if (bytes.size() - start > limits.max_request_line_bytes) {
      return refused(414, "the request line is longer than " + std::to_string(limits.max_request_line_bytes) + " bytes");
    }
    return {};
  }
  if (first_lf - start > limits.max_request_line_bytes) {
    return refused(414, "the request line is longer than " + std::to_string(limits.max_request_line_bytes) + " bytes");
  }
  RequestHead head;
  int status = 0;
  std::string detail;
  if (!parse_request_line(line_at(bytes, start, first_lf), head, status, detail)) return refused(status, detail, head);

  const std::string head_limit = "at most " + std::to_string(limits.max_header_count) + " header fields and " +
                                 std::to_string(limits.max_head_bytes) + " bytes of request head are accepted";
  pos = first_lf + 1;
  for (;;) {
    const std::size_t lf = line_end(bytes, pos);
    if (lf == std::string_view::npos) {
      if (bytes.size() - start > limits.max_head_bytes) return refused(431, "the request head is too large; " + head_limit, head);
      return {};
    }
    if (lf + 1 - start > limits.max_head_bytes) return refused(431, "the request head is too large; " + head_limit, head);
    const std::string_view line = line_at(bytes, pos, lf);
    pos = lf + 1;
    if (line.empty()) break;
    if (head.fields.size() >= limits.max_header_count) {
      return refused(431, "the request has more than " + std::to_string(limits.max_header_count) + " header fields; " + head_limit, head);
    }
    if (line.front() == ' ' || line.front() == '\t') return refused(400, "a header field line is folded (obs-fold)", head);
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return refused(400, "a header field line has no colon", head);
    const std::string_view name = line.substr(0, colon);
    if (!name.empty() && (name.back() == ' ' || name.back() == '\t')) {
      return refused(400, "whitespace between a header field name and its colon", head);
    }
    if (!is_token(name)) return refused(400, "a header field name is not a token", head);
    const std::string_view value = trim_ows(line.substr(colon + 1));
    if (!valid_field_value(value)) return refused(400, "header field " + std::string(name) + " holds a control byte", head);
    head.fields.emplace_back(std::string(name), std::string(value));
  }
  head.head_bytes = pos;

  int hosts = 0;
  for (const auto& [name, value] : head.fields) {
    if (iequals(name, "Host")) ++hosts;
    if (iequals(name, "Expect") && iequals(value, "100-continue")) head.expect_continue = true;
    if (iequals(name, "Connection")) {
      for (const std::string& option : list_elements(value)) {
        if (option == "close") head.close = true;
        if (option == "keep-alive" && head.version == "HTTP/1.0") head.close = false;
      }
    }
  }
  if (hosts > 1) return refused(400, "the request has more than one Host", head);
  if (head.version == "HTTP/1.0") {
    bool keep = false;
    for (const auto& [name, value] : head.fields) {
      if (!iequals(name, "Connection")) continue;
      for (const std::string& option : list_elements(value)) keep = keep || option == "keep-alive";
    }
    head.close = head.close || !keep;
  }
  if (!parse_framing(head, status, detail)) return refused(status, detail, head);
  HeadParse p;
  p.state = HeadParse::State::Complete;
  p.head = std::move(head);
  return p;
}

std::string_view head_field(std::string_view bytes, std::string_view name) {
  std::size_t pos = bytes.find_first_not_of("\r\n");  // (empty lines before a request are allowed)
  if (pos == std::string_view::npos) return {};
  std::size_t lf = line_end(bytes, pos);  // the request line
  while (lf != std::string_view::npos) {
    pos = lf + 1;
    lf = line_end(bytes, pos);
    if (lf == std::string_view::npos) break;
    const std::string_view line = line_at(bytes, pos, lf);
    if (line.empty()) break;  // the end of the head
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || !iequals(line.substr(0, colon), name)) continue;
    const std::string_view value = trim_ows(line.substr(colon + 1));
    return valid_field_value(value) ? value : std::string_view();
  }
  return {};
}

std::string canonical_head(const RequestHead& head, std::uint64_t body_bytes) {
  std::string out;
  out.reserve(head.head_bytes + 32);
  out.append(head.method).append(" ").append(head.target).append(" ").append(head.version).append("\r\n");
  bool had_length = false;
  for (const auto& [name, value] : head.fields) {
    if (iequals(name, "Content-Length")) {
      had_length = true;
      continue;
    }
    if (iequals(name, "Transfer-Encoding") || iequals(name, "Expect")) continue;
    out.append(name).append(": ").append(value).append("\r\n");
  }
  if (body_bytes > 0 || had_length || head.framing == BodyFraming::Chunked) {
    out.append("Content-Length: ").append(std::to_string(body_bytes)).append("\r\n");
  }
  out.append("\r\n");
  return out;
}

ChunkedDecoder::ChunkedDecoder(std::size_t max_body_bytes, std::size_t max_line_bytes)
    : max_body_bytes_(max_body_bytes), max_line_bytes_(max_line_bytes) {}

ChunkedDecoder::Status ChunkedDecoder::feed(std::string_view in, std::size_t& pos, std::string& body) {
  for (;;) {
    switch (part_) {
      case Part::Data: {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(remaining_, in.size() - pos));
        body.append(in.data() + pos, n);
        pos += n;
        remaining_ -= n;
        if (remaining_ > 0) return Status::NeedMore;
        part_ = Part::DataEnd;
        break;
      }
      case Part::DataEnd:
        if (in.size() - pos < 2) return Status::NeedMore;
        if (in.substr(pos, 2) != "\r\n") return Status::Malformed;
        pos += 2;
        part_ = Part::Size;
        break;
      case Part::Size:
      case Part::Trailer: {
        const std::size_t lf = in.find('\n', pos);
        if (lf == std::string_view::npos) return in.size() - pos > max_line_bytes_ ? Status::Malformed : Status::NeedMore;
        if (lf == pos || in[lf - 1] != '\r' || lf - pos > max_line_bytes_) return Status::Malformed;
        const std::string_view line = in.substr(pos, lf - 1 - pos);
        pos = lf + 1;
        if (part_ == Part::Trailer) {
          if (line.empty()) return Status::Done;
          trailer_bytes_ += line.size() + 2;
          if (trailer_bytes_ > max_line_bytes_ || line.find(':') == std::string_view::npos) return Status::Malformed;
          break;
        }
        // chunk-size [ chunk-ext ]: hex digits, then nothing or ";..." (or whitespace before it).
        std::size_t digits = 0;
        while (digits < line.size() && std::isxdigit(static_cast<unsigned char>(line[digits]))) ++digits;
        const std::string_view rest = line.substr(digits);
        if (digits == 0 || digits > 15 || !(rest.empty() || rest.front() == ';' || rest.front() == ' ' || rest.front() == '\t')) {
          return Status::Malformed;
        }
        std::uint64_t size = 0;
        std::from_chars(line.data(), line.data() + digits, size, 16);
        if (!valid_field_value(rest)) return Status::Malformed;
        if (size == 0) {
          part_ = Part::Trailer;
          break;
        }
        if (body.size() + size > max_body_bytes_) return Status::TooLarge;
        remaining_ = size;
        part_ = Part::Data;
        break;
      }
    }
  }
}

}  // namespace heave::server
