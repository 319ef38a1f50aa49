#include "heave/api/reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "heave/api/limits.hpp"

namespace heave::api {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string format_exact(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string json_pointer(const std::string& parent, std::string_view key) {
  std::string p = parent + "/";
  for (const char c : key) {
    if (c == '~') p += "~0";
    else if (c == '/') p += "~1";
    else p += c;
  }
  return p;
}

std::string json_pointer(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

namespace {

std::string type_name(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    default: return "a number";
  }
}

std::string range_text(Bound lo, Bound hi, std::string_view unit) {
  std::string u;  // appended, not " " + ...: GCC 12 warns falsely (-Wrestrict) on that once inlined
  if (!unit.empty()) (u += ' ') += unit;
  const bool has_lo = std::isfinite(lo.value), has_hi = std::isfinite(hi.value);
  if (has_lo && has_hi && lo.inclusive && hi.inclusive) {
    return "between " + format_number(lo.value) + " and " + format_number(hi.value) + u;
  }
  std::string s;
  if (has_lo) s += (lo.inclusive ? "at least " : "greater than ") + format_number(lo.value) + (has_hi ? "" : u);
  if (has_hi) s += std::string(has_lo ? " and " : "") + (hi.inclusive ? "at most " : "less than ") + format_number(hi.value) + u;
  return s;
}

// A number too large for a double is read as +-DBL_MAX (see parse_request), which no field accepts:
// it is refused at its field as too large rather than the whole document as unreadable.
constexpr double kOverflowed = std::numeric_limits<double>::max();
bool overflowed(double v) { return std::abs(v) == kOverflowed; }
constexpr const char* kTooLarge = "is too large a number (beyond the range of a double, about 1.8e308)";

// An integer field takes any JSON number with an integral value (JSON Schema's integer: 3.0 is 3);
// nullopt for a number with a fraction or beyond long long.
std::optional<long long> integral_value(const Json& j) {
  if (j.is_number_integer()) return std::nullopt;  // (read by the caller, signed or unsigned)
  const double v = j.get<double>();
  if (!std::isfinite(v) || std::trunc(v) != v || std::abs(v) >= 9.2e18) return std::nullopt;
  return static_cast<long long>(v);
}

}  // namespace

ObjectReader::ObjectReader(const Json* value, std::string pointer, std::vector<FieldError>& errors)
    : obj_(value), pointer_(std::move(pointer)), errors_(&errors) {
  if (obj_ != nullptr && !obj_->is_object()) {
    errors_->push_back({pointer_, "must be an object, not " + type_name(*obj_), InputCode::Type});
  }
}

bool ObjectReader::has(std::string_view key) const { return is_object() && obj_->contains(key); }

void ObjectReader::error(std::string_view key, std::string message, ErrorCode code) const {
  errors_->push_back({key.empty() ? pointer_ : pointer_of(key), std::move(message), code});
}

const Json* ObjectReader::get(std::string_view key, Need need) {
  if (!is_object()) return nullptr;
  read_.emplace(key);
  const auto it = obj_->find(key);
  if (it == obj_->end()) {
    if (need == Need::Required) error(key, "is required", InputCode::Required);
    return nullptr;
  }
  return &*it;
}

std::optional<double> ObjectReader::number(std::string_view key, Need need, Bound lo, Bound hi, std::string_view unit) {
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number()) {
    error(key, "must be a number" + (unit.empty() ? std::string() : " in " + std::string(unit)) + ", not " + type_name(*j), InputCode::Type);
    return std::nullopt;
  }
  const double v = j->get<double>();
  if (overflowed(v)) {
    error(key, kTooLarge, InputCode::Range);
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(key, "must be a finite number", InputCode::Range);
    return std::nullopt;
  }
  const bool ok_lo = lo.inclusive ? v >= lo.value : v > lo.value;
  const bool ok_hi = hi.inclusive ? v <= hi.value : v < hi.value;
  if (!ok_lo || !ok_hi) {
    error(key, "must be " + range_text(lo, hi, unit) + " (got " + format_number(v) + ")", InputCode::Range);
    return std::nullopt;
  }
  return v;
}

std::optional<long long> ObjectReader::integer(std::string_view key, Need need, long long lo, long long hi) {
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  const std::string range = "between " + std::to_string(lo) + " and " + std::to_string(hi);
  if (!j->is_number()) {
    error(key, "must be an integer, not " + type_name(*j), InputCode::Type);
    return std::nullopt;
  }
  if (j->is_number_float()) {
    const double d = j->get<double>();
    if (overflowed(d) || (std::isfinite(d) && std::trunc(d) == d && !integral_value(*j))) {
      error(key, "must be " + range + " (got " + (overflowed(d) ? std::string("a number beyond the range of a double") : format_number(d)) + ")",
            InputCode::Range);
      return std::nullopt;
    }
    const std::optional<long long> v = integral_value(*j);
    if (!v) {
      error(key, "must be an integer, not a number with a fraction (got " + format_number(d) + ")", InputCode::Type);
      return std::nullopt;
    }
    if (*v < lo || *v > hi) {
      error(key, "must be " + range + " (got " + std::to_string(*v) + ")", InputCode::Range);
      return std::nullopt;
    }
    return v;
  }
  if (j->is_number_unsigned() && j->get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    error(key, "must be " + range + " (got " + std::to_string(j->get<unsigned long long>()) + ")", InputCode::Range);
    return std::nullopt;
  }
  const long long v = j->get<long long>();
  if (v < lo || v > hi) {
    error(key, "must be " + range + " (got " + std::to_string(v) + ")", InputCode::Range);
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> ObjectReader::seed(std::string_view key, Need need) {
  constexpr std::uint64_t kMaxSeed = (std::uint64_t{1} << 53) - 1;
  const std::string range = "between 0 and 9007199254740991 (2^53 - 1, exact as a number in every JSON client)";
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  if (!j->is_number()) {
    error(key, "must be an integer " + range + ", not " + type_name(*j), InputCode::Type);
    return std::nullopt;
  }
  if (j->is_number_float()) {
    const double d = j->get<double>();
    if (std::isfinite(d) && std::trunc(d) != d) {
      error(key, "must be an integer " + range + ", not a number with a fraction (got " + format_number(d) + ")", InputCode::Type);
      return std::nullopt;
    }
    if (overflowed(d) || d < 0 || d > static_cast<double>(kMaxSeed)) {
      error(key, "must be " + range + " (got " + (overflowed(d) ? std::string("a number beyond the range of a double") : format_number(d)) + ")",
            InputCode::Range);
      return std::nullopt;
    }
    return static_cast<std::uint64_t>(d);
  }
  if (!j->is_number_unsigned() || j->get<std::uint64_t>() > kMaxSeed) {
    error(key, "must be " + range + " (got " + j->dump() + ")", InputCode::Range);
    return std::nullopt;
  }
  return j->get<std::uint64_t>();
}

void ObjectReader::not_applicable(std::string_view key, const std::string& reason) {
  if (get(key, Need::Optional) != nullptr) error(key, reason, InputCode::NotApplicable);
}

std::optional<bool> ObjectReader::boolean(std::string_view key, Need need) {
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  if (!j->is_boolean()) {
    error(key, "must be true or false, not " + type_name(*j), InputCode::Type);
    return std::nullopt;
  }
  return j->get<bool>();
}

std::optional<std::string> ObjectReader::choice(std::string_view key, Need need,
                                                std::span<const std::string_view> options) {
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  std::string list;
  for (const std::string_view o : options) list += (list.empty() ? "" : ", ") + std::string(o);
  if (!j->is_string()) {
    error(key, "must be one of " + list + ", not " + type_name(*j), InputCode::Type);
    return std::nullopt;
  }
  const std::string v = j->get<std::string>();
  for (const std::string_view o : options) {
    if (o == v) return v;
  }
  error(key, "must be one of " + list + " (got \"" + v.substr(0, 64) + "\")", InputCode::Choice);
  return std::nullopt;
}

std::optional<ObjectReader> ObjectReader::object(std::string_view key, Need need) {
  const Json* j = get(key, need);
  if (j == nullptr) return std::nullopt;
  ObjectReader r(j, pointer_of(key), *errors_);
  if (!r.is_object()) return std::nullopt;
  return r;
}

const Json* ObjectReader::array(std::string_view key, Need need, std::size_t max_items) {
  const Json* j = get(key, need);
  if (j == nullptr) return nullptr;
  if (!j->is_array()) {
    error(key, "must be an array, not " + type_name(*j), InputCode::Type);
    return nullptr;
  }
  if (j->size() > max_items) {
    error(key, "may have at most " + std::to_string(max_items) + " items (got " + std::to_string(j->size()) + ")", InputCode::Size);
    return nullptr;
  }
  return j;
}

void ObjectReader::no_other_fields() {
  if (!is_object()) return;
  for (auto it = obj_->begin(); it != obj_->end(); ++it) {
    if (read_.find(it.key()) == read_.end()) {
      std::string allowed;
      for (const std::string& k : read_) allowed += (allowed.empty() ? "" : ", ") + k;
      error(it.key(), "is not a known field" + (allowed.empty() ? std::string() : " (known here: " + allowed + ")"),
            InputCode::UnknownField);
    }
  }
}

long long read_point_count(ObjectReader& r, std::string_view key, long long fallback, long long max, std::string_view what) {
  const auto n = r.integer(key, ObjectReader::Need::Optional, 0, max);
  if (n && *n == 1) r.error(key, "must be 0 (none) or between 2 and " + std::to_string(max) + ": " + std::string(what));
  return n.value_or(fallback);
}

namespace {

// The library's own message without its "[json.exception.parse_error.101] " prefix: the client is
// told what is wrong where, not the library's internal code.
std::string library_message(const Json::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  return what.substr(0, 200);
}

// A copy of `body` with every number token too large for a double (1e999) written as +-DBL_MAX, so
// that the document parses and the field holding it is refused (kOverflowed). Strings are skipped.
std::string clamp_overflowing_numbers(std::string_view body) {
  std::string out;
  out.reserve(body.size());
  std::size_t i = 0;
  while (i < body.size()) {
    const char c = body[i];
    if (c == '"') {
      const std::size_t start = i++;
      while (i < body.size() && body[i] != '"') i += body[i] == '\\' ? 2 : 1;
      i = std::min(i + 1, body.size());
      out.append(body.substr(start, i - start));
      continue;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i;
      while (i < body.size() && std::string_view("0123456789+-.eE").find(body[i]) != std::string_view::npos) ++i;
      const std::string token(body.substr(start, i - start));
      const double v = std::strtod(token.c_str(), nullptr);
      if (std::isinf(v)) {
        out += v < 0 ? "-1.7976931348623157e308" : "1.7976931348623157e308";
      } else {
        out += token;
      }
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

}  // namespace

Parsed parse_request(std::string_view body) {
  Parsed out;
  bool too_deep = false;
  const Json::parser_callback_t limit_depth = [&](int depth, Json::parse_event_t, Json&) {
    if (depth > kMaxJsonDepth) too_deep = true;
    return !too_deep;
  };
  try {
    try {
      out.doc = Json::parse(body.begin(), body.end(), limit_depth, true, false);
    } catch (const Json::out_of_range& e) {
      if (e.id != 406) throw;  // 406: a number too large for a double; read again with it clamped
      too_deep = false;
      const std::string clamped = clamp_overflowing_numbers(body);
      out.doc = Json::parse(clamped.begin(), clamped.end(), limit_depth, true, false);
    }
  } catch (const Json::parse_error& e) {
    out.problem = Problem::malformed_json("invalid JSON at byte " + std::to_string(e.byte) + ": " + library_message(e));
    return out;
  } catch (const Json::exception& e) {
    out.problem = Problem::malformed_json("invalid JSON: " + library_message(e));
    return out;
  }
  if (too_deep) {
    out.problem = Problem::malformed_json("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return out;
  }
  if (!out.doc.is_object()) {
    out.problem = Problem::invalid({{"", "the request must be a JSON object", InputCode::Type}});
  }
  return out;
}

}  // namespace heave::api
