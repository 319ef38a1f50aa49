#pragma once
#include "direction.hpp"
#include "plan_builder.hpp"

namespace heave::detail {

// The final approach: from the builder's state, moving towards the target at speed w0 >= 0 with room
// to stop within `distance` [m] (up to rounding), to rest at `target` [m], under the speed limit
// max_speed (kInfinity for none) whose binding part in this direction is `cruise` (speed 0 when it
// cannot bind). Appends the phases and returns the plan kind. See approach.cpp.
PlanKind approach(PlanBuilder& builder, const HeaveModel& model, const Direction& d, const Cruise& cruise,
                  double max_speed, double distance, double w0, double target);

}  // namespace heave::detail
