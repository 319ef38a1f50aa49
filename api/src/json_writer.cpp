#include "heave/api/json_writer.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

namespace heave::api {

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_.push_back(',');
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_.push_back('{');
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  out_.push_back('}');
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  out_.push_back('[');
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  out_.push_back(']');
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view k) {
  value(k);
  out_.push_back(':');
  after_key_ = true;
  return *this;
}

namespace {

// Writes v at p (room for 32 characters) and returns the end. Whole numbers below 1e5 in magnitude
// (thrust bounds, zeros, counts) take the integer path, about ten times cheaper than the shortest
// round-trip form and identical to it for them. The others: fmt's compiled "{}" (Dragonbox), the
// shortest form that reads back exactly, 27 ns per number here against 37 for std::to_chars
// (heave_bench_serialisation); the two differ only in writing whole numbers from 1e16 up with an
// exponent.
char* write_number(char* p, double v) {
  if (!std::isfinite(v)) {
    std::memcpy(p, "null", 4);
    return p + 4;
  }
  if (v == 0) {  // also -0: no "-0"
    *p = '0';
    return p + 1;
  }
  if (std::abs(v) < 1e5) {
    const auto i = static_cast<long>(v);
    if (static_cast<double>(i) == v) return std::to_chars(p, p + 32, i).ptr;
  }
  return fmt::format_to(p, FMT_COMPILE("{}"), v);
}

}  // namespace

void JsonWriter::number(double v) {
  char buf[32];
  out_.append(buf, write_number(buf, v));
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  number(v);
  return *this;
}

JsonWriter& JsonWriter::value(long long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, res.ptr);
  return *this;
}

JsonWriter& JsonWriter::value(unsigned long long v) {
  separate();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, res.ptr);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_.append(v ? "true" : "false");
  return *this;
}

namespace {

// Length of the well-formed UTF-8 sequence at s[i], or 0 if it is not one (RFC 3629: no overlongs,
// no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const auto cont = [&](std::size_t k) { return i + k < s.size() && (b(k) & 0xC0) == 0x80; };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    if ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) > 0x9F)) return 0;
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3)) return 0;
    if ((c == 0xF0 && b(1) < 0x90) || (c == 0xF4 && b(1) > 0x8F)) return 0;
    return 4;
  }
  return 0;
}

}  // namespace

void append_json_string(std::string& out, std::string_view v) {
  out.push_back('"');
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    if (static_cast<unsigned char>(c) >= 0x80) {
      // Messages and log lines may quote bytes of a malformed request: copy valid UTF-8, replace
      // anything else with U+FFFD so the output is always valid JSON.
      const std::size_t n = utf8_sequence(v, i);
      if (n == 0) {
        out.append("\\ufffd");
      } else {
        out.append(v.substr(i, n));
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': out.append("\\\""); break;
      case '\\': out.append("\\\\"); break;
      case '\n': out.append("\\n"); break;
      case '\r': out.append("\\r"); break;
      case '\t': out.append("\\t"); break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char* hex = "0123456789abcdef";
          out.append("\\u00");
          out.push_back(hex[(c >> 4) & 0xf]);
          out.push_back(hex[c & 0xf]);
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

JsonWriter& JsonWriter::value(std::string_view v) {
  separate();
  append_json_string(out_, v);
  return *this;
}

JsonWriter& JsonWriter::null() {
  separate();
  out_.append("null");
  return *this;
}

JsonWriter& JsonWriter::numbers(std::span<const double> values) {
  begin_array();
  // Written straight into the string's storage: at most 24 characters and a comma per number.
  const std::size_t start = out_.size();
  out_.resize(start + values.size() * 25);
  char* const begin = out_.data() + start;
  char* p = begin;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) *p++ = ',';
    p = write_number(p, values[i]);
  }
  out_.resize(start + static_cast<std::size_t>(p - begin));
  first_.back() = values.empty();
  return end_array();
}

}  // namespace heave::api
