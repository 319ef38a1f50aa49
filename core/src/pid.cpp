// The PID depth regulator baseline; the law and its tuning are in heave/controllers.hpp.
#include <algorithm>
#include <cmath>

#include "heave/controllers.hpp"

namespace heave {

PidController::PidController(const Config& config, const HeaveModel& nominal, double output_min, double output_max)
    : config_(config), nominal_(nominal), min_(output_min), max_(output_max) {
  if (config.tracking_gain > 0) {
    tracking_gain_ = config.tracking_gain;
  } else if (config.kd > 0 && config.ki > 0) {
    tracking_gain_ = std::sqrt(config.ki / config.kd);  // 1/Tt with Tt = sqrt(Ti Td) (Astrom & Hagglund)
  } else if (config.kp > 0) {
    tracking_gain_ = config.ki / config.kp;
  }
}

ControlOutput PidController::update(const ControlInput& in) {
  const ReferencePoint& r = in.reference;
  const double error = r.depth - in.depth;  // positive: the vehicle must go down (u positive)
  if (started_) {
    // The integral over the last hold, from the error and output of the previous tick.
    double rate = config_.ki * last_error_;
    switch (config_.anti_windup) {
      case AntiWindup::None: break;
      case AntiWindup::Clamping:
        if ((last_raw_ > max_ && last_error_ > 0) || (last_raw_ < min_ && last_error_ < 0)) rate = 0;
        break;
      case AntiWindup::BackCalculation: rate += tracking_gain_ * (last_output_ - last_raw_); break;
    }
    integral_ += rate * in.dt;
  }
  double u = config_.kp * error + integral_ + config_.kd * (r.velocity - in.velocity);
  if (config_.hover_feedforward) u += nominal_.net_buoyancy;
  if (config_.trajectory_feedforward) {
    u += nominal_.inertia * r.acceleration + nominal_.drag * r.velocity * std::abs(r.velocity);
  }
  last_error_ = error;
  last_raw_ = u;
  last_output_ = std::clamp(u, min_, max_);
  started_ = true;
  return {u, 0.0, 0.0};
}

std::string_view name(PidController::AntiWindup a) {
  switch (a) {
    case PidController::AntiWindup::None: return "none";
    case PidController::AntiWindup::Clamping: return "clamping";
    case PidController::AntiWindup::BackCalculation: return "back_calculation";
  }
  return "unknown";
}

}  // namespace heave
