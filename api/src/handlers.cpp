#include "heave/api/handlers.hpp"

#include "heave/api/json_writer.hpp"
#include "heave/api/plan_codec.hpp"
#include "heave/api/problem.hpp"
#include "heave/api/simulation_codec.hpp"
#include "heave/presets.hpp"

namespace heave::api {
namespace {

// Parses the body and reads it into a request, or answers with the problem.
template <class Request, class Reader>
std::variant<Request, Problem> read(std::string_view body, Reader reader) {
  Parsed parsed = parse_request(body);
  if (parsed.problem) return *parsed.problem;
  return reader(parsed.doc);
}

}  // namespace

Response problem_response(const Problem& p) { return {p.status, "application/problem+json", p.to_json()}; }

Response handle_plan(std::string_view body) {
  auto req = read<PlanRequest>(body, read_plan_request);
  if (auto* p = std::get_if<Problem>(&req)) return problem_response(*p);
  const PlanRequest& r = std::get<PlanRequest>(req);
  std::optional<Plan> fastest;
  const auto plan = make_plan_and_fastest(r, fastest);
  if (const auto* e = std::get_if<FieldError>(&plan)) return problem_response(Problem::invalid({*e}));
  return {200, "application/json", plan_response(r, std::get<Plan>(plan), fastest)};
}

Response handle_schedule(std::string_view body) {
  auto req = read<ScheduleRequest>(body, read_schedule_request);
  if (auto* p = std::get_if<Problem>(&req)) return problem_response(*p);
  const ScheduleRequest& r = std::get<ScheduleRequest>(req);
  const auto schedule = make_schedule(r);
  if (const auto* e = std::get_if<FieldError>(&schedule)) return problem_response(Problem::invalid({*e}));
  return {200, "application/json", schedule_response(r, std::get<Schedule>(schedule))};
}

Response handle_vehicles() {
  JsonWriter w;
  w.begin_object().key("vehicles").begin_array();
  for (const VehiclePreset& p : vehicle_presets()) {
    const HeaveModel m = p.model();
    w.begin_object();
    w.field("id", p.id).field("name", p.name).field("source", p.source);
    w.key("physical").begin_object();
    w.field("mass_kg", p.physical.mass).field("added_mass_kg", p.physical.added_mass);
    w.field("drag_kg_per_m", p.physical.drag).field("weight_n", p.physical.weight).field("buoyancy_n", p.physical.buoyancy);
    w.end_object();
    w.key("vehicle");
    write_model(w, m);
    w.key("thrust").begin_object();
    w.field("actuator_min_n", p.actuator_min).field("actuator_max_n", p.actuator_max).field("margin_n", p.design_margin);
    w.end_object();
    w.end_object();
  }
  w.end_array().end_object();
  return {200, "application/json", w.take()};
}

Response handle_openapi() { return {200, "application/json", std::string(openapi_document())}; }

}  // namespace heave::api
