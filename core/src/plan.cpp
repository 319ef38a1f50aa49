#include "heave/plan.hpp"

#include <algorithm>
#include <cmath>

#include "arc_state.hpp"
#include "heave/limits.hpp"

namespace heave {

std::string_view name(PhaseKind kind) {
  switch (kind) {
    case PhaseKind::Stop: return "stop";
    case PhaseKind::SlowDown: return "slow_down";
    case PhaseKind::Accelerate: return "accelerate";
    case PhaseKind::Cruise: return "cruise";
    case PhaseKind::Brake: return "brake";
    case PhaseKind::Coast: return "coast";
  }
  return "unknown";
}

std::string_view name(PlanKind kind) {
  switch (kind) {
    case PlanKind::AtTarget: return "at_target";
    case PlanKind::AccelerateBrake: return "accelerate_brake";
    case PlanKind::AccelerateCruiseBrake: return "accelerate_cruise_brake";
    case PlanKind::AccelerateCruiseCoastBrake: return "accelerate_cruise_coast_brake";
  }
  return "unknown";
}

Phase& Plan::append(double thrust, double start_time) {
  if (count_ > 0 && phases_.items[count_ - 1].thrust != thrust) switches_[switch_count_++] = start_time;
  Phase& p = phases_.items[count_++];
  p.thrust = thrust;
  p.start_time = start_time;
  return p;
}

void Plan::finish(PlanKind kind) {
  kind_ = kind;
  duration_ = count_ == 0 ? 0.0 : phases_.items[count_ - 1].end_time;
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

Sample Plan::hover(double t) const {
  return {t, count_ == 0 ? start_.depth : target_, 0.0, 0.0, model_.net_buoyancy};
}

Sample Plan::at(double t) const {
  if (count_ == 0 || t >= duration_) return hover(t);
  std::size_t i = 0;
  while (i + 1 < count_ && t >= phases_.items[i].end_time) ++i;
  const Phase& p = phases_.items[i];
  const detail::ArcState x = detail::evaluate(p.arc, t - p.start_time);
  return {t, x.depth, x.velocity, x.acceleration, p.thrust};
}

void Plan::sample(std::span<const double> times, std::span<Sample> out) const {
  const std::size_t n = std::min(times.size(), out.size());
  std::size_t i = 0;  // the phase of the previous sample: the walk only moves forward
  double previous = -kInfinity;
  for (std::size_t j = 0; j < n; ++j) {
    const double t = times[j];
    if (count_ == 0 || t >= duration_) {
      out[j] = hover(t);
      continue;
    }
    if (!(t >= previous)) i = 0;  // out of order (or NaN): search from the first phase, as at() does
    previous = t;
    while (i + 1 < count_ && t >= phases_.items[i].end_time) ++i;
    const Phase& p = phases_.items[i];
    const detail::ArcState x = detail::evaluate(p.arc, t - p.start_time);
    out[j] = {t, x.depth, x.velocity, x.acceleration, p.thrust};
  }
}

}  // namespace heave
