#pragma once
// Appends phases to a Plan, building each phase's closed-form arc. The planner computes every phase
// end state with its own stable formulas; the builder only records them, so the end of one phase and
// the start of the next agree to rounding.
#include <cmath>

#include "direction.hpp"
#include "plan.hpp"
#include "plan_access.hpp"

namespace heave_v1::detail {

class PlanBuilder {
 public:
  PlanBuilder(const HeaveModel& model, Plan& plan, const State& start)
      : model_(model), plan_(plan), state_(start) {}

  const State& state() const { return state_; }
  double time() const { return time_; }

  // Net force g > 0 along the motion in direction `sign`.
  void push(PhaseKind kind, double sign, double g, double thrust, double duration, const State& end) {
    Arc arc = base(Arc::Type::Push, sign, g, duration);
    arc.ratio = std::abs(state_.velocity) / arc.speed_scale;
    arc.anchor_depth = state_.depth;
    add(kind, thrust, arc, end);
  }

  // Net force g > 0 against the motion in direction `sign`; anchored at the end state.
  void oppose(PhaseKind kind, double sign, double g, double thrust, double duration, const State& end) {
    Arc arc = base(Arc::Type::Oppose, sign, g, duration);
    arc.ratio = std::abs(end.velocity) / arc.speed_scale;
    arc.anchor_depth = end.depth;
    add(kind, thrust, arc, end);
  }

  void cruise(double sign, double speed, double thrust, double duration, const State& end) {
    Arc arc;
    arc.type = Arc::Type::Cruise;
    arc.direction = sign;
    arc.speed_scale = speed;
    arc.duration = duration;
    arc.anchor_depth = state_.depth;
    add(PhaseKind::Cruise, thrust, arc, end);
  }

 private:
  Arc base(Arc::Type type, double sign, double g, double duration) const {
    Arc arc;
    arc.type = type;
    arc.direction = sign;
    arc.speed_scale = terminal_speed(model_, g);
    arc.rate = rate(model_, g);
    arc.length = model_.length_scale();
    arc.accel_scale = g / model_.inertia;
    arc.duration = duration;
    return arc;
  }

  void add(PhaseKind kind, double thrust, const Arc& arc, const State& end) {
    Phase p;
    p.kind = kind;
    p.start_time = time_;
    p.end_time = time_ + arc.duration;
    p.thrust = thrust;
    p.start = state_;
    p.end = end;
    p.arc = arc;
    PlanAccess::append(plan_, p);
    time_ = p.end_time;
    state_ = end;
  }

  const HeaveModel& model_;
  Plan& plan_;
  State state_;
  double time_ = 0;
};

}  // namespace heave_v1::detail
