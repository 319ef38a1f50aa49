// Arrive-by: the lowest speed limit whose time-optimal plan still arrives by the deadline. The
// duration of the speed-limited plan falls continuously and monotonically as the limit rises, up to
// the peak speed of the unconstrained plan, so the limit is a bracketed root (Brent's method).
#include <cmath>

#include "heave/planner.hpp"
#include "root.hpp"

namespace heave {

PlanResult TimeOptimalPlanner::plan_arrive_by(const State& start, double target_depth, double deadline) const {
  PlanResult fastest = plan(start, target_depth);
  if (!fastest.ok()) return fastest;
  if (!std::isfinite(deadline)) return failure<PlanResult>(ReturnCode::NonFiniteInput);
  if (!(deadline >= 0 && deadline <= kValidRange.duration)) return failure<PlanResult>(ReturnCode::DeadlineOutOfRange);
  const double t_min = fastest.plan.duration();
  // Relative slack of 1e-12: a deadline copied from a printed minimum time must be accepted.
  if (deadline < t_min * (1.0 - 1e-12)) return failure<PlanResult>(ReturnCode::DeadlineTooShort);
  if (deadline <= t_min || fastest.plan.kind() == PlanKind::AtTarget) return fastest;

  const auto excess = [&](double v) { return plan_with_limit(start, target_depth, v).plan.duration() - deadline; };
  double hi = std::min(constraints_.max_speed, fastest.plan.peak_speed());
  double f_hi = t_min - deadline;  // <= 0
  double lo = hi, f_lo = f_hi;
  for (int i = 0; i < 1100 && f_lo <= 0; ++i) {  // halve until the plan is too slow
    hi = lo;
    f_hi = f_lo;
    lo *= 0.5;
    if (lo == 0) break;
    f_lo = excess(lo);
  }
  if (!(f_lo > 0)) {
    // No limit slows this manoeuvre down (the vehicle must brake at once): the fastest plan it is.
    return fastest;
  }
  // Of the final bracket, the end that arrives in time (excess <= 0): the other is a rounding step late.
  const detail::Bracket b = detail::brent_root(excess, lo, hi, f_lo, f_hi, 0.0);
  return plan_with_limit(start, target_depth, b.f_best <= 0 ? b.best : b.other);
}

}  // namespace heave
