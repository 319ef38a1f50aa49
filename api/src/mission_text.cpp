// Text handling shared by the mission readers and writers: lines, numbers, problem documents.
#include <charconv>
#include <cmath>
#include <cstdio>

#include "heave/api/limits.hpp"
#include "mission_io.hpp"

namespace heave::api::missions {

std::string Place::field() const {
  if (!pointer.empty()) return pointer;
  if (line > 0) return "line " + std::to_string(line);
  return "";
}

Problem invalid_mission(std::vector<FieldError> errors) {
  std::string detail;
  if (errors.size() == 1) {
    detail = (errors.front().field.empty() ? "" : errors.front().field + ": ") + errors.front().message;
  } else {
    detail = errors.front().message + "; see errors (" + std::to_string(errors.size() - 1) + " more)";
  }
  Problem p =
      Problem::of(422, ProblemType::InvalidMission, "The file is not a mission heave can read", std::move(detail));
  p.errors = std::move(errors);
  return p;
}

Problem invalid_mission(const Place& at, std::string message, ErrorCode code) {
  return invalid_mission({{at.field(), std::move(message), code}});
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::optional<Problem> check_text(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') {
      return invalid_mission(Place{},
                             "the file is not text: byte " + std::to_string(i) + " is the control character " +
                                 std::to_string(c) + (c == 0 ? " (NUL)" : ""),
                             InputCode::NotText);
    }
  }
  return std::nullopt;
}

std::variant<TextLines, Problem> split_lines(std::string_view text) {
  TextLines out;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte-order mark
  if (auto p = check_text(text)) return *p;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (line.ends_with('\r')) line.remove_suffix(1);
    out.lines.push_back(line);
    if (out.lines.size() > kMaxMissionLines) {
      return invalid_mission(
          Place{}, "the file has more than " + std::to_string(kMaxMissionLines) + " lines, the limit of a mission file",
          InputCode::TooManyLines);
    }
    start = end + 1;
  }
  return out;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  for (const char c : s) {  // from_chars alone would take "inf", "nan" and hex digits after "0x"
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) {
      return std::nullopt;
    }
  }
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out("\"");  // appended, not "\"" + ...: GCC 12 warns falsely (-Wrestrict) on that
  out += s.substr(0, kMax);
  out += s.size() > kMax ? "...\"" : "\"";
  return out;
}

std::string text_number(double v) {
  if (v == 0) return "0";  // also -0
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9f", v);
  std::string s(buf);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

}  // namespace heave::api::missions
