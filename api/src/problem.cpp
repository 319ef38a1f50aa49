#include "heave/api/problem.hpp"

#include <algorithm>

#include "heave/api/json_writer.hpp"

namespace heave::api {

std::string_view slug(ProblemType type) {
  switch (type) {
    case ProblemType::BadRequest: return "bad-request";
    case ProblemType::MalformedJson: return "malformed-json";
    case ProblemType::UnreadableInput: return "unreadable-input";
    case ProblemType::NotFound: return "not-found";
    case ProblemType::MethodNotAllowed: return "method-not-allowed";
    case ProblemType::RequestTimeout: return "request-timeout";
    case ProblemType::PayloadTooLarge: return "payload-too-large";
    case ProblemType::UriTooLong: return "uri-too-long";
    case ProblemType::UnsupportedMediaType: return "unsupported-media-type";
    case ProblemType::RangeNotSatisfiable: return "range-not-satisfiable";
    case ProblemType::InvalidRequest: return "invalid-request";
    case ProblemType::InvalidMission: return "invalid-mission";
    case ProblemType::RequestHeaderFieldsTooLarge: return "request-header-fields-too-large";
    case ProblemType::InternalError: return "internal-error";
    case ProblemType::NotImplemented: return "not-implemented";
    case ProblemType::ServiceUnavailable: return "service-unavailable";
    case ProblemType::HttpVersionNotSupported: return "http-version-not-supported";
    case ProblemType::HttpError: return "http-error";
  }
  return "";  // not a ProblemType (the table's test relies on this)
}

std::string type_uri(ProblemType type) { return "urn:heave:problem:" + std::string(slug(type)); }

std::vector<std::string> problem_types() {
  std::vector<std::string> out;
  for (int t = 0; t <= static_cast<int>(kLastProblemType); ++t) out.push_back(type_uri(static_cast<ProblemType>(t)));
  return out;
}

std::string_view name(InputCode code) {
  switch (code) {
    case InputCode::Required: return "required";
    case InputCode::Type: return "type";
    case InputCode::Range: return "range";
    case InputCode::UnknownField: return "unknown_field";
    case InputCode::Choice: return "choice";
    case InputCode::Size: return "size";
    case InputCode::NotApplicable: return "not_applicable";
    case InputCode::TooExpensive: return "too_expensive";
    case InputCode::SimulationDiverged: return "simulation_diverged";
    case InputCode::NotText: return "not_text";
    case InputCode::UnknownFormat: return "unknown_format";
    case InputCode::Syntax: return "syntax";
    case InputCode::Macro: return "macro";
    case InputCode::TooManyLines: return "too_many_lines";
    case InputCode::TooManyItems: return "too_many_items";
    case InputCode::TooManyLegs: return "too_many_legs";
    case InputCode::NoDepthChange: return "no_depth_change";
    case InputCode::Skipped: return "skipped";
    case InputCode::AboveSurface: return "above_surface";
    case InputCode::TooManySetpoints: return "too_many_setpoints";
    case InputCode::InvalidPartial: return "invalid_partial";
  }
  return "";  // not an InputCode (the table's test relies on this)
}

std::vector<std::string_view> error_codes() {
  std::vector<std::string_view> out;
  for (int c = 0; c <= static_cast<int>(kLastInputCode); ++c) out.push_back(name(static_cast<InputCode>(c)));
  const std::size_t inputs = out.size();
  for (int c = static_cast<int>(ReturnCode::Ok) + 1; c <= static_cast<int>(kLastReturnCode); ++c) {
    // A core code the API answers under a reader's code of the same name (simulation_diverged) once.
    const std::string_view n = heave::name(static_cast<ReturnCode>(c));
    if (std::find(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(inputs), n) == out.begin() + static_cast<std::ptrdiff_t>(inputs)) out.push_back(n);
  }
  return out;
}

std::string Problem::to_json() const {
  JsonWriter w;
  w.begin_object();
  w.field("type", type).field("title", title).field("status", status).field("detail", detail);
  w.key("errors").begin_array();
  for (const FieldError& e : errors) {
    w.begin_object().field("field", e.field).field("message", e.message).field("code", e.code.name());
    if (e.leg) w.field("leg", *e.leg);
    if (e.depth_m) w.field("depth_m", *e.depth_m);
    if (e.limit_m) w.field("limit_m", *e.limit_m);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.take();
}

Problem Problem::of(int status, ProblemType type, std::string title, std::string detail) {
  return Problem{status, type_uri(type), std::move(title), std::move(detail), {}};
}

Problem Problem::malformed_json(std::string detail) {
  return of(400, ProblemType::MalformedJson, "The request body is not valid JSON", std::move(detail));
}

Problem Problem::invalid(std::vector<FieldError> errors) {
  std::string detail = errors.size() == 1 ? errors.front().field + ": " + errors.front().message
                                          : std::to_string(errors.size()) + " fields are invalid; see errors";
  Problem p = of(422, ProblemType::InvalidRequest, "The request has invalid values", std::move(detail));
  p.errors = std::move(errors);
  return p;
}

}  // namespace heave::api
