#pragma once
// The assembly of plans and schedules, private to the core: a Plan or a Schedule a user holds was
// made by the planner (or plan_schedule) and is consistent by construction, so their builders are
// not part of the public headers.
#include <utility>

#include "heave/plan.hpp"
#include "heave/schedule.hpp"

namespace heave::detail {

struct PlanAccess {
  // Starts `plan` over in place (no temporary Plan: a Plan is about 700 bytes, and copying it was a
  // measurable part of a plan's cost).
  static void reset(Plan& plan, const HeaveModel& model, const State& start, double target, double speed_limit) {
    plan.model_ = model;
    plan.start_ = start;
    plan.target_ = target;
    plan.speed_limit_ = speed_limit;
    plan.duration_ = 0;
    plan.kind_ = PlanKind::AtTarget;
    plan.count_ = 0;
    plan.switch_count_ = 0;
  }
  // The next phase, written in place by the caller; records a switch when its thrust differs from
  // the previous phase's.
  static Phase& append(Plan& plan, double thrust, double start_time) { return plan.append(thrust, start_time); }
  static void finish(Plan& plan, PlanKind kind) { plan.finish(kind); }
};

struct ScheduleAccess {
  static void append(Schedule& schedule, const ScheduledLeg& leg) { schedule.append(leg); }
};

}  // namespace heave::detail
