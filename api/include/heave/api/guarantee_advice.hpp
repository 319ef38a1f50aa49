#pragma once
// The guarantee advice of a sliding-mode run, as the API writes it in the report: for every condition
// that fails, what would make it hold in words with the number, and the request fields to change
// (sliding_mode.advice in /simulate and each /compare run; docs/simulation.md "Guarantee advice").
#include "heave/api/json_writer.hpp"
#include "heave/api/simulation_codec.hpp"
#include "heave/reference.hpp"

namespace heave::api {

// Writes "advice": [{condition, message, changes: [{field, value}]}] into the open sliding_mode
// object: [] when the guarantee applies.
// `kind` and `ref`: the reference the run flew (the margin advice designs it again within narrower bounds).
void write_guarantee_advice(JsonWriter& w, const SimulationRequest& req, ReferenceChoice kind, const Reference& ref,
                            const SimulationResult& result);

}  // namespace heave::api
