#include "heave/schedule.hpp"

#include <algorithm>
#include <cmath>

#include "plan_access.hpp"

namespace heave {

Energy ScheduledLeg::energy() const {
  Energy e = plan.energy();
  const double n = plan.model().net_buoyancy;
  e.thrust_impulse += std::abs(n) * dwell;
  e.thrust_squared += n * n * dwell;
  return e;
}

Energy Schedule::energy() const {
  Energy e;
  for (const ScheduledLeg& leg : legs_) e += leg.energy();
  return e;
}

Sample Schedule::at(double t) const {
  if (legs_.empty()) return Sample{t, 0, 0, 0, 0};
  // The last leg that has started by t.
  auto it = std::upper_bound(legs_.begin(), legs_.end(), t,
                             [](double time, const ScheduledLeg& leg) { return time < leg.start_time; });
  const ScheduledLeg& leg = it == legs_.begin() ? legs_.front() : *(it - 1);
  Sample s = leg.plan.at(t - leg.start_time);
  s.time = t;
  return s;
}

namespace {

// The plan of one leg from `state` at time `time`, or the code and field at fault.
struct LegPlan {
  PlanResult planned;
  LegField field = LegField::TargetDepth;
  double earliest_arrival = 0;  // with DeadlineTooShort [s]
};

LegPlan plan_leg(const TimeOptimalPlanner& planner, const State& state, double time, const Leg& leg) {
  LegPlan out;
  const auto fail = [&](ReturnCode code, LegField field) {
    out.planned = failure<PlanResult>(code);
    out.field = field;
    return out;
  };
  if (leg.arrive_by && !std::isfinite(*leg.arrive_by)) return fail(ReturnCode::NonFiniteInput, LegField::ArriveBy);
  if (leg.arrive_by && !(*leg.arrive_by >= 0 && *leg.arrive_by <= kValidRange.duration)) {
    return fail(ReturnCode::DeadlineOutOfRange, LegField::ArriveBy);
  }
  // The leg's own limit replaces the planner's; the thrust and the vehicle are the planner's.
  const TimeOptimalPlanner own(planner.model(), Constraints{planner.constraints().thrust,
                                                            leg.max_speed.value_or(planner.constraints().max_speed)});
  if (own.status() != ReturnCode::Ok) return fail(own.status(), LegField::MaxSpeed);
  out.planned = own.plan(state, leg.target_depth);
  if (!out.planned.ok() || !leg.arrive_by) return out;
  // The deadline as time left at the leg's start. Relative slack of 1e-12 as in plan_arrive_by, on the
  // leg's minimum time or on the clock, whichever is larger: an arrival copied from a printed schedule
  // must be accepted.
  const double t_min = out.planned.plan.duration();
  const double left = *leg.arrive_by - time;
  const double slack = 1e-12 * std::max(t_min, *leg.arrive_by);
  if (left < t_min - slack) {
    out.earliest_arrival = time + t_min;
    return fail(ReturnCode::DeadlineTooShort, LegField::ArriveBy);
  }
  if (left > t_min) out.planned = own.plan_arrive_by(state, leg.target_depth, left);
  return out;
}

}  // namespace

ScheduleResult plan_schedule(const TimeOptimalPlanner& planner, const State& start, std::span<const Leg> legs) {
  ScheduleResult result;
  if (planner.status() != ReturnCode::Ok) {
    result.code = planner.status();
    return result;
  }
  if (legs.empty()) {
    result.code = ReturnCode::ScheduleEmpty;
    return result;
  }
  if (legs.size() > static_cast<std::size_t>(kValidRange.max_legs)) {
    result.code = ReturnCode::ScheduleTooLong;
    return result;
  }
  State state = start;
  double time = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const auto fail = [&](ReturnCode code, LegField field) {
      result.code = code;
      result.failed_leg = i;
      result.failed_field = field;
      return result;
    };
    if (!std::isfinite(leg.dwell)) return fail(ReturnCode::NonFiniteInput, LegField::Dwell);
    if (!(leg.dwell >= 0 && leg.dwell <= kValidRange.duration)) return fail(ReturnCode::DwellOutOfRange, LegField::Dwell);
    LegPlan planned = plan_leg(planner, state, time, leg);
    if (!planned.planned.ok()) {
      // A move too long on its own: the time it would reach (the plan is kept with that code).
      result.failed_at = planned.planned.code == ReturnCode::DurationTooLong ? time + planned.planned.plan.duration()
                                                                            : planned.earliest_arrival;
      return fail(planned.planned.code, planned.field);
    }
    ScheduledLeg scheduled{std::move(planned.planned.plan), time, leg.dwell, leg.arrive_by};
    time = scheduled.end_time();
    if (!(time <= kValidRange.duration)) {
      const bool in_dwell = scheduled.arrival_time() <= kValidRange.duration;
      result.failed_at = in_dwell ? time : scheduled.arrival_time();
      return fail(ReturnCode::DurationTooLong, in_dwell ? LegField::Dwell : LegField::TargetDepth);
    }
    state = State{leg.target_depth, 0.0};
    detail::ScheduleAccess::append(result.schedule, std::move(scheduled));
  }
  return result;
}

}  // namespace heave
