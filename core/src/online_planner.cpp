#include "heave/online_planner.hpp"

#include <cmath>
#include <new>
#include <type_traits>

#include "heave/simulation_limits.hpp"

namespace heave {
namespace {

static_assert(std::is_trivially_destructible_v<PlanResult>, "update() makes a PlanResult over the spare one");

// The period is the controller's: 1/T must be a controller rate the simulator accepts, (0, 1e5] Hz.
bool valid_period(double period) {
  return std::isfinite(period) && period * kSimulationLimits.max_controller_rate >= 1.0 &&
         period <= kValidRange.duration;
}

}  // namespace

OnlinePlanner::OnlinePlanner(const HeaveModel& model, const Constraints& constraints, const Config& config) noexcept
    : planner_(model, constraints), config_(config) {
  status_ = planner_.status();
  if (status_ == ReturnCode::Ok && !valid_period(config.period)) status_ = ReturnCode::ControllerRateOutOfRange;
}

ReturnCode OnlinePlanner::set_constraints(const Constraints& constraints) noexcept {
  const TimeOptimalPlanner candidate(planner_.model(), constraints);
  if (candidate.status() != ReturnCode::Ok) return candidate.status();
  planner_ = candidate;
  constraints_changed_ = true;
  return ReturnCode::Ok;
}

void OnlinePlanner::reset() noexcept {
  has_plan_ = false;
  plan_start_ = 0;
  tick_ = 0;
}

OnlinePlanner::Output OnlinePlanner::update(const State& measured, double target_depth) noexcept {
  Output out;
  const double now = time(tick_), next = time(tick_ + 1);
  ++tick_;
  if (status_ != ReturnCode::Ok) {
    out.code = status_;
  } else if (!has_plan_ || constraints_changed_ || target_depth != plans_[active_].plan.target_depth()) {
    State from = measured;
    if (has_plan_ && config_.replan_from == ReplanFrom::SetPoint) {
      const Sample s = plans_[active_].plan.at(now - plan_start_);
      from = {s.depth, s.velocity};
    }
    // (A PlanResult is trivially destructible: a new one is made in the spare's storage, initialised
    // from the planner's prvalue, which guaranteed copy elision makes there.)
    PlanResult& planned =
        *::new (static_cast<void*>(&plans_[1 - active_])) PlanResult(planner_.plan(from, target_depth));
    if (planned.ok()) {
      active_ = 1 - active_;
      plan_start_ = now;
      has_plan_ = true;
      constraints_changed_ = false;
      out.replanned = true;
    } else {
      out.code = planned.code;
    }
  }
  if (!has_plan_) {
    // Nothing to follow yet: hold the given depth (0 m when even that is unusable) at rest.
    const double hold = std::isfinite(measured.depth) ? measured.depth : 0.0;
    out.setpoint = {next, hold, 0.0, 0.0, planner_.model().net_buoyancy};
    out.current = out.setpoint;
    out.current.time = now;
    return out;
  }
  const Plan& plan = plans_[active_].plan;
  out.current = plan.at(now - plan_start_);
  out.current.time = now;
  const double t = next - plan_start_;
  out.setpoint = plan.at(t);
  out.setpoint.time = next;
  out.time_to_go = t < plan.duration() ? plan.duration() - t : 0.0;
  return out;
}

}  // namespace heave
