#pragma once
// Typed outcome of every core computation. The core never throws for bad user input and never prints:
// it answers with one of these codes, and message() says what is wrong in words a user understands.
#include <string>
#include <string_view>

namespace heave {

enum class ReturnCode {
  Ok = 0,
  NonFiniteInput,        // a NaN or an infinity among the inputs
  InertiaOutOfRange,     // a = m + added mass outside kValidRange.inertia (includes a <= 0)
  DragOutOfRange,        // b outside kValidRange.drag (includes b <= 0)
  ForceOutOfRange,       // N, u1 or u2 beyond kValidRange.force in magnitude
  MassOutOfRange,        // physical parameters: mass, added mass, weight or buoyancy out of range
  ThrustBoundsInverted,  // u1 >= u2
  HoverImpossible,       // N not strictly inside (u1, u2): the vehicle cannot hold a depth
  MarginTooLarge,        // the design margin leaves no designed range inside the actuator limits
  NetForceTooSmall,      // u2 - N or N - u1 below kValidRange.min_net_force_ratio of the thrust scale
  DepthOutOfRange,       // a depth beyond kValidRange.depth in magnitude
  VelocityOutOfRange,    // a start velocity beyond kValidRange.velocity in magnitude
  SpeedLimitOutOfRange,  // speed limit not in (0, kValidRange.velocity]
  DeadlineTooShort,      // arrive-by time shorter than the minimum time
  DeadlineOutOfRange,    // arrive-by time not in [0, kValidRange.duration]
  DwellOutOfRange,       // a dwell time not in [0, kValidRange.duration]
  ScheduleEmpty,         // a schedule with no legs
  ScheduleTooLong,       // more legs than kValidRange.max_legs
  DurationTooLong,       // the plan would last longer than kValidRange.duration
};

// A sentence for a user, quoting the limits of kValidRange; no trailing period.
std::string message(ReturnCode code);

// The code's name as an identifier (e.g. "hover_impossible"), for machine-readable documents.
std::string_view name(ReturnCode code);

}  // namespace heave
