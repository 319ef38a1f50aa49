#include <cmath>

#include "direction.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

DirectionCapability capability(const HeaveModel& m, const Constraints& c, double sign) {
  const detail::Direction d = detail::direction(m, c.thrust, sign, c.max_speed);
  DirectionCapability cap;
  cap.net_force = d.push.net;
  cap.braking_force = d.brake.net;
  cap.terminal_speed = d.push.speed;
  cap.cruise_speed = kInfinity;
  cap.cruise_thrust = m.net_buoyancy;
  cap.cruise_threshold = kInfinity;
  if (d.cruise.speed > 0) {
    cap.cruise_speed = d.cruise.speed;
    cap.cruise_thrust = d.cruise.thrust;
    // The planner's own test: a rest-to-rest move cruises iff its distance exceeds y1 + y3.
    cap.cruise_threshold = d.cruise.accelerate + d.cruise.brake;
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
