#pragma once
// Problem documents (RFC 9457): every refusal of a request, from the CLI and over HTTP alike.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace heave::api {

struct FieldError {
  std::string field;    // JSON pointer into the request (RFC 6901), "" for the whole document
  std::string message;  // says the reason, with the limit and unit where there is one
  std::string code;     // machine-readable: required, type, range, unknown_field, choice, size, or a
                        // core ReturnCode name such as hover_impossible
  // With code envelope_violated: the leg of a schedule, the depth the trajectory would reach and the
  // envelope's limit it passes [m]; written as "leg", "depth_m" and "limit_m" when present.
  std::optional<std::size_t> leg{};
  std::optional<double> depth_m{};
  std::optional<double> limit_m{};
};

struct Problem {
  int status = 422;
  std::string type;   // urn:heave:problem:<slug>
  std::string title;
  std::string detail;
  std::vector<FieldError> errors;

  std::string to_json() const;

  static Problem malformed_json(std::string detail);
  static Problem invalid(std::vector<FieldError> errors);
  static Problem of(int status, std::string slug, std::string title, std::string detail);
};

}  // namespace heave::api
