#include "heave/schedule.hpp"

#include <algorithm>
#include <cmath>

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
    const auto fail = [&](ReturnCode code) {
      result.code = code;
      result.failed_leg = i;
      return result;
    };
    if (!std::isfinite(leg.dwell)) return fail(ReturnCode::NonFiniteInput);
    if (!(leg.dwell >= 0 && leg.dwell <= kValidRange.duration)) return fail(ReturnCode::DwellOutOfRange);
    PlanResult planned = planner.plan(state, leg.target_depth);
    if (!planned.ok()) return fail(planned.code);
    ScheduledLeg scheduled{std::move(planned.plan), time, leg.dwell};
    time = scheduled.end_time();
    if (!(time <= kValidRange.duration)) {
      result.failed_in_dwell = scheduled.arrival_time() <= kValidRange.duration;
      result.failed_at = result.failed_in_dwell ? time : scheduled.arrival_time();
      return fail(ReturnCode::DurationTooLong);
    }
    state = State{leg.target_depth, 0.0};
    result.schedule.append(std::move(scheduled));
  }
  return result;
}

}  // namespace heave
