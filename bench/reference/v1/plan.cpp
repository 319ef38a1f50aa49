#include "plan.hpp"

#include <algorithm>
#include <cmath>

namespace heave_v1 {

std::string_view name(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::Stop: return "stop";
    case PhaseKind::SlowDown: return "slow_down";
    case PhaseKind::Accelerate: return "accelerate";
    case PhaseKind::Cruise: return "cruise";
    case PhaseKind::Brake: return "brake";
  }
  return "unknown";
}

std::string_view name(PlanKind kind) {
  switch (kind) {
    case PlanKind::AtTarget: return "at_target";
    case PlanKind::AccelerateBrake: return "accelerate_brake";
    case PlanKind::AccelerateCruiseBrake: return "accelerate_cruise_brake";
  }
  return "unknown";
}

void Plan::append(const Phase& phase) {
  if (count_ > 0 && phases_[count_ - 1].thrust != phase.thrust) {
    switches_[switch_count_++] = phase.start_time;
  }
  phases_[count_++] = phase;
}

void Plan::finish(PlanKind kind) {
  kind_ = kind;
  duration_ = count_ == 0 ? 0.0 : phases_[count_ - 1].end_time;
}

double Plan::peak_speed() const {
  double peak = std::abs(start_.velocity);
  for (const Phase& p : phases()) peak = std::max({peak, std::abs(p.start.velocity), std::abs(p.end.velocity)});
  return peak;
}

Energy Plan::energy() const {
  Energy e;
  for (const Phase& p : phases()) {
    const double dt = p.end_time - p.start_time;
    e.thrust_impulse += std::abs(p.thrust) * dt;
    e.thrust_squared += p.thrust * p.thrust * dt;
  }
  return e;
}

Sample Plan::at(double t) const {
  Sample s;
  s.time = t;
  if (count_ == 0 || t >= duration_) {
    s.depth = count_ == 0 ? start_.depth : target_;
    s.velocity = 0.0;
    s.acceleration = 0.0;
    s.thrust = model_.net_buoyancy;
    return s;
  }
  std::size_t i = 0;
  while (i + 1 < count_ && t >= phases_[i].end_time) ++i;
  const Phase& p = phases_[i];
  p.arc.evaluate(t - p.start_time, s.depth, s.velocity, s.acceleration);
  s.thrust = p.thrust;
  return s;
}

}  // namespace heave_v1
