#include "heave/result.hpp"

#include <cstdio>

#include "heave/limits.hpp"
#include "heave/simulation_limits.hpp"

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
  const SimulationLimits& s = kSimulationLimits;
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
    case ReturnCode::ReferenceInvalid:
      return "the reference is empty, or its duration is negative or its filter rate not above 0";
    case ReturnCode::ToleranceOutOfRange:
      return "the arrival tolerance must be above 0 and at most " + num(r.depth) +
             " m, and the steady-state window at least 0 s";
    case ReturnCode::HorizonOutOfRange:
      return "the simulated horizon must be above 0 and at most " + num(s.max_horizon) +
             " s, and the settle time between 0 and " + num(s.max_settle_time) + " s";
    case ReturnCode::PlantStepOutOfRange:
      return "the plant step must be between " + num(s.min_plant_step) + " and " + num(s.max_plant_step) + " s";
    case ReturnCode::TooManyPlantSteps:
      return "a run may take at most " + std::to_string(s.max_plant_steps) +
             " plant steps: shorten the horizon or lengthen the plant step";
    case ReturnCode::ControllerRateOutOfRange:
      return "the controller rate must be above 0 and at most " + num(s.max_controller_rate) + " Hz";
    case ReturnCode::SensorRateInvalid:
      return "the sensor rate must be at most the controller rate and divide it a whole number of times "
             "(0 samples at every controller tick)";
    case ReturnCode::SensorOutOfRange:
      return "sensor noise and bias must be at least 0 and at most " + num(r.depth) +
             " m in magnitude, and the velocity estimator bandwidth above 0";
    case ReturnCode::ActuatorOutOfRange:
      return "the actuator limits must satisfy min < max within " + num(r.force) +
             " N in magnitude, and its time constant and rate limit must be at least 0";
    case ReturnCode::DisturbanceOutOfRange:
      return "disturbance forces must not exceed " + num(r.force) +
             " N in magnitude, frequencies must be at least 0 with the band's minimum not above its maximum, "
             "a buoyancy change must not end before it starts, and the random disturbance may have 1 to " +
             std::to_string(s.max_disturbance_components) + " components";
    case ReturnCode::DisturbanceTooFast:
      return "a disturbance frequency leaves fewer than " + num(s.min_steps_per_period) +
             " plant steps per period: lower it or shorten the plant step";
    case ReturnCode::ControllerOutOfRange:
      return "controller gains must be at least 0 and finite (forces at most " + num(r.force) +
             " N), lambda above 0, and the boundary layer above 0 unless sign switching is chosen";
    case ReturnCode::UncertaintyOutOfRange:
      return "uncertainty bounds must be at least 0 (forces at most " + num(r.force) +
             " N), and the largest inertia at least the nominal inertia";
    case ReturnCode::SeriesTooLong:
      return "the time series may have at most " + std::to_string(s.max_series_points) + " points";
    case ReturnCode::RunsOutOfRange:
      return "the number of Monte-Carlo runs must be between 1 and " + std::to_string(s.max_monte_carlo_runs);
    case ReturnCode::MonteCarloTooExpensive:
      return "runs times plant steps per run may be at most " + std::to_string(s.max_monte_carlo_steps) +
             ": fewer runs, a shorter horizon or a longer plant step";
    case ReturnCode::SpreadOutOfRange:
      return "parameter spreads must be at least 0, relative ones below 1, and every drawn vehicle within "
             "the model's valid range";
    case ReturnCode::ThreadsOutOfRange:
      return "at most " + std::to_string(s.max_threads) + " threads (0 uses every core)";
    case ReturnCode::BandsOutOfRange:
      return "the percentile bands may have at most " + std::to_string(s.max_band_points) +
             " points, and runs times band points may be at most " + std::to_string(s.max_band_samples);
    case ReturnCode::EnvelopeInvalid:
      return "the envelope's depths must lie within " + num(r.depth) + " m, min_altitude_m must be at least 0, and "
             "min_depth_m must be shallower than both max_depth_m and seabed_depth_m less min_altitude_m";
    case ReturnCode::EnvelopeViolated: return "the trajectory leaves the envelope";
    case ReturnCode::PowerModelInvalid:
      return "powers and the hotel load must be between 0 and " + num(r.power) + " W, a power table needs at least two "
             "points with strictly increasing thrust, a disk area and a water density must be above 0 and an "
             "efficiency in (0, 1]";
    case ReturnCode::PowerTableTooNarrow: return "the power table must cover the whole thrust range it is used over";
    case ReturnCode::SimulationDiverged:
      return "the simulation diverged (its state became non-finite): the plant step is too long for the drag at the "
             "speeds reached (explicit RK4 needs h b |v| / a well below 1.4), or the estimate drove the command past any "
             "finite value";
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
    case ReturnCode::ReferenceInvalid: return "reference_invalid";
    case ReturnCode::ToleranceOutOfRange: return "tolerance_out_of_range";
    case ReturnCode::HorizonOutOfRange: return "horizon_out_of_range";
    case ReturnCode::PlantStepOutOfRange: return "plant_step_out_of_range";
    case ReturnCode::TooManyPlantSteps: return "too_many_plant_steps";
    case ReturnCode::ControllerRateOutOfRange: return "controller_rate_out_of_range";
    case ReturnCode::SensorRateInvalid: return "sensor_rate_invalid";
    case ReturnCode::SensorOutOfRange: return "sensor_out_of_range";
    case ReturnCode::ActuatorOutOfRange: return "actuator_out_of_range";
    case ReturnCode::DisturbanceOutOfRange: return "disturbance_out_of_range";
    case ReturnCode::DisturbanceTooFast: return "disturbance_too_fast";
    case ReturnCode::ControllerOutOfRange: return "controller_out_of_range";
    case ReturnCode::UncertaintyOutOfRange: return "uncertainty_out_of_range";
    case ReturnCode::SeriesTooLong: return "series_too_long";
    case ReturnCode::RunsOutOfRange: return "runs_out_of_range";
    case ReturnCode::MonteCarloTooExpensive: return "monte_carlo_too_expensive";
    case ReturnCode::SpreadOutOfRange: return "spread_out_of_range";
    case ReturnCode::ThreadsOutOfRange: return "threads_out_of_range";
    case ReturnCode::BandsOutOfRange: return "bands_out_of_range";
    case ReturnCode::EnvelopeInvalid: return "envelope_invalid";
    case ReturnCode::EnvelopeViolated: return "envelope_violated";
    case ReturnCode::PowerModelInvalid: return "power_model_invalid";
    case ReturnCode::PowerTableTooNarrow: return "power_table_too_narrow";
    case ReturnCode::SimulationDiverged: return "simulation_diverged";
  }
  return "unknown";
}

}  // namespace heave
