#pragma once
// Appends phases to a Plan, building each phase's closed-form arc in place. The planner computes every
// phase end state with its own stable formulas; the builder only records them, so the end of one
// phase and the start of the next agree to rounding. The arc constants come from the planner's
// precomputed Force of the phase (direction.hpp): a phase costs no square root or division here.
#include "direction.hpp"
#include "heave/plan.hpp"
#include "plan_access.hpp"

namespace heave::detail {

class PlanBuilder {
 public:
  PlanBuilder(Plan& plan, double length_scale, const State& start)
      : plan_(plan), length_(length_scale), state_(start) {}

  const State& state() const { return state_; }

  // Force f along the motion in direction `sign` for `duration` [s], starting at the current state.
  void push(PhaseKind kind, double sign, const Force& f, double duration, const State& end) {
    Phase& p = add(kind, Arc::Type::Push, sign, f, duration, end);
    p.arc.ratio = (state_.velocity < 0 ? -state_.velocity : state_.velocity) / f.speed;
    p.arc.anchor_depth = state_.depth;
    state_ = end;
  }

  // Force f against the motion in direction `sign`; anchored at the end state.
  void oppose(PhaseKind kind, double sign, const Force& f, double duration, const State& end) {
    Phase& p = add(kind, Arc::Type::Oppose, sign, f, duration, end);
    p.arc.ratio = (end.velocity < 0 ? -end.velocity : end.velocity) / f.speed;
    p.arc.anchor_depth = end.depth;
    state_ = end;
  }

  void cruise(double sign, double speed, double thrust, double duration, const State& end) {
    Phase& p = start_phase(PhaseKind::Cruise, thrust, duration, end);
    p.arc = Arc{};
    p.arc.type = Arc::Type::Cruise;
    p.arc.direction = sign;
    p.arc.speed_scale = speed;
    p.arc.duration = duration;
    p.arc.anchor_depth = state_.depth;
    state_ = end;
  }

 private:
  Phase& start_phase(PhaseKind kind, double thrust, double duration, const State& end) {
    Phase& p = PlanAccess::append(plan_, thrust, time_);
    p.kind = kind;
    p.end_time = time_ + duration;
    p.start = state_;
    p.end = end;
    time_ = p.end_time;
    return p;
  }

  Phase& add(PhaseKind kind, Arc::Type type, double sign, const Force& f, double duration, const State& end) {
    Phase& p = start_phase(kind, f.thrust, duration, end);
    p.arc.type = type;
    p.arc.direction = sign;
    p.arc.speed_scale = f.speed;
    p.arc.rate = f.rate;
    p.arc.length = length_;
    p.arc.accel_scale = f.accel;
    p.arc.duration = duration;
    return p;
  }

  Plan& plan_;
  double length_;
  State state_;
  double time_ = 0;
};

}  // namespace heave::detail
