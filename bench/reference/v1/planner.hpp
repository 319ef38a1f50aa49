#pragma once
// The closed-form time-optimal planner: from any state (depth, velocity) to rest at a target depth
// with the thrust at its designed bounds (heave-model.md sections 2-5).
//
// Pontryagin's principle gives a bang-bang thrust with at most one switch and no singular arc; a
// speed limit adds a boundary arc (cruise). The cases, in the frame of the final approach:
//   - moving towards the target with room to stop: accelerate, (cruise,) brake;
//   - moving away from it: stop with the thrust towards the target, then rest to rest back;
//   - overshoot unavoidable: brake through the target to rest, then rest to rest back;
//   - faster than the speed limit: brake to the limit first.
// The thrust keeps its value through a stop-and-reverse, so it still switches once (twice with a
// cruise).
#include "prelude.hpp"
#include "heave/limits.hpp"
#include "heave/model.hpp"
#include "plan.hpp"
#include "heave/result.hpp"
#include "heave/state.hpp"

namespace heave_v1 {

struct Constraints {
  ThrustLimits thrust;            // designed bounds u1 < N < u2 [N]
  double max_speed = kInfinity;   // |z'| limit [m/s]; kInfinity for none
};

struct PlanResult : Status {
  Plan plan;
};

class TimeOptimalPlanner {
 public:
  TimeOptimalPlanner(const HeaveModel& model, const Constraints& constraints);

  // Ok, or why this vehicle and these constraints cannot be planned for.
  ReturnCode status() const { return status_; }
  const HeaveModel& model() const { return model_; }
  const Constraints& constraints() const { return constraints_; }

  // The minimum-time plan from `start` to rest at `target_depth` [m].
  PlanResult plan(const State& start, double target_depth) const;


 private:
  PlanResult plan_with_limit(const State& start, double target_depth, double max_speed) const;
  ReturnCode check_request(const State& start, double target_depth) const;

  HeaveModel model_;
  Constraints constraints_;
  ReturnCode status_;
};

}  // namespace heave_v1
