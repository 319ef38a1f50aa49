#pragma once
// The forces of one direction of travel, the frame in which every case of the planner is solved, and
// the constants of that frame that do not depend on a request (computed once per planner).
#include <cmath>

#include "heave/arc.hpp"
#include "heave/detail/direction.hpp"
#include "heave/limits.hpp"
#include "heave/model.hpp"

namespace heave::detail {

// Terminal speed sqrt(g/b) [m/s] and rate sqrt(b*g)/a [1/s] of a net force g.
inline double terminal_speed(const HeaveModel& m, double g) { return std::sqrt(g / m.drag); }
inline double rate(const HeaveModel& m, double g) { return std::sqrt(m.drag * g) / m.inertia; }

inline Force force(const HeaveModel& m, double g, double thrust) {
  return {g, thrust, terminal_speed(m, g), rate(m, g), g / m.inertia};
}

// The speed limit vm [m/s] in direction d; binds (speed > 0) only below the push's terminal speed.
inline Cruise cruise(const HeaveModel& m, const Direction& d, double vm) {
  Cruise c;
  if (!(vm < d.push.speed)) return c;
  const double len = m.length_scale();
  c.speed = vm;
  c.push_ratio = vm / d.push.speed;
  c.brake_ratio = vm / d.brake.speed;
  // 1 - rm^2 as (1 - rm)(1 + rm) (1 - rm exact for rm >= 1/2): near the terminal speed rm*rm rounds
  // away the digits of 1 - rm^2, and y1 must be the distance of the same rm whose atanh is the time,
  // or the duration (stationary in rm when both agree) loses them (pathological case "speed limit
  // barely below terminal speed").
  const double rm = c.push_ratio;
  c.accelerate = -0.5 * len * (rm > 0.5 ? std::log((1.0 - rm) * (1.0 + rm)) : std::log1p(-rm * rm));
  c.brake = 0.5 * len * std::log1p(c.brake_ratio * c.brake_ratio);
  c.accelerate_time = std::atanh(c.push_ratio) / d.push.rate;
  c.brake_time = std::atan(c.brake_ratio) / d.brake.rate;
  c.thrust = m.net_buoyancy + d.sign * m.drag * vm * vm;
  return c;
}

inline Direction direction(const HeaveModel& m, const ThrustLimits& t, double sign, double max_speed = kInfinity) {
  const double f2 = t.max - m.net_buoyancy;
  const double f1 = m.net_buoyancy - t.min;
  Direction d;
  d.sign = sign > 0 ? 1.0 : -1.0;
  d.push = sign > 0 ? force(m, f2, t.max) : force(m, f1, t.min);
  d.brake = sign > 0 ? force(m, f1, t.min) : force(m, f2, t.max);
  d.log_brake_share = std::log(d.brake.net / (d.push.net + d.brake.net));
  d.far_switch_ratio = std::sqrt(d.push.net / d.brake.net);
  d.far_brake_angle = std::atan(d.far_switch_ratio);
  d.cruise = cruise(m, d, max_speed);
  return d;
}

}  // namespace heave::detail
