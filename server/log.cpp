#include "log.hpp"

#include <unistd.h>

#include "buffered_sink.hpp"
#include "heave/api/json_writer.hpp"

#include <charconv>
#include <cstdio>

namespace heave::server {
namespace {

using api::append_json_string;

// Text values are bare when they are plain, else quoted with JSON escapes: one event, one line.
void append_text_value(std::string& out, std::string_view s) {
  bool plain = !s.empty();
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || c == '"' || c == '\\' || c == '=' || u >= 0x7f) {
      plain = false;
      break;
    }
  }
  if (plain) out += s;
  else append_json_string(out, s);
}

template <class T>
void append_number(std::string& out, T v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::optional<LogFormat> parse_log_format(std::string_view name) {
  if (name == "text") return LogFormat::Text;
  if (name == "json") return LogFormat::Json;
  return std::nullopt;
}

std::optional<spdlog::level::level_enum> parse_log_level(std::string_view name) {
  for (const auto level : {spdlog::level::trace, spdlog::level::debug, spdlog::level::info, spdlog::level::warn,
                           spdlog::level::err, spdlog::level::critical, spdlog::level::off}) {
    const auto sv = spdlog::level::to_string_view(level);
    if (name == std::string_view(sv.data(), sv.size())) return level;
  }
  if (name == "warn") return spdlog::level::warn;  // spdlog's own names are "warning" and "error"
  return std::nullopt;
}

std::shared_ptr<spdlog::logger> make_logger(LogFormat format, spdlog::level::level_enum level, spdlog::sink_ptr sink) {
  if (!sink) sink = std::make_shared<BufferedFdSink>(STDERR_FILENO);
  auto logger = std::make_shared<spdlog::logger>("heave", std::move(sink));
  logger->set_pattern(format == LogFormat::Json ? R"({"time":"%Y-%m-%dT%H:%M:%S.%fZ","level":"%l",%v})"
                                                : "%Y-%m-%dT%H:%M:%S.%fZ %l %v",
                      spdlog::pattern_time_type::utc);
  logger->set_level(level);
  logger->flush_on(spdlog::level::warn);  // problems are written at once; access lines in batches
  return logger;
}

LogLine::LogLine(LogFormat format, std::string_view event) : format_(format) {
  out_.reserve(256);
  if (format_ == LogFormat::Json) {
    out_ += "\"event\":";
    append_json_string(out_, event);
  } else {
    out_ += event;
  }
}

void LogLine::key(std::string_view k) {
  if (format_ == LogFormat::Json) {
    out_ += ',';
    append_json_string(out_, k);
    out_ += ':';
  } else {
    out_ += ' ';
    out_ += k;
    out_ += '=';
  }
}

LogLine& LogLine::field(std::string_view k, std::string_view value) {
  key(k);
  if (format_ == LogFormat::Json) append_json_string(out_, value);
  else append_text_value(out_, value);
  return *this;
}

LogLine& LogLine::field(std::string_view k, long long value) {
  key(k);
  append_number(out_, value);
  return *this;
}

LogLine& LogLine::field(std::string_view k, unsigned long long value) {
  key(k);
  append_number(out_, value);
  return *this;
}

LogLine& LogLine::field(std::string_view k, double value) {
  key(k);
  append_number(out_, value);
  return *this;
}

LogLine& LogLine::field_fixed(std::string_view k, double value, int decimals) {
  key(k);
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  out_.append(buf, r.ptr);
  return *this;
}

}  // namespace heave::server
