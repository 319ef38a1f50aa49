#pragma once
// The service's log: spdlog to standard error, one line per event, as text (logfmt-like `key=value`)
// or as JSON lines for a log collector. Events are built with LogLine so both formats carry the same
// fields and every value is escaped (request paths and ids come from clients).
#include <spdlog/spdlog.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace heave::server {

enum class LogFormat { Text, Json };

std::optional<LogFormat> parse_log_format(std::string_view name);   // "text" or "json"
std::optional<spdlog::level::level_enum> parse_log_level(std::string_view name);  // trace ... off

// A logger writing to `sink` (standard error, batched, when null) in `format`, with UTC timestamps.
std::shared_ptr<spdlog::logger> make_logger(LogFormat format, spdlog::level::level_enum level,
                                            spdlog::sink_ptr sink = nullptr);

// One event: its name, then fields in order.
class LogLine {
 public:
  LogLine(LogFormat format, std::string_view event);
  LogLine& field(std::string_view key, std::string_view value);
  LogLine& field(std::string_view key, const char* value) { return field(key, std::string_view(value)); }
  LogLine& field(std::string_view key, long long value);
  LogLine& field(std::string_view key, int value) { return field(key, static_cast<long long>(value)); }
  LogLine& field(std::string_view key, unsigned long long value);
  LogLine& field(std::string_view key, unsigned long value) { return field(key, static_cast<unsigned long long>(value)); }
  LogLine& field(std::string_view key, double value);
  LogLine& field_fixed(std::string_view key, double value, int decimals);  // e.g. 0.412 ms, not 0.41199999
  // The message to hand to the logger: with JSON, the members after the pattern's time and level.
  const std::string& str() const { return out_; }

 private:
  void key(std::string_view k);
  LogFormat format_;
  std::string out_;
};

}  // namespace heave::server
