#pragma once
// The energy objective (heave-model.md section 12): the plan of least energy under a power model,
// optionally arriving by a deadline, among the accelerate / cruise / brake plans of the time-optimal
// planner: a thrust range [lo, hi] inside the designed one (u1 <= lo < N < hi <= u2) accelerates and
// brakes, a speed limit v sets the cruise. Energy is E(lo, hi, v) = sum over the phases of the plan of
// TimeOptimalPlanner(model, {{lo, hi}, v}) of (hotel + P_thr(u)) * duration / 3600.
//
// With a hotel load a slower cruise is not always cheaper: the cruise term (hotel + P_thr(N + b v^2)) D/v
// has an interior minimum; and a gentler brake (down to coasting, u near 0, when buoyancy or drag brakes
// for free) or acceleration costs less than the designed thrust's. The search:
//   - over v for a given range: v in [v_lo, v_hi], v_hi the range's fastest plan's peak speed (or the
//     request's limit), v_lo the deadline's plan_arrive_by limit or, without one, the lowest limit whose
//     plan lasts at most kValidRange.duration; kEnergyScanPoints speeds evenly in log v, then golden
//     sections around every local minimum of the scan (one per run of equal values) to 1e-12
//     relative in v; the range's fastest plan is a candidate;
//   - over the range: the designed one (full search), then lo = N - x_lo (N - u1), hi = N + x_hi (u2 - N)
//     on an 8 x 8 grid of x in [0.01, 1] evenly in log x, then three rounds of
//     golden sections in log x along each axis from the best grid point (each with a coarser speed search
//     of 64 speeds), and the best range searched again fully; the least energy wins, the
//     time-optimal plan included;
//   - coasting (heave-model.md section 12, "Coasting"): from that plan, a bounded coordinate search over
//     plans of up to five constant thrusts (accelerate [twice], cruise, coast, brake: the optimum lowers
//     its thrust after the cruise and lets drag and buoyancy slow the vehicle before a short hard
//     brake), taken when it saves more than 1e-6 of the energy.
// Not in the planner's hot path: 5 to about 230 ms (about 40 000 plans and 20 000 coasting shapes). The answer
// is within 0.7 % of a numerical optimum on heave-model.md's table, up to 1.45 % on short random moves.
#include <optional>

#include "heave/envelope.hpp"
#include "heave/planner.hpp"
#include "heave/power.hpp"

namespace heave {

inline constexpr int kEnergyScanPoints = 512;

struct LeastEnergyResult {
  ReturnCode code = ReturnCode::Ok;
  Plan plan;             // the least-energy plan; speed_limit() is the cruise speed chosen (its phases'
                         // thrusts the accelerate, coast and brake thrusts chosen); when the time-optimal
                         // plan is refused, that plan, as PlanResult carries it
  double energy_wh = 0;  // its energy [Wh]
  Plan time_optimal;     // the fastest plan under the request's own limit
  double time_optimal_energy_wh = 0;
  bool ok() const { return code == ReturnCode::Ok; }
};

// `deadline` [s]: arrive by then (DeadlineTooShort when shorter than the minimum time, as
// plan_arrive_by). The power model must be valid for the planner's designed thrust. `envelope`: when
// given, only plans inside it are candidates (a plan leaves it when depth_extremes() breach it), so the
// answer is the least-energy plan inside, and the time-optimal plan when no other candidate is (it is
// then the plan to check: if it leaves, no plan within the designed thrust stays inside).
LeastEnergyResult plan_least_energy(const TimeOptimalPlanner& planner, const PowerModel& power, const State& start,
                                    double target_depth, std::optional<double> deadline = std::nullopt,
                                    const Envelope* envelope = nullptr);

}  // namespace heave
