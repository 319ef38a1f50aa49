#include "heave/api/problem.hpp"

#include "heave/api/json_writer.hpp"

namespace heave::api {

std::string Problem::to_json() const {
  JsonWriter w;
  w.begin_object();
  w.field("type", type).field("title", title).field("status", status).field("detail", detail);
  w.key("errors").begin_array();
  for (const FieldError& e : errors) {
    w.begin_object().field("field", e.field).field("message", e.message);
    if (!e.code.empty()) w.field("code", e.code);
    if (e.leg) w.field("leg", *e.leg);
    if (e.depth_m) w.field("depth_m", *e.depth_m);
    if (e.limit_m) w.field("limit_m", *e.limit_m);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.take();
}

Problem Problem::of(int status, std::string slug, std::string title, std::string detail) {
  return Problem{status, "urn:heave:problem:" + slug, std::move(title), std::move(detail), {}};
}

Problem Problem::malformed_json(std::string detail) {
  return of(400, "malformed-json", "The request body is not valid JSON", std::move(detail));
}

Problem Problem::invalid(std::vector<FieldError> errors) {
  std::string detail = errors.size() == 1 ? errors.front().field + ": " + errors.front().message
                                          : std::to_string(errors.size()) + " fields are invalid; see errors";
  Problem p = of(422, "invalid-request", "The request has invalid values", std::move(detail));
  p.errors = std::move(errors);
  return p;
}

}  // namespace heave::api
