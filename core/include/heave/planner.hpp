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
#include "heave/detail/direction.hpp"
#include "heave/limits.hpp"
#include "heave/model.hpp"
#include "heave/plan.hpp"
#include "heave/result.hpp"
#include "heave/state.hpp"

namespace heave {

struct Constraints {
  ThrustLimits thrust;            // designed bounds u1 < N < u2 [N]
  double max_speed = kInfinity;   // |z'| limit [m/s]; kInfinity for none
};

struct PlanResult : Status {
  Plan plan;
};

// What a vehicle can do in one direction of travel under its designed thrust.
struct DirectionCapability {
  double net_force = 0;         // accelerating net force [N]: u2 - N going down, N - u1 going up
  double braking_force = 0;     // net force available to stop [N]: N - u1 going down, u2 - N going up
  double terminal_speed = 0;    // sqrt(net_force/b) [m/s]: the speed full thrust tends to
  double cruise_speed = 0;      // the speed limit when it can bind, else kInfinity [m/s]
  double cruise_thrust = 0;     // thrust holding the cruise speed [N] (N when no cruise)
  double cruise_threshold = 0;  // smallest rest-to-rest depth change that reaches the limit [m]
                                // (kInfinity when the limit cannot bind)
};

struct Feasibility {
  double hover_thrust = 0;  // u = N [N]
  double length_scale = 0;  // a/b [m]
  DirectionCapability descent;
  DirectionCapability ascent;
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

  // The plan with the lowest speed limit that still arrives by `deadline` [s] (>= the minimum time):
  // a slower cruise needs less thrust. The plan's speed_limit() is the limit found.
  PlanResult plan_arrive_by(const State& start, double target_depth, double deadline) const;

  Feasibility feasibility() const;

 private:
  PlanResult plan_with_limit(const State& start, double target_depth, double max_speed) const;
  ReturnCode check_request(const State& start, double target_depth) const;

  HeaveModel model_;
  Constraints constraints_;
  ReturnCode status_;
  detail::Direction down_, up_;  // the frames of descent and ascent, computed once (direction.hpp)
};

}  // namespace heave
