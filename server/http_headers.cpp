#include "http_headers.hpp"

#include <cctype>
#include <charconv>
#include <random>

namespace heave::server {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

// Splits `s` at `sep`, calling f on each trimmed part.
template <class F>
void for_each_part(std::string_view s, char sep, F f) {
  while (true) {
    const std::size_t at = s.find(sep);
    f(trim_ows(s.substr(0, at)));
    if (at == std::string_view::npos) return;
    s.remove_prefix(at + 1);
  }
}

std::string_view unquote(std::string_view v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

std::string_view trim_ows(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

MediaType parse_media_type(std::string_view content_type) {
  MediaType m;
  m.present = !trim_ows(content_type).empty();
  bool first = true;
  for_each_part(content_type, ';', [&](std::string_view part) {
    if (first) {
      m.type = part;
      first = false;
      return;
    }
    const std::size_t eq = part.find('=');
    if (eq == std::string_view::npos || !iequals(trim_ows(part.substr(0, eq)), "charset")) return;
    m.has_charset = true;
    m.charset = unquote(trim_ows(part.substr(eq + 1)));
  });
  return m;
}

BodyType classify_body_type(const MediaType& m) {
  if (!m.present) return BodyType::Missing;
  if (!iequals(m.type, "application/json")) return BodyType::NotJson;
  const bool utf8 = !m.has_charset || iequals(m.charset, "utf-8") || iequals(m.charset, "utf8");
  return utf8 ? BodyType::Json : BodyType::BadCharset;
}

bool is_text_body(const MediaType& m) {
  if (!m.present) return true;
  const bool text = iequals(m.type, "text/plain") || iequals(m.type, "application/octet-stream");
  const bool charset_ok = !m.has_charset || iequals(m.charset, "utf-8") || iequals(m.charset, "utf8") || iequals(m.charset, "us-ascii");
  return text && charset_ok;
}

bool accepts_gzip(std::string_view accept_encoding) {
  bool gzip = false;
  for_each_part(accept_encoding, ',', [&](std::string_view item) {
    std::string_view coding = item;
    double q = 1.0;
    if (const std::size_t semi = item.find(';'); semi != std::string_view::npos) {
      coding = trim_ows(item.substr(0, semi));
      const std::string_view param = trim_ows(item.substr(semi + 1));
      if (param.size() > 2 && (param[0] == 'q' || param[0] == 'Q') && param[1] == '=') {
        const std::string_view value = param.substr(2);
        if (std::from_chars(value.data(), value.data() + value.size(), q).ec != std::errc()) q = 0;
      }
    }
    if ((iequals(coding, "gzip") || coding == "*") && q > 0) gzip = true;
  });
  return gzip;
}

bool is_sane_request_id(std::string_view id) {
  if (id.empty() || id.size() > kMaxRequestIdLength) return false;
  for (const char c : id) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == ':' ||
                    c == '@' || c == '/' || c == '+' || c == '=';
    if (!ok) return false;
  }
  return true;
}

RequestIdGenerator::RequestIdGenerator() {
  std::random_device rd;
  prefix_ = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

std::string RequestIdGenerator::next() {
  static constexpr char kHex[] = "0123456789abcdef";
  const std::uint64_t n = counter_.fetch_add(1, std::memory_order_relaxed);
  std::string id(32, '0');
  for (int i = 0; i < 16; ++i) {
    id[static_cast<std::size_t>(15 - i)] = kHex[(prefix_ >> (4 * i)) & 0xf];
    id[static_cast<std::size_t>(31 - i)] = kHex[(n >> (4 * i)) & 0xf];
  }
  return id;
}

}  // namespace heave::server
