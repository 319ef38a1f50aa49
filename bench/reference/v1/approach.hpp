#pragma once
#include "direction.hpp"
#include "plan_builder.hpp"

namespace heave_v1::detail {

// The final approach: from the builder's state, moving towards the target at speed w0 >= 0 with room
// to stop within `distance` [m] (up to rounding), to rest at `target` [m]. Appends the phases and
// returns the plan kind. See approach.cpp.
PlanKind approach(PlanBuilder& builder, const HeaveModel& model, const Direction& d, double distance,
                  double w0, double target, double max_speed);

// Distance [m] to stop from speed w [m/s] under a braking net force g [N].
inline double stopping_distance(const HeaveModel& m, double g, double w) {
  const double r = w / terminal_speed(m, g);
  return m.length_scale() * 0.5 * std::log1p(r * r);
}

}  // namespace heave_v1::detail
