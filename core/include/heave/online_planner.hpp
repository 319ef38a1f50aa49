#pragma once
// The time-optimal planner inside a control loop (heave-model.md section 9).
//
// A controller running at a fixed period T calls update() once per tick k (time t_k = k T since the
// first call) with the measured or estimated state and the current target depth, which may change at
// any tick. update() answers the set-point for the next tick, t_{k+1}: depth, velocity, acceleration
// and the feedforward thrust u_d = a z'' + b z'|z'| + N of the plan it follows, and the plan at t_k
// itself (`current`, whose thrust is the feedforward to hold over [t_k, t_{k+1})). It re-plans in closed
// form (TimeOptimalPlanner::plan) when
//   - it has no plan yet (the first call, or after reset()),
//   - the target differs from the one of the plan it follows (compared exactly: a target that is
//     recomputed every tick must be bit-identical to count as unchanged),
//   - the constraints were changed with set_constraints(),
// and otherwise keeps evaluating the plan it has, which is exact: the set-points of one plan are the
// closed form at t_{k+1} - t_plan, with no drift however long the plan runs.
//
// Where a re-plan starts (Config::replan_from):
//   - Measured (the default): from the state given to update(). The new plan is the fastest from
//     where the vehicle is; the set-point's depth and velocity jump by the tracking error at that tick.
//   - SetPoint: from the plan's own state at t_k (what the last update() promised for this tick). Depth
//     and velocity of the set-points stay continuous to rounding across re-plans; acceleration and
//     thrust jump, as a bang-bang plan requires. The measured state is then used only for the first plan.
//
// Cost. No allocation, no exception (every member is noexcept; the planner returns codes), no loop
// whose length depends on the input: a tick without a re-plan is one closed-form evaluation (at most
// kMaxPhases comparisons and one arc, two transcendental functions); a re-plan adds one plan(), a
// fixed sequence of at most about ten transcendental functions (no iteration: planner.hpp's closed
// form, heave-model.md sections 4.1 and 5.1). The
// worst case is therefore a constant; bench/bench_online_planner.cpp measures it (median and maximum
// over a million random updates, docs/performance.md).
//
// Refusals. A target or state the planner refuses (out of kValidRange, non-finite) does not stop the
// loop: update() reports the code and keeps following the plan it had (or, before any plan, holds the
// given depth at rest with u = N). A bad set_constraints() is refused and the old constraints kept.
#include <array>
#include <cstdint>

#include "heave/limits.hpp"
#include "heave/model.hpp"
#include "heave/plan.hpp"
#include "heave/planner.hpp"
#include "heave/result.hpp"
#include "heave/state.hpp"

namespace heave {

class OnlinePlanner {
 public:
  enum class ReplanFrom : unsigned char { Measured, SetPoint };

  struct Config {
    double period = 1e-3;  // T [s] between update() calls (1 kHz); in (0, kValidRange.duration]
    ReplanFrom replan_from = ReplanFrom::Measured;
  };

  struct Output : Status {
    Sample setpoint;         // the plan at t_{k+1}; setpoint.time is t_{k+1} [s] since the first update()
    Sample current;          // the plan at t_k (after any re-plan): thrust to hold until t_{k+1}
    bool replanned = false;  // this call made a new plan
    double time_to_go = 0;   // [s] from t_{k+1} until the plan arrives at rest at its target (0 once there)
  };

  // status() says whether the model, constraints and period can be planned with.
  OnlinePlanner(const HeaveModel& model, const Constraints& constraints, const Config& config) noexcept;
  OnlinePlanner(const HeaveModel& model, const Constraints& constraints) noexcept
      : OnlinePlanner(model, constraints, Config{}) {}

  ReturnCode status() const noexcept { return status_; }

  // One tick: `measured` the vehicle's state at t_k, `target_depth` [m] where it should come to rest.
  Output update(const State& measured, double target_depth) noexcept;

  // New constraints from the next update() on (which re-plans). Refused (and the old ones kept) with
  // the planner's code when they are invalid for the model.
  ReturnCode set_constraints(const Constraints& constraints) noexcept;

  // Forgets the plan and the clock: the next update() starts over at t = 0 from its measured state.
  void reset() noexcept;

  // The plan being followed (empty before the first).
  const Plan& plan() const noexcept { return plans_[active_].plan; }
  double plan_start() const noexcept { return plan_start_; }  // t [s] at which plan() starts
  std::int64_t tick() const noexcept { return tick_; }        // updates since the start (or reset)
  const Constraints& constraints() const noexcept { return planner_.constraints(); }
  const Config& config() const noexcept { return config_; }

 private:
  double time(std::int64_t tick) const noexcept { return static_cast<double>(tick) * config_.period; }

  TimeOptimalPlanner planner_;
  Config config_;
  ReturnCode status_ = ReturnCode::Ok;
  // The plan being followed and the spare a replan is planned into, in place (the planner's answer
  // initialises it: no copy of a plan on the replanning path); they trade places when it succeeds,
  // and a failed replan leaves the one being followed as it was.
  std::array<PlanResult, 2> plans_{};
  int active_ = 0;
  bool has_plan_ = false;
  bool constraints_changed_ = false;
  double plan_start_ = 0;  // [s]
  std::int64_t tick_ = 0;  // k of the next update()
};

}  // namespace heave
