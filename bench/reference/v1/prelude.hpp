#pragma once
// The planner as it was at commit 22a8129 (before issue 17), frozen under namespace heave_v1 so that
// bench/bench_planner.cpp times today's planner and this one side by side in one process. It is a
// benchmark reference only: nothing in the library or its tests uses it, and it is never changed
// (fixes go to core/). The vocabulary types it shares with the library are taken from there.
#include "heave/limits.hpp"
#include "heave/model.hpp"
#include "heave/result.hpp"
#include "heave/state.hpp"

namespace heave_v1 {
using heave::Energy;
using heave::failure;
using heave::HeaveModel;
using heave::kInfinity;
using heave::kValidRange;
using heave::ReturnCode;
using heave::Sample;
using heave::State;
using heave::Status;
using heave::ThrustLimits;
using heave::validate;
}  // namespace heave_v1
