#include "heave/result.hpp"

#include <cstdio>

#include "heave/limits.hpp"

namespace heave {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string message(ReturnCode code) {
  const ValidRange& r = kValidRange;
  switch (code) {
    case ReturnCode::Ok: return "ok";
    case ReturnCode::NonFiniteInput: return "an input is not a finite number";
    case ReturnCode::InertiaOutOfRange:
      return "inertia (mass plus added mass) must be between " + num(r.inertia_min) + " and " +
             num(r.inertia_max) + " kg";
    case ReturnCode::DragOutOfRange:
      return "the quadratic drag coefficient must be between " + num(r.drag_min) + " and " +
             num(r.drag_max) + " kg/m";
    case ReturnCode::ForceOutOfRange:
      return "forces (net buoyancy, thrust) must not exceed " + num(r.force) + " N in magnitude";
    case ReturnCode::MassOutOfRange:
      return "mass must be above 0 and added mass at least 0, both at most " + num(r.mass) +
             " kg; weight and buoyancy between 0 and " + num(r.force) + " N";
    case ReturnCode::ThrustBoundsInverted: return "the minimum thrust must be below the maximum thrust";
    case ReturnCode::HoverImpossible:
      return "the net buoyancy must lie strictly inside the thrust range, or the vehicle cannot hold a depth";
    case ReturnCode::MarginTooLarge:
      return "the design margin must be at least 0 and leave a thrust range inside the actuator limits";
    case ReturnCode::NetForceTooSmall:
      return "the thrust range leaves almost no net force in one direction (below " +
             num(r.min_net_force_ratio) + " of the largest of |u1|, |u2|, |N|)";
    case ReturnCode::DepthOutOfRange: return "depths must not exceed " + num(r.depth) + " m in magnitude";
    case ReturnCode::VelocityOutOfRange:
      return "velocities must not exceed " + num(r.velocity) + " m/s in magnitude";
    case ReturnCode::SpeedLimitOutOfRange:
      return "the speed limit must be above 0 and at most " + num(r.velocity) + " m/s";
    case ReturnCode::DeadlineTooShort:
      return "the arrive-by time is shorter than the minimum time of the depth change";
    case ReturnCode::DeadlineOutOfRange:
      return "the arrive-by time must be between 0 and " + num(r.duration) + " s";
    case ReturnCode::DwellOutOfRange: return "dwell times must be between 0 and " + num(r.duration) + " s";
    case ReturnCode::ScheduleEmpty: return "a schedule needs at least one leg";
    case ReturnCode::ScheduleTooLong:
      return "a schedule may have at most " + std::to_string(r.max_legs) + " legs";
    case ReturnCode::DurationTooLong:
      return "the manoeuvre would last longer than " + num(r.duration) + " s";
  }
  return "unknown error";
}

std::string_view name(ReturnCode code) {
  switch (code) {
    case ReturnCode::Ok: return "ok";
    case ReturnCode::NonFiniteInput: return "non_finite_input";
    case ReturnCode::InertiaOutOfRange: return "inertia_out_of_range";
    case ReturnCode::DragOutOfRange: return "drag_out_of_range";
    case ReturnCode::ForceOutOfRange: return "force_out_of_range";
    case ReturnCode::MassOutOfRange: return "mass_out_of_range";
    case ReturnCode::ThrustBoundsInverted: return "thrust_bounds_inverted";
    case ReturnCode::HoverImpossible: return "hover_impossible";
    case ReturnCode::MarginTooLarge: return "margin_too_large";
    case ReturnCode::NetForceTooSmall: return "net_force_too_small";
    case ReturnCode::DepthOutOfRange: return "depth_out_of_range";
    case ReturnCode::VelocityOutOfRange: return "velocity_out_of_range";
    case ReturnCode::SpeedLimitOutOfRange: return "speed_limit_out_of_range";
    case ReturnCode::DeadlineTooShort: return "deadline_too_short";
    case ReturnCode::DeadlineOutOfRange: return "deadline_out_of_range";
    case ReturnCode::DwellOutOfRange: return "dwell_out_of_range";
    case ReturnCode::ScheduleEmpty: return "schedule_empty";
    case ReturnCode::ScheduleTooLong: return "schedule_too_long";
    case ReturnCode::DurationTooLong: return "duration_too_long";
  }
  return "unknown";
}

}  // namespace heave
