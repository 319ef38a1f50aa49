#pragma once
// The assembly of plans and schedules, private to the core: a Plan or a Schedule a user holds was
// made by the planner (or plan_schedule) and is consistent by construction, so their builders are
// not part of the public headers.
#include <utility>

#include "heave/plan.hpp"
#include "heave/schedule.hpp"

namespace heave::detail {

struct PlanAccess {
  static Plan make(const HeaveModel& model, const State& start, double target, double speed_limit) {
    return Plan(model, start, target, speed_limit);
  }
  static void append(Plan& plan, const Phase& phase) { plan.append(phase); }
  static void finish(Plan& plan, PlanKind kind) { plan.finish(kind); }
};

struct ScheduleAccess {
  static void append(Schedule& schedule, ScheduledLeg leg) { schedule.append(std::move(leg)); }
};

}  // namespace heave::detail
