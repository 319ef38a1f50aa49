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
  // The closed-loop simulator (simulation.hpp, monte_carlo.hpp); its limits are in kSimulationLimits.
  ReferenceInvalid,          // an empty reference, or a baseline with a negative duration or a rate <= 0
  ToleranceOutOfRange,       // arrival tolerance not > 0, or the steady-state window negative
  HorizonOutOfRange,         // horizon not in (0, max_horizon], or settle time not in [0, max_settle_time]
  PlantStepOutOfRange,       // plant step not in [min_plant_step, max_plant_step]
  TooManyPlantSteps,         // a run would take more than max_plant_steps plant steps
  ControllerRateOutOfRange,  // controller rate not in (0, max_controller_rate]
  SensorRateInvalid,         // sensor rate above the controller rate, or not dividing it a whole number of times
  SensorOutOfRange,          // sensor noise or bias negative or beyond kValidRange.depth, estimator bandwidth not > 0
  ActuatorOutOfRange,        // actuator limits not min < max within kValidRange.force, lag or rate limit negative
  DisturbanceOutOfRange,     // a force beyond kValidRange.force, negative frequency, inverted band, ramp ending
                             // before it starts, or more than max_disturbance_components components
  DisturbanceTooFast,        // a disturbance sinusoid with fewer than min_steps_per_period plant steps per period
  ControllerOutOfRange,      // a gain negative or beyond range, lambda not > 0, boundary layer not > 0
  UncertaintyOutOfRange,     // an uncertainty bound negative or beyond range, or a_max below the nominal inertia
  SeriesTooLong,             // more time-series points than max_series_points
  RunsOutOfRange,            // Monte-Carlo runs not in [1, max_monte_carlo_runs]
  MonteCarloTooExpensive,    // runs times plant steps per run above max_monte_carlo_steps
  SpreadOutOfRange,          // a parameter spread negative, a relative one >= 1, or drawn models out of kValidRange
  ThreadsOutOfRange,         // thread count above max_threads
  BandsOutOfRange,           // band points not in [0, max_band_points], or runs x band points above max_band_samples
  // The safety envelope (envelope.hpp) and the power model (power.hpp).
  EnvelopeInvalid,           // a bound beyond kValidRange.depth, a negative altitude, or no depth left between the bounds
  EnvelopeViolated,          // the trajectory leaves the envelope (or starts outside it)
  PowerModelInvalid,         // a power or hotel load negative or beyond kValidRange.power, a table of fewer than two
                             // points or thrusts not strictly increasing, a disk area or density not > 0, an
                             // efficiency outside (0, 1]
  PowerTableTooNarrow,       // the power table does not cover the thrust range it is asked for
  // Found while simulating (not a bad input by itself): the closed loop's state became non-finite.
  SimulationDiverged,        // the true depth or velocity, or the controller's command, became NaN or infinite
};

// The last code: tests iterate over [Ok, kLastReturnCode].
inline constexpr ReturnCode kLastReturnCode = ReturnCode::SimulationDiverged;

// The one status shape of every result: each core answer (PlanResult, ScheduleResult, SimulationResult,
// MonteCarloResult, ...) is a Status with its value beside it, so a caller checks ok() and reads code and
// field the same way everywhere.
struct Status {
  ReturnCode code = ReturnCode::Ok;
  // The input at fault when the code alone does not say it: a dotted path of the configuration's members
  // ("actuator.time_constant", "spread.inertia", "reference"); "" when Ok or when the code says it all.
  std::string_view field;
  bool ok() const { return code == ReturnCode::Ok; }
};

// A result of type R (a Status with a value) refused with `code`; its value is default-constructed.
template <class R>
R failure(ReturnCode code, std::string_view field = {}) {
  R r;
  r.code = code;
  r.field = field;
  return r;
}

// A sentence for a user, quoting the limits of kValidRange; no trailing period.
std::string message(ReturnCode code);

// The code's name as an identifier (e.g. "hover_impossible"), for machine-readable documents.
std::string_view name(ReturnCode code);

}  // namespace heave
