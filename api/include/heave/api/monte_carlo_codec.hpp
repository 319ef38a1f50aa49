#pragma once
// JSON mapping of POST /api/v1/montecarlo: the "monte_carlo" object of the request, and the response
// (counts, per-metric statistics, the worst run with a request document that replays it, the bands).
#include <optional>
#include <string>
#include <string_view>

#include "heave/api/simulation_codec.hpp"
#include "heave/monte_carlo.hpp"

namespace heave::api {

struct MonteCarloRequest {
  SimulationRequest simulation;
  MonteCarloConfig config;  // base = simulation.config once read
  bool sharded = false;     // "monte_carlo.shard" given: the answer is the shard's partial result
};

// The response's name of a metric, with its unit: "max_error_m", "abs_steady_state_error_m", ...
std::string_view summary_key(Metric m);

// Reads "monte_carlo" (optional: every field has a default) into req.config, recording errors in
// root.errors(). Needs req.simulation read first (the spread's default is relative to the vehicle).
void read_monte_carlo(ObjectReader& root, MonteCarloRequest& req);

// The request's cost bounds (plant steps of all runs, band samples), then the core's validate().
std::optional<FieldError> check_monte_carlo(const MonteCarloRequest& req, const Reference& reference);

std::string monte_carlo_response(const MonteCarloRequest& req, const Reference& reference, const MonteCarloResult& r);

}  // namespace heave::api
