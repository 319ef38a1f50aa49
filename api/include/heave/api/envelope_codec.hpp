#pragma once
// JSON mapping of the safety envelope ("envelope": min_depth_m, max_depth_m, seabed_depth_m,
// min_altitude_m): reading it with field-level validation, refusing a plan or schedule that leaves it
// (code envelope_violated, with the leg, the depth reached and the limit), and the reports of plans,
// simulations and Monte-Carlo runs against it.
#include <optional>
#include <string>

#include "heave/api/json_writer.hpp"
#include "heave/api/reader.hpp"
#include "heave/envelope.hpp"
#include "heave/envelope_statistics.hpp"
#include "heave/metrics.hpp"
#include "heave/schedule.hpp"

namespace heave::api {

// "envelope" (optional). `monte_carlo`: whether max_breach_probability applies (else not_applicable).
struct EnvelopeRequest {
  Envelope envelope;
  std::optional<double> max_breach_probability;  // Monte-Carlo: the risk the planner accepts
};
std::optional<EnvelopeRequest> read_envelope(ObjectReader& root, bool monte_carlo);

// The refusal of a trajectory that starts outside the envelope or leaves it; std::nullopt when it stays
// inside. `target_field` is the pointer of the target the plan was asked for ("/target_depth_m").
std::optional<FieldError> envelope_error(const Envelope& envelope, const Plan& plan, const std::string& target_field);
std::optional<FieldError> envelope_error(const Envelope& envelope, const Schedule& schedule);
// "envelope": the run's report (write_simulated_envelope), when the request has an envelope.
void write_run_envelope(JsonWriter& w, const std::optional<EnvelopeRequest>& e, const Metrics& m);
// A rest-to-rest move that runs monotonically from start to target (the simulation baselines).
std::optional<FieldError> envelope_error(const Envelope& envelope, double start_depth, double target_depth);

// "envelope" with the bounds that are set, as a /simulate request gives it: for echoes and replays.
void write_envelope_fields(JsonWriter& w, const EnvelopeRequest& e);
// {bounds..., deepest_allowed_m, shallowest_m, deepest_m}: a plan's or schedule's extremes.
void write_planned_envelope(JsonWriter& w, const EnvelopeRequest& e, const DepthExtremes& extremes);
// {bounds..., deepest_allowed_m, shallowest_m, deepest_m, breached, [breach]}: one simulated run.
void write_simulated_envelope(JsonWriter& w, const EnvelopeRequest& e, const DepthExtremes& extremes);
// {bounds..., runs, breached_runs, breach_probability{...}, [below_max], deepest_m{...}, shallowest_m{...}}
void write_monte_carlo_envelope(JsonWriter& w, const EnvelopeRequest& e, const EnvelopeStatistics& s);

}  // namespace heave::api
