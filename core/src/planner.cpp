// Dispatch over the cases of the time-optimal plan (heave-model.md section 5, "re-planning from a
// moving state"); the final approach itself is in approach.cpp.
#include "heave/planner.hpp"

#include <cmath>
#include <limits>

#include "approach.hpp"
#include "direction.hpp"
#include "elementary.hpp"
#include "plan_access.hpp"
#include "plan_builder.hpp"

namespace heave {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ReturnCode validate_speed_limit(double v) {
  if (std::isnan(v)) return ReturnCode::NonFiniteInput;
  if (v == kInfinity) return ReturnCode::Ok;
  if (!(v > 0 && v <= kValidRange.velocity)) return ReturnCode::SpeedLimitOutOfRange;
  return ReturnCode::Ok;
}

// Braking to rest from speed w (motion in direction `sign`) under force f against it, over the
// distance y = (a/2b) log1p((w/V)^2) the caller has computed. Callers carry distances in the frame of
// travel rather than re-deriving them from depths: at 11 km a depth coordinate is rounded to about
// 2e-12 m, which would cost a micrometre move six digits.
void stop(detail::PlanBuilder& b, double sign, const detail::Force& f, double w, double y) {
  b.oppose(PhaseKind::Stop, sign, f, std::atan(w / f.speed) / f.rate, State{b.state().depth + sign * y, 0.0});
}

// (a/2b) log1p((w/V)^2): the distance to stop from speed w under force f.
double stopping_distance(double length_scale, const detail::Force& f, double w) {
  const double r = w / f.speed;
  return length_scale * 0.5 * detail::log1p_fast(r * r);
}

}  // namespace

TimeOptimalPlanner::TimeOptimalPlanner(const HeaveModel& model, const Constraints& constraints)
    : model_(model), constraints_(constraints) {
  status_ = validate(model, constraints.thrust);
  if (status_ == ReturnCode::Ok) status_ = validate_speed_limit(constraints.max_speed);
  if (status_ != ReturnCode::Ok) return;
  // Everything about the vehicle and the limits that plan() needs, once: per plan only the request's
  // own transcendental functions remain (heave-model.md section 4.1).
  down_ = detail::direction(model, constraints.thrust, +1.0, constraints.max_speed);
  up_ = detail::direction(model, constraints.thrust, -1.0, constraints.max_speed);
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
  Plan& plan = result.plan;
  detail::PlanAccess::reset(plan, model_, start, target, max_speed);
  const double z0 = start.depth, v0 = start.velocity;
  if (z0 == target && v0 == 0.0) {
    detail::PlanAccess::finish(plan, PlanKind::AtTarget);
    return result;
  }
  const double sign = target > z0 ? 1.0 : target < z0 ? -1.0 : (v0 > 0 ? 1.0 : -1.0);
  const detail::Direction& d = sign > 0 ? down_ : up_;
  const detail::Direction& back = sign > 0 ? up_ : down_;
  // The arrive-by search plans under other limits than the planner's own: their cruise is computed here.
  const bool own_limit = max_speed == constraints_.max_speed;
  const auto cruise = [&](const detail::Direction& dir) {
    return own_limit ? dir.cruise : detail::cruise(model_, dir, max_speed);
  };
  const double len = model_.length_scale();
  const double distance = std::abs(target - z0);
  const double w0 = sign * v0;
  detail::PlanBuilder builder(plan, len, start);
  PlanKind kind;
  if (w0 < 0) {
    // Moving away: the thrust towards the target stops the vehicle, then carries on as the
    // accelerating thrust of the way back (no switch at the reversal).
    const double away = stopping_distance(len, d.push, -w0);
    stop(builder, -sign, d.push, -w0, away);
    kind = detail::approach(builder, model_, d, cruise(d), max_speed, distance + away, 0.0, target);
  } else {
    const double braking = w0 > 0 ? stopping_distance(len, d.brake, w0) : 0.0;
    // A state on the braking curve is one to rounding of its depth coordinate; treating such a
    // state as an overshoot would add a spurious reversal of a few ulps.
    const double tolerance = 4.0 * kEps * (std::abs(z0) + std::abs(target) + braking);
    if (braking > distance + tolerance) {
      stop(builder, sign, d.brake, w0, braking);
      kind = detail::approach(builder, model_, back, cruise(back), max_speed, braking - distance, 0.0, target);
    } else {
      kind = detail::approach(builder, model_, d, cruise(d), max_speed, distance, w0, target);
    }
  }
  detail::PlanAccess::finish(plan, kind);
  if (!(plan.duration() <= kValidRange.duration)) result.code = ReturnCode::DurationTooLong;
  return result;
}

}  // namespace heave
