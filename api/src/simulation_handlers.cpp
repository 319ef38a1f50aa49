// POST /api/v1/simulate, /compare and /montecarlo: read and check the request, run the core, write the
// answer. Checks come in the order of their cost: fields, then the reference, then the core's validation
// and the cost bounds, and only then the simulation.
#include <array>
#include <utility>

#include "heave/api/guarantee_advice.hpp"
#include "heave/api/handlers.hpp"
#include "heave/api/monte_carlo_codec.hpp"
#include "heave/api/monte_carlo_shards.hpp"
#include "heave/api/simulation_codec.hpp"

namespace heave::api {
namespace {

Response invalid(FieldError e) { return problem_response(Problem::invalid({std::move(e)})); }

// Parses and reads a body; `read_more` reads the endpoint's own fields. The problem, if any. The parsed
// document is moved to `keep` when given (a shard's partial result echoes the request).
template <class Request, class ReadMore>
std::optional<Response> read_request(std::string_view body, Endpoint endpoint, Request& req,
                                     SimulationRequest& sim, ReadMore read_more, Json* keep = nullptr) {
  Parsed parsed = parse_request(body);
  if (parsed.problem) return problem_response(*parsed.problem);
  std::vector<FieldError> errors;
  ObjectReader root(&parsed.doc, "", errors);
  read_simulation(root, endpoint, sim);
  read_more(root, req);
  root.no_other_fields();
  if (!errors.empty()) return problem_response(Problem::invalid(std::move(errors)));
  if (keep) *keep = std::move(parsed.doc);
  return std::nullopt;
}

void settings_field(JsonWriter& w, const SimulationRequest& req) {
  w.key("settings").begin_object();
  write_settings_fields(w, req.config, req.form, true);
  w.end_object();
}

}  // namespace

Response handle_simulate(std::string_view body) {
  SimulationRequest req;
  if (auto p = read_request(body, Endpoint::Simulate, req, req, [](ObjectReader&, SimulationRequest&) {})) return *p;
  auto made = make_reference(req);
  if (auto* e = std::get_if<FieldError>(&made)) return invalid(*e);
  const Reference& ref = std::get<Reference>(made);
  if (auto e = check_run(req, ref)) return invalid(*e);
  const SimulationResult r = simulate(ref, req.config);
  if (r.code == ReturnCode::SimulationDiverged) return invalid(diverged_error(req));  // found by the loop
  if (!r.ok()) return invalid(config_error(r.field, r.code, req, ref));
  JsonWriter w;
  w.begin_object();
  w.key("reference");
  write_reference(w, req.mission.reference, ref, req);
  write_run_fields(w, r, [&](JsonWriter& out) { write_guarantee_advice(out, req, req.mission.reference, ref, r); });
  write_run_envelope(w, req.mission.envelope, r.metrics);
  settings_field(w, req);
  w.end_object();
  return {200, "application/json", w.take()};
}

Response handle_compare(std::string_view body) {
  SimulationRequest req;
  if (auto p = read_request(body, Endpoint::Compare, req, req, [](ObjectReader&, SimulationRequest&) {})) return *p;
  // The three references of compare_tracking, designed once here: their cost is checked before the runs.
  std::array<std::pair<ReferenceChoice, Reference>, 3> refs;
  const ReferenceChoice kinds[] = {ReferenceChoice::TimeOptimal, ReferenceChoice::Quintic, ReferenceChoice::FilteredStep};
  for (std::size_t i = 0; i < 3; ++i) {
    req.mission.reference = kinds[i];
    auto made = make_reference(req);
    if (auto* e = std::get_if<FieldError>(&made)) return invalid(*e);
    refs[i] = {kinds[i], std::move(std::get<Reference>(made))};
  }
  req.mission.reference = ReferenceChoice::TimeOptimal;
  for (const auto& [kind, ref] : refs) {
    if (auto e = check_run(req, ref, "the " + std::string(name(kind)) + " run")) return invalid(*e);
  }
  const TrackingComparison t = track_references(refs[0].second, refs[1].second, refs[2].second, req.config);
  if (t.code == ReturnCode::SimulationDiverged) return invalid(diverged_error(req));  // found by the loop
  if (!t.ok()) return invalid(config_error(t.field, t.code, req, refs[0].second));
  const SimulationResult* runs[] = {&t.time_optimal, &t.quintic, &t.filtered_step};
  JsonWriter w;
  w.begin_object();
  w.key("durations").begin_object();
  const BaselineComparison& d = t.durations;
  w.field("time_optimal_s", d.time_optimal).field("quintic_s", d.quintic).field("filtered_step_s", d.filtered_step);
  if (d.time_optimal > 0) {  // no depth change: nothing is longer
    w.field("quintic_longer_percent", 100.0 * d.quintic_excess());
    w.field("filtered_step_longer_percent", 100.0 * d.filtered_step_excess());
  }
  w.end_object();
  w.key("runs").begin_object();
  for (std::size_t i = 0; i < 3; ++i) {
    w.key(name(refs[i].first)).begin_object();
    w.key("reference");
    write_reference(w, refs[i].first, refs[i].second, req);
    write_run_fields(w, *runs[i], [&](JsonWriter& out) { write_guarantee_advice(out, req, refs[i].first, refs[i].second, *runs[i]); });
    write_run_envelope(w, req.mission.envelope, runs[i]->metrics);
    w.end_object();
  }
  w.end_object();
  settings_field(w, req);
  w.end_object();
  return {200, "application/json", w.take()};
}

Response handle_montecarlo(std::string_view body) {
  MonteCarloRequest req;
  SimulationRequest& sim = req.simulation;
  Json doc;  // parsed once: the partial result of a shard echoes it
  if (auto p = read_request(body, Endpoint::MonteCarlo, req, sim, read_monte_carlo, &doc)) return *p;
  auto made = make_reference(sim);
  if (auto* e = std::get_if<FieldError>(&made)) return invalid(*e);
  const Reference& ref = std::get<Reference>(made);
  if (auto e = check_run(sim, ref)) return invalid(*e);
  req.config.base = sim.config;
  if (auto e = check_monte_carlo(req, ref)) return invalid(*e);
  const MonteCarloResult r = run_monte_carlo(ref, req.config);
  if (r.code == ReturnCode::SimulationDiverged) return invalid(diverged_error(sim));  // found by the loop
  if (!r.ok()) return invalid(config_error(r.field, r.code, sim, ref));
  if (req.sharded) return {200, "application/json", monte_carlo_partial(req, doc, r)};
  return {200, "application/json", monte_carlo_response(req, ref, r)};
}

}  // namespace heave::api
