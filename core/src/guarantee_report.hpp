#pragma once
// The sliding-mode guarantee report (heave/metrics.hpp SlidingModeReport) from what a run's loop saw.
#include <cstdint>

#include "heave/controllers.hpp"
#include "heave/reference.hpp"
#include "heave/simulation.hpp"

namespace heave {

// What the loop of a run saw that the report needs.
struct LoopFacts {
  double first_sliding = 0;  // s at the first tick [m/s]
  double first_error = 0;    // z - z_d at the first tick [m]
  double gain_max = 0;       // the largest K used [N]
  bool any_saturated = false;
  std::int64_t ticks_per_sample = 1;
};

// Fills out.sliding_mode for a run of `smc` whose metrics and disturbance bound are already in `out`.
void report_guarantee(const Reference& reference, const SimulationConfig& config, const SlidingModeController& smc,
                      const LoopFacts& loop, SimulationResult& out);

// The pieces of the report's inequalities that the guarantee advice (guarantee_advice.cpp) solves for
// a setting: one definition each, so that the advice cannot drift from what the report checks.

// The report's tolerance: `value` is within `bound` up to 1e-9 relative (and 1e-12 absolute).
inline bool within(double value, double bound) { return value <= bound * (1.0 + 1e-9) + 1e-12; }

// The largest jump of the nominal feedforward a_h z_d'' at the reference's events in (0, horizon) [N]:
// a thrust switch between two ticks is applied one period late.
double feedforward_jump(const Reference& reference, const HeaveModel& nominal, double horizon);

// K at e = 0 over the reference from the bounds of `smc` (the report's gain_required) [N].
double gain_required(const Reference& reference, const SlidingModeController& smc);

}  // namespace heave
