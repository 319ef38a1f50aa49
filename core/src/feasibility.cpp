#include <cmath>

#include "direction.hpp"
#include "heave/arc.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

DirectionCapability capability(const HeaveModel& m, const Constraints& c, double sign) {
  const detail::Direction d = detail::direction(m, c.thrust, sign);
  DirectionCapability cap;
  cap.net_force = d.push;
  cap.braking_force = d.brake;
  cap.terminal_speed = detail::terminal_speed(m, d.push);
  cap.cruise_speed = kInfinity;
  cap.cruise_thrust = m.net_buoyancy;
  cap.cruise_threshold = kInfinity;
  if (c.max_speed < cap.terminal_speed) {
    const double vm = c.max_speed;
    const double rb = vm / detail::terminal_speed(m, d.brake);
    cap.cruise_speed = vm;
    cap.cruise_thrust = m.net_buoyancy + sign * m.drag * vm * vm;
    cap.cruise_threshold =
        m.length_scale() * (arc::push_distance_between(0.0, vm / cap.terminal_speed) + 0.5 * std::log1p(rb * rb));
  }
  return cap;
}

}  // namespace

Feasibility TimeOptimalPlanner::feasibility() const {
  Feasibility f;
  f.hover_thrust = model_.net_buoyancy;
  f.length_scale = model_.length_scale();
  f.descent = capability(model_, constraints_, +1.0);
  f.ascent = capability(model_, constraints_, -1.0);
  return f;
}

}  // namespace heave
