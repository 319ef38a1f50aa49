#pragma once
// The assembly of plans and schedules, private to the core: a Plan or a Schedule a user holds was
// made by the planner (or plan_schedule) and is consistent by construction, so their builders are
// not part of the public headers.
#include <utility>

#include "plan.hpp"

namespace heave_v1::detail {

struct PlanAccess {
  static Plan make(const HeaveModel& model, const State& start, double target, double speed_limit) {
    return Plan(model, start, target, speed_limit);
  }
  static void append(Plan& plan, const Phase& phase) { plan.append(phase); }
  static void finish(Plan& plan, PlanKind kind) { plan.finish(kind); }
};


}  // namespace heave_v1::detail
