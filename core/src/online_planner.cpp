#include "heave/online_planner.hpp"

#include <cmath>

#include "heave/simulation_limits.hpp"

namespace heave {
namespace {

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
  } else if (!has_plan_ || constraints_changed_ || target_depth != plan_.target_depth()) {
    State from = measured;
    if (has_plan_ && config_.replan_from == ReplanFrom::SetPoint) {
      const Sample s = plan_.at(now - plan_start_);
      from = {s.depth, s.velocity};
    }
    PlanResult planned = planner_.plan(from, target_depth);
    if (planned.ok()) {
      plan_ = planned.plan;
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
  out.current = plan_.at(now - plan_start_);
  out.current.time = now;
  const double t = next - plan_start_;
  out.setpoint = plan_.at(t);
  out.setpoint.time = next;
  out.time_to_go = t < plan_.duration() ? plan_.duration() - t : 0.0;
  return out;
}

}  // namespace heave
