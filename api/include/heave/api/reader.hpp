#pragma once
// Reading request documents field by field: every problem is recorded with the JSON pointer of the
// field and a reason that quotes the limit and unit, and reading goes on so that one response lists
// every invalid field. Unknown fields are errors too: a typo must not be silently ignored.
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "heave/api/problem.hpp"

namespace heave::api {

using Json = nlohmann::json;

// One end of an allowed interval.
struct Bound {
  double value;
  bool inclusive = true;
  static Bound above(double v) { return {v, false}; }  // exclusive lower bound
  static Bound none_high() { return {std::numeric_limits<double>::infinity(), true}; }
};

std::string format_number(double v);  // compact, %g-like
std::string format_exact(double v);   // shortest form that reads back as the same double
std::string json_pointer(const std::string& parent, std::string_view key);
std::string json_pointer(const std::string& parent, std::size_t index);

class ObjectReader {
 public:
  enum class Need { Required, Optional };

  // `value` is the object to read (nullptr when absent); `pointer` its JSON pointer.
  ObjectReader(const Json* value, std::string pointer, std::vector<FieldError>& errors);

  bool is_object() const { return obj_ != nullptr && obj_->is_object(); }
  std::string pointer_of(std::string_view key) const { return json_pointer(pointer_, key); }
  bool has(std::string_view key) const;
  std::vector<FieldError>& errors() const { return *errors_; }
  void error(std::string_view key, std::string message, ErrorCode code = InputCode::Range) const;

  std::optional<double> number(std::string_view key, Need need, Bound lo, Bound hi, std::string_view unit);
  std::optional<long long> integer(std::string_view key, Need need, long long lo, long long hi);
  // A random seed: an integer in [0, 2^53 - 1], so that every JSON client holds it exactly.
  std::optional<std::uint64_t> seed(std::string_view key, Need need);
  std::optional<bool> boolean(std::string_view key, Need need);
  std::optional<std::string> choice(std::string_view key, Need need, std::span<const std::string_view> options);
  std::optional<std::string> choice(std::string_view key, Need need, std::initializer_list<std::string_view> options) {
    return choice(key, need, std::span<const std::string_view>(options.begin(), options.size()));
  }
  // A nested object; its reader records into the same error list.
  std::optional<ObjectReader> object(std::string_view key, Need need);
  // An array of at most max_items elements.
  const Json* array(std::string_view key, Need need, std::size_t max_items);

  // A field of the API that does not apply here: marks `key` as known and, when it is present, records
  // `reason` (code not_applicable) rather than ignoring it.
  void not_applicable(std::string_view key, const std::string& reason);

  // Records an "unknown field" error for every key that was not read.
  void no_other_fields();

 private:
  const Json* get(std::string_view key, Need need);

  const Json* obj_;
  std::string pointer_;
  std::vector<FieldError>* errors_;
  std::set<std::string, std::less<>> read_;
};

// A count of samples that include the first and the last instant ("samples", "series_points",
// "band_points"): 0 for none, or 2 to `max`; `fallback` when absent. `what` names them in the message
// ("the samples include the start and the arrival").
long long read_point_count(ObjectReader& r, std::string_view key, long long fallback, long long max, std::string_view what);

// Parses a request body. Refuses invalid JSON (with the byte offset), nesting deeper than
// kMaxJsonDepth, and a top level that is not an object.
struct Parsed {
  Json doc;
  std::optional<Problem> problem;
};
Parsed parse_request(std::string_view body);

}  // namespace heave::api
