#pragma once
// The energy objective (heave-model.md section 12): among the accelerate / cruise / brake plans of the
// time-optimal planner with a speed limit v, the one of least energy under a power model, optionally
// arriving by a deadline. The designed thrust accelerates and brakes; only the cruise speed is free:
//
//     E(v) = sum over the phases of the plan limited to v of (hotel + P_thr(u)) * duration / 3600
//
// With a hotel load a slower cruise is not always cheaper: the cruise term (hotel + P_thr(N + b v^2)) D/v
// has an interior minimum. E is searched over v in [v_lo, v_hi]: v_hi the time-optimal plan's peak speed
// (above it the limit does not bind) or the request's limit, v_lo the lowest limit that still arrives by
// the deadline (plan_arrive_by) or, without one, the lowest whose plan lasts at most kValidRange.duration.
// A scan of kEnergyScanPoints speeds spaced evenly in log v, then golden-section search in the bracket
// around every local minimum of the scan to 1e-12 relative in v; the time-optimal plan itself is a
// candidate too. Not in the planner's hot path: about 700 plans, a few hundred microseconds.
#include <optional>

#include "heave/planner.hpp"
#include "heave/power.hpp"

namespace heave {

inline constexpr int kEnergyScanPoints = 512;

struct LeastEnergyResult {
  ReturnCode code = ReturnCode::Ok;
  Plan plan;                   // the least-energy plan; speed_limit() is the cruise speed chosen
  double energy_wh = 0;        // its energy [Wh]
  Plan time_optimal;           // the fastest plan under the request's own limit
  double time_optimal_energy_wh = 0;
  bool ok() const { return code == ReturnCode::Ok; }
};

// `deadline` [s]: arrive by then (DeadlineTooShort when shorter than the minimum time, as
// plan_arrive_by). The power model must be valid for the planner's designed thrust.
LeastEnergyResult plan_least_energy(const TimeOptimalPlanner& planner, const PowerModel& power, const State& start,
                                    double target_depth, std::optional<double> deadline = std::nullopt);

}  // namespace heave
