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

}  // namespace heave
