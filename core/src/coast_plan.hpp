#pragma once
// The coasting plans of the energy objective (heave-model.md section 12, "Coasting"): optionally
// accelerate at a constant thrust u_0 to a speed v_m, accelerate at a constant thrust u_a to the cruise
// speed v (or, from a faster start, slow down to it), cruise at v, coast at a constant thrust u_c from v down to
// a speed w, brake at a constant thrust u_b to rest at the target. Every phase has constant thrust and a
// closed-form arc (heave/arc.hpp), so the energy is exact. The accelerate / cruise / brake plans of
// the time-optimal planner are the coasting plans with w = v.
#include <optional>

#include "heave/plan.hpp"
#include "heave/power.hpp"

namespace heave::detail {

struct CoastShape {
  double boost_thrust = 0;       // u_0 [N]: a first acceleration from the start speed w0 ...
  double boost_end_speed = 0;    // ... to v_m [m/s] (none when v_m <= w0; w0 < v_m < v)
  double accelerate_thrust = 0;  // u_a [N]
  double cruise_speed = 0;       // v [m/s], > 0
  double coast_thrust = 0;       // u_c [N]
  double coast_end_speed = 0;    // w [m/s], 0 < w <= v
  double brake_thrust = 0;       // u_b [N]
};

// The duration [s] and distance [m] of each phase of a coasting plan (a phase of duration 0 is left
// out of the plan).
struct CoastSegments {
  double sign = 1;  // +1 down, -1 up
  double boost_time = 0, boost_distance = 0;
  double accelerate_time = 0, accelerate_distance = 0;
  double cruise_time = 0, cruise_distance = 0;
  double coast_time = 0, coast_distance = 0;
  double brake_time = 0, brake_distance = 0;
  double duration() const { return boost_time + accelerate_time + cruise_time + coast_time + brake_time; }
};

// The along-motion force f(u) = sign (u - N) of a thrust: accelerates the travel when f > b w^2.
double along_force(const HeaveModel& model, double sign, double thrust);

// The phases of the coasting plan `shape` from `start` (at rest or moving towards the target) to rest
// at `target`, or nothing when the shape cannot make that move: u_a must take the start speed to v
// (from below a push faster than v; from above a force that slows the travel, a SlowDown phase), u_c must slow the
// travel from v to w (f(u_c) < b w^2, f(u_c) != 0), u_b must oppose it (f(u_b) < 0), and the cruise must have a length
// >= 0.
std::optional<CoastSegments> coast_segments(const HeaveModel& model, const State& start, double target,
                                            const CoastShape& shape);

// The distance [m] coasting from v to w and then braking to rest take (both phases of `shape`), or
// nothing when those thrusts cannot.
std::optional<double> coast_and_brake_distance(const HeaveModel& model, double sign, const CoastShape& shape);

// The exact energy [Wh] of those phases under `power`: sum of (hotel + P_thr(u)) duration / 3600.
double energy_wh(const PowerModel& power, const CoastShape& shape, const HeaveModel& model,
                 const CoastSegments& segments);

// The plan of those phases (speed_limit() = v; kind AccelerateCruiseCoastBrake, or without a coast
// AccelerateCruiseBrake, or without a cruise either AccelerateBrake).
Plan coast_plan(const HeaveModel& model, const State& start, double target, const CoastShape& shape,
                const CoastSegments& segments);

}  // namespace heave::detail
