#pragma once
// The forces of one direction of travel, the frame in which every case of the planner is solved.
#include "prelude.hpp"
#include <cmath>

#include "heave/model.hpp"

namespace heave_v1::detail {

struct Direction {
  double sign;     // +1 travelling down, -1 up
  double push;     // net force along the travel under u_push [N] (u2 - N down, N - u1 up)
  double brake;    // net force against the travel under u_brake [N] (N - u1 down, u2 - N up)
  double u_push;   // thrust that accelerates the travel [N]
  double u_brake;  // thrust that brakes it [N]
};

inline Direction direction(const HeaveModel& m, const ThrustLimits& t, double sign) {
  const double f2 = t.max - m.net_buoyancy;
  const double f1 = m.net_buoyancy - t.min;
  if (sign > 0) return {+1.0, f2, f1, t.max, t.min};
  return {-1.0, f1, f2, t.min, t.max};
}

// Terminal speed sqrt(g/b) [m/s] and rate sqrt(b*g)/a [1/s] of a net force g.
inline double terminal_speed(const HeaveModel& m, double g) { return std::sqrt(g / m.drag); }
inline double rate(const HeaveModel& m, double g) { return std::sqrt(m.drag * g) / m.inertia; }

}  // namespace heave_v1::detail
