#pragma once
// Problem documents (RFC 9457): every refusal of a request, from the CLI and over HTTP alike. Their
// types and field codes are closed sets (ProblemType, ErrorCode), listed by problem_types() and
// error_codes(): api/openapi.json's ProblemType and ErrorCode enums are these lists
// (tests/server/openapi_contract_test.cpp fails when they drift).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "heave/result.hpp"

namespace heave::api {

// The kinds of problem document, urn:heave:problem:<slug>.
enum class ProblemType {
  BadRequest,            // 400: not valid HTTP, an unreadable body
  MalformedJson,         // 400: the body is not JSON, or nests too deep
  UnreadableInput,       // the CLI could not read its input
  NotFound,              // 404
  MethodNotAllowed,      // 405
  RequestTimeout,        // 408: a request not read within --request-timeout
  PayloadTooLarge,       // 413
  UriTooLong,            // 414
  UnsupportedMediaType,  // 415: not application/json (UTF-8), or compressed
  RangeNotSatisfiable,   // 416: a static file's Range
  InvalidRequest,        // 422: valid JSON with invalid values
  InvalidMission,        // 422: a mission file heave cannot read (heave import, docs/missions.md)
  RequestHeaderFieldsTooLarge,  // 431
  InternalError,         // 500
  NotImplemented,        // 501: a transfer coding the server does not know
  ServiceUnavailable,    // 503: no connection or worker free
  HttpVersionNotSupported,  // 505
  HttpError,             // another status
};
inline constexpr ProblemType kLastProblemType = ProblemType::HttpError;
std::string_view slug(ProblemType type);          // "invalid-request"
std::string type_uri(ProblemType type);           // "urn:heave:problem:invalid-request"
std::vector<std::string> problem_types();         // every type_uri, in enum order

// The codes of the request readers themselves; the core's ReturnCode names are the other field codes.
enum class InputCode {
  Required,            // a required field is absent
  Type,                // a value of the wrong JSON type
  Range,               // a value outside its range
  UnknownField,        // a field the API does not have
  Choice,              // a string outside its choices
  Size,                // an array over its limit or empty, a body over the limit
  NotApplicable,       // a field that does not apply to this request
  TooExpensive,        // Monte-Carlo band samples over their bound, a stream over HTTP longer than its bound
  SimulationDiverged,  // the simulated state left the valid ranges
  // The mission files (heave import and export, docs/missions.md).
  NotText,             // a control byte: the file is not text
  UnknownFormat,       // neither MOOS-IvP .bhv, QGroundControl .plan nor QGC WPL 110
  Syntax,              // a line or block the format does not allow
  Macro,               // an nsplug macro left in a .bhv file
  TooManyLines,        // more lines than a mission file may have
  TooManyItems,        // more items or blocks than a mission file may have
  TooManyLegs,         // more legs than a schedule may have
  NoDepthChange,       // nothing in the file changes depth
  Skipped,             // an item heave does not fly, listed beside no_depth_change
  AboveSurface,        // a depth above the surface, which the export format cannot write
  TooManySetpoints,    // an export's or a stream's rate that gives more set-points than the limit
  // The Monte-Carlo shards (heave montecarlo-merge, docs/simulation.md).
  InvalidPartial,      // not the partials of one campaign, or a partial that is not one heave wrote
};
inline constexpr InputCode kLastInputCode = InputCode::InvalidPartial;
std::string_view name(InputCode code);  // "not_applicable"

// The machine-readable code of a field error: one of the readers' or a core ReturnCode (not Ok). It
// is made from those enums only, never from a string, so that error_codes() is every code there is.
class ErrorCode {
 public:
  ErrorCode(InputCode code) : name_(api::name(code)) {}    // NOLINT(google-explicit-constructor)
  ErrorCode(ReturnCode code) : name_(heave::name(code)) {}  // NOLINT(google-explicit-constructor)
  std::string_view name() const { return name_; }
  friend bool operator==(const ErrorCode& a, const ErrorCode& b) { return a.name_ == b.name_; }

 private:
  std::string_view name_;  // a literal of api::name or heave::name
};
// Every field code: the InputCode names, then every ReturnCode name but ok, in enum order; a ReturnCode
// the API answers under an InputCode of the same name (simulation_diverged) is listed once, as the InputCode.
std::vector<std::string_view> error_codes();

struct FieldError {
  std::string field;    // JSON pointer into the request (RFC 6901), "" for the whole document
  std::string message;  // says the reason, with the limit and unit where there is one
  ErrorCode code;
  // With code envelope_violated: the leg of a schedule, the depth the trajectory would reach and the
  // envelope's limit it passes [m]; written as "leg", "depth_m" and "limit_m" when present.
  std::optional<std::size_t> leg{};
  std::optional<double> depth_m{};
  std::optional<double> limit_m{};
};

struct Problem {
  int status = 422;
  std::string type;   // type_uri(ProblemType)
  std::string title;
  std::string detail;
  std::vector<FieldError> errors;

  std::string to_json() const;

  static Problem malformed_json(std::string detail);
  static Problem invalid(std::vector<FieldError> errors);
  static Problem of(int status, ProblemType type, std::string title, std::string detail);
};

}  // namespace heave::api
