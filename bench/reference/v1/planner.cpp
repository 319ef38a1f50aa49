// Dispatch over the cases of the time-optimal plan (heave-model.md section 5, "re-planning from a
// moving state"); the final approach itself is in approach.cpp.
#include "planner.hpp"

#include <cmath>
#include <limits>

#include "approach.hpp"
#include "direction.hpp"
#include "arc.hpp"
#include "plan_access.hpp"
#include "plan_builder.hpp"

namespace heave_v1 {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ReturnCode validate_speed_limit(double v) {
  if (std::isnan(v)) return ReturnCode::NonFiniteInput;
  if (v == kInfinity) return ReturnCode::Ok;
  if (!(v > 0 && v <= kValidRange.velocity)) return ReturnCode::SpeedLimitOutOfRange;
  return ReturnCode::Ok;
}

// Braking to rest from speed w (motion in direction `sign`) under net force g against it; returns
// the distance travelled. Callers carry distances in the frame of travel rather than re-deriving
// them from depths: at 11 km a depth coordinate is rounded to about 2e-12 m, which would cost a
// micrometre move six digits.
double stop(detail::PlanBuilder& b, const HeaveModel& m, double sign, double g, double thrust, double w) {
  const double r = w / detail::terminal_speed(m, g);
  const double y = detail::stopping_distance(m, g, w);
  b.oppose(PhaseKind::Stop, sign, g, thrust, std::atan(r) / detail::rate(m, g),
           State{b.state().depth + sign * y, 0.0});
  return y;
}

}  // namespace

TimeOptimalPlanner::TimeOptimalPlanner(const HeaveModel& model, const Constraints& constraints)
    : model_(model), constraints_(constraints) {
  status_ = validate(model, constraints.thrust);
  if (status_ == ReturnCode::Ok) status_ = validate_speed_limit(constraints.max_speed);
}

ReturnCode TimeOptimalPlanner::check_request(const State& start, double target_depth) const {
  if (status_ != ReturnCode::Ok) return status_;
  if (!std::isfinite(start.depth) || !std::isfinite(start.velocity) || !std::isfinite(target_depth)) {
    return ReturnCode::NonFiniteInput;
  }
  if (std::abs(start.depth) > kValidRange.depth || std::abs(target_depth) > kValidRange.depth) {
    return ReturnCode::DepthOutOfRange;
  }
  if (std::abs(start.velocity) > kValidRange.velocity) return ReturnCode::VelocityOutOfRange;
  return ReturnCode::Ok;
}

PlanResult TimeOptimalPlanner::plan(const State& start, double target_depth) const {
  if (const ReturnCode c = check_request(start, target_depth); c != ReturnCode::Ok) return failure<PlanResult>(c);
  return plan_with_limit(start, target_depth, constraints_.max_speed);
}

PlanResult TimeOptimalPlanner::plan_with_limit(const State& start, double target, double max_speed) const {
  PlanResult result;
  result.plan = detail::PlanAccess::make(model_, start, target, max_speed);
  Plan& plan = result.plan;
  const double z0 = start.depth, v0 = start.velocity;
  if (z0 == target && v0 == 0.0) {
    detail::PlanAccess::finish(plan, PlanKind::AtTarget);
    return result;
  }
  const ThrustLimits& thrust = constraints_.thrust;
  const double sign = target > z0 ? 1.0 : target < z0 ? -1.0 : (v0 > 0 ? 1.0 : -1.0);
  const detail::Direction d = detail::direction(model_, thrust, sign);
  const double distance = std::abs(target - z0);
  const double w0 = sign * v0;
  detail::PlanBuilder builder(model_, plan, start);
  PlanKind kind;
  if (w0 < 0) {
    // Moving away: the thrust towards the target stops the vehicle, then carries on as the
    // accelerating thrust of the way back (no switch at the reversal).
    const double away = stop(builder, model_, -sign, d.push, d.u_push, -w0);
    kind = detail::approach(builder, model_, d, distance + away, 0.0, target, max_speed);
  } else {
    const double braking = detail::stopping_distance(model_, d.brake, w0);
    // A state on the braking curve is one to rounding of its depth coordinate; treating such a
    // state as an overshoot would add a spurious reversal of a few ulps.
    const double tolerance = 4.0 * kEps * (std::abs(z0) + std::abs(target) + braking);
    if (braking > distance + tolerance) {
      const double beyond = stop(builder, model_, sign, d.brake, d.u_brake, w0) - distance;
      const detail::Direction back = detail::direction(model_, thrust, -sign);
      kind = detail::approach(builder, model_, back, beyond, 0.0, target, max_speed);
    } else {
      kind = detail::approach(builder, model_, d, distance, w0, target, max_speed);
    }
  }
  detail::PlanAccess::finish(plan, kind);
  if (!(plan.duration() <= kValidRange.duration)) result.code = ReturnCode::DurationTooLong;
  return result;
}

}  // namespace heave_v1
