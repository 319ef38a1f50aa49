#pragma once
// Sharded Monte-Carlo campaigns (docs/simulation.md 8.3): the partial document a shard answers
// ("monte_carlo": {"shard": {"index": I, "count": K}}), and the merge of the K partials into the answer
// the campaign gives unsharded, identical except for "threads" (the parts' sum). A partial keeps every
// run's metrics and band samples, so the merged percentiles are exact.
#include <span>
#include <string>

#include "heave/api/handlers.hpp"
#include "heave/api/monte_carlo_codec.hpp"

namespace heave::api {

// The partial answer of shard req.config.shard: {"partial": {...}, "request": the request without its
// shard, "runs": {...}, "bands": {...}}. `request` is the body as read.
std::string monte_carlo_partial(const MonteCarloRequest& req, const Json& request, const MonteCarloResult& r);

// heave montecarlo-merge: the partial documents of one campaign, each once, in any order. 200 with the
// campaign's answer, or 422 naming the part and the reason.
Response merge_montecarlo(std::span<const std::string> parts);

}  // namespace heave::api
