// Validation of a simulation request and its time grid. Every numeric input is checked to be finite and
// within range, never clamped; the cost (plant steps) is checked against kSimulationLimits before anything
// runs.
#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "heave/limits.hpp"
#include "heave/simulation.hpp"

namespace heave {
namespace {

bool finite(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

ConfigCheck fail(ReturnCode code, std::string_view field) { return {code, field}; }

// The plant and nominal models as inputs of the simulator: the planner's ranges.
ConfigCheck check_model(const HeaveModel& m, std::string_view field) {
  const ReturnCode c = m.validate();
  return c == ReturnCode::Ok ? ConfigCheck{} : fail(c, field);
}

ConfigCheck check_actuator(const SimulationConfig& c) {
  const ThrusterModel::Config& a = c.actuator;
  const double f = kValidRange.force;
  if (!finite({a.min, a.max})) return fail(ReturnCode::NonFiniteInput, "actuator.min");
  if (!finite({a.time_constant})) return fail(ReturnCode::NonFiniteInput, "actuator.time_constant");
  if (!finite({a.rate_limit})) return fail(ReturnCode::NonFiniteInput, "actuator.rate_limit");
  if (!(std::abs(a.min) <= f)) return fail(ReturnCode::ActuatorOutOfRange, "actuator.min");
  if (!(std::abs(a.max) <= f && a.min < a.max)) return fail(ReturnCode::ActuatorOutOfRange, "actuator.max");
  if (!(a.time_constant >= 0 && a.time_constant <= kSimulationLimits.max_horizon)) {
    return fail(ReturnCode::ActuatorOutOfRange, "actuator.time_constant");
  }
  if (!(a.rate_limit >= 0)) return fail(ReturnCode::ActuatorOutOfRange, "actuator.rate_limit");
  if (!c.hold_first_command) {
    if (!finite({c.initial_thrust})) return fail(ReturnCode::NonFiniteInput, "initial_thrust");
    if (!(c.initial_thrust >= a.min && c.initial_thrust <= a.max)) {
      return fail(ReturnCode::ActuatorOutOfRange, "initial_thrust");
    }
  }
  return {};
}

ConfigCheck check_disturbance(const DisturbanceModel::Config& d, double plant_step) {
  const double f = kValidRange.force;
  const DisturbanceModel::RandomBand& r = d.random;
  if (!finite({d.constant})) return fail(ReturnCode::NonFiniteInput, "disturbance.constant");
  if (!finite({d.buoyancy_loss})) return fail(ReturnCode::NonFiniteInput, "disturbance.buoyancy_loss");
  if (!finite({d.ramp_start, d.ramp_end})) return fail(ReturnCode::NonFiniteInput, "disturbance.ramp_end");
  if (!finite({d.sine.amplitude, d.sine.frequency, d.sine.phase})) {
    return fail(ReturnCode::NonFiniteInput, "disturbance.sine");
  }
  if (!finite({r.rms, r.frequency_min, r.frequency_max})) return fail(ReturnCode::NonFiniteInput, "disturbance.random");
  if (!(std::abs(d.constant) <= f)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.constant");
  if (!(std::abs(d.buoyancy_loss) <= f)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.buoyancy_loss");
  if (!(d.ramp_start <= d.ramp_end)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.ramp_end");
  if (!(std::abs(d.sine.amplitude) <= f)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.sine.amplitude");
  if (!(d.sine.frequency >= 0)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.sine.frequency");
  if (!(r.rms >= 0 && r.rms <= f)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.random.rms");
  if (!(r.frequency_min >= 0)) return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.random.frequency_min");
  if (!(r.frequency_min <= r.frequency_max)) {
    return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.random.frequency_max");
  }
  if (r.rms > 0 && !(r.components >= 1 && r.components <= kSimulationLimits.max_disturbance_components)) {
    return fail(ReturnCode::DisturbanceOutOfRange, "disturbance.random.components");
  }
  // RK4 resolves a sinusoid well only with several steps per period.
  const double fastest_allowed = 1.0 / (kSimulationLimits.min_steps_per_period * plant_step);
  if (d.sine.amplitude != 0 && d.sine.frequency > fastest_allowed) {
    return fail(ReturnCode::DisturbanceTooFast, "disturbance.sine.frequency");
  }
  if (r.rms > 0 && r.frequency_max > fastest_allowed) {
    return fail(ReturnCode::DisturbanceTooFast, "disturbance.random.frequency_max");
  }
  return {};
}

ConfigCheck check_uncertainty(const Uncertainty& u, const HeaveModel& nominal) {
  if (!finite({u.inertia, u.drag, u.net_buoyancy, u.disturbance, u.inertia_max, u.eta})) {
    return fail(ReturnCode::NonFiniteInput, "sliding_mode.uncertainty");
  }
  if (!(u.inertia >= 0 && u.inertia <= kValidRange.inertia_max)) {
    return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.inertia");
  }
  if (!(u.drag >= 0 && u.drag <= kValidRange.drag_max)) {
    return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.drag");
  }
  if (!(u.net_buoyancy >= 0 && u.net_buoyancy <= kValidRange.force)) {
    return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.net_buoyancy");
  }
  if (!(u.disturbance >= 0 && u.disturbance <= kValidRange.force)) {
    return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.disturbance");
  }
  if (!(u.inertia_max == 0 || (u.inertia_max >= nominal.inertia && u.inertia_max <= 2.0 * kValidRange.inertia_max))) {
    return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.inertia_max");
  }
  if (!(u.eta >= 0 && u.eta <= 1e3)) return fail(ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.eta");
  return {};
}

ConfigCheck check_controller(const SimulationConfig& c) {
  using S = SlidingModeController;
  switch (c.controller) {
    case ControllerKind::SlidingMode: {
      const S::Config& s = c.sliding_mode;
      if (!finite({s.lambda})) return fail(ReturnCode::NonFiniteInput, "sliding_mode.lambda");
      if (!finite({s.boundary_layer})) return fail(ReturnCode::NonFiniteInput, "sliding_mode.boundary_layer");
      if (!finite({s.gain})) return fail(ReturnCode::NonFiniteInput, "sliding_mode.gain");
      if (!(s.lambda > 0 && s.lambda <= 1e6)) return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.lambda");
      if (s.switching != S::Switching::BoundaryLayer && s.switching != S::Switching::Sign) {
        return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.switching");
      }
      if (s.surface != S::Surface::Proportional && s.surface != S::Surface::Integral) {
        return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.surface");
      }
      if (s.gain_mode != S::GainMode::FromBounds && s.gain_mode != S::GainMode::Fixed) {
        return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.gain_mode");
      }
      if (s.switching == S::Switching::BoundaryLayer && !(s.boundary_layer > 0 && s.boundary_layer <= kValidRange.velocity)) {
        return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.boundary_layer");
      }
      if (!(s.gain >= 0 && s.gain <= kValidRange.force)) return fail(ReturnCode::ControllerOutOfRange, "sliding_mode.gain");
      return check_uncertainty(s.uncertainty, c.nominal);
    }
    case ControllerKind::Pid: {
      const PidController::Config& p = c.pid;
      if (!finite({p.kp, p.ki, p.kd, p.tracking_gain})) return fail(ReturnCode::NonFiniteInput, "pid");
      if (!(p.kp >= 0)) return fail(ReturnCode::ControllerOutOfRange, "pid.kp");
      if (!(p.ki >= 0)) return fail(ReturnCode::ControllerOutOfRange, "pid.ki");
      if (!(p.kd >= 0)) return fail(ReturnCode::ControllerOutOfRange, "pid.kd");
      if (!(p.tracking_gain >= 0)) return fail(ReturnCode::ControllerOutOfRange, "pid.tracking_gain");
      using A = PidController::AntiWindup;
      if (p.anti_windup != A::None && p.anti_windup != A::Clamping && p.anti_windup != A::BackCalculation) {
        return fail(ReturnCode::ControllerOutOfRange, "pid.anti_windup");
      }
      return {};
    }
    case ControllerKind::Feedforward: return {};
  }
  return fail(ReturnCode::ControllerOutOfRange, "controller");
}

}  // namespace

SimulationGrid grid(const Reference& reference, const SimulationConfig& c) {
  SimulationGrid g;
  g.horizon = c.horizon > 0 ? c.horizon : reference.duration() + c.settle_time;
  g.controller_period = 1.0 / c.controller_rate;
  // A tick lands on the horizon when the ratio is whole to rounding: no sliver of a hold at the end.
  const double ticks = std::max(1.0, std::ceil(g.horizon / g.controller_period - 1e-9));
  const double per_tick = std::max(1.0, std::ceil(g.controller_period / c.plant_step - 1e-9));
  g.controller_ticks = static_cast<std::int64_t>(std::min(ticks, 9e18));
  g.steps_per_tick = static_cast<std::int64_t>(std::min(per_tick, 9e18));
  g.plant_step = g.controller_period / per_tick;
  g.plant_steps = static_cast<std::int64_t>(std::min(ticks * per_tick, 9e18));
  if (c.sensor.rate > 0) {
    g.ticks_per_sample = static_cast<std::int64_t>(std::llround(c.controller_rate / c.sensor.rate));
  }
  return g;
}

ConfigCheck validate(const Reference& reference, const SimulationConfig& c) {
  const SimulationLimits& lim = kSimulationLimits;
  if (const ReturnCode r = reference.validate(); r != ReturnCode::Ok) return fail(r, "reference");
  if (ConfigCheck k = check_model(c.plant, "plant"); !k.ok()) return k;
  if (ConfigCheck k = check_model(c.nominal, "nominal"); !k.ok()) return k;
  if (!c.start_at_reference) {
    if (!finite({c.initial.depth})) return fail(ReturnCode::NonFiniteInput, "initial.depth");
    if (!finite({c.initial.velocity})) return fail(ReturnCode::NonFiniteInput, "initial.velocity");
    if (!(std::abs(c.initial.depth) <= kValidRange.depth)) return fail(ReturnCode::DepthOutOfRange, "initial.depth");
    if (!(std::abs(c.initial.velocity) <= kValidRange.velocity)) {
      return fail(ReturnCode::VelocityOutOfRange, "initial.velocity");
    }
  }
  if (!finite({c.horizon})) return fail(ReturnCode::NonFiniteInput, "horizon");
  if (!finite({c.settle_time})) return fail(ReturnCode::NonFiniteInput, "settle_time");
  if (!(c.horizon >= 0 && c.horizon <= lim.max_horizon)) return fail(ReturnCode::HorizonOutOfRange, "horizon");
  if (!(c.settle_time >= 0 && c.settle_time <= lim.max_settle_time)) {
    return fail(ReturnCode::HorizonOutOfRange, "settle_time");
  }
  if (c.horizon == 0) {
    const double h = reference.duration() + c.settle_time;
    if (!(h > 0 && h <= lim.max_horizon)) return fail(ReturnCode::HorizonOutOfRange, "settle_time");
  }
  if (!finite({c.plant_step})) return fail(ReturnCode::NonFiniteInput, "plant_step");
  if (!(c.plant_step >= lim.min_plant_step && c.plant_step <= lim.max_plant_step)) {
    return fail(ReturnCode::PlantStepOutOfRange, "plant_step");
  }
  if (!finite({c.controller_rate})) return fail(ReturnCode::NonFiniteInput, "controller_rate");
  if (!(c.controller_rate > 0 && c.controller_rate <= lim.max_controller_rate)) {
    return fail(ReturnCode::ControllerRateOutOfRange, "controller_rate");
  }
  // Sensing.
  const DepthSensor::Config& s = c.sensor;
  if (!finite({s.rate})) return fail(ReturnCode::NonFiniteInput, "sensor.rate");
  if (!finite({s.noise})) return fail(ReturnCode::NonFiniteInput, "sensor.noise");
  if (!finite({s.bias})) return fail(ReturnCode::NonFiniteInput, "sensor.bias");
  if (!(s.rate >= 0 && s.rate <= c.controller_rate)) return fail(ReturnCode::SensorRateInvalid, "sensor.rate");
  if (s.rate > 0) {
    const double ratio = c.controller_rate / s.rate;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) return fail(ReturnCode::SensorRateInvalid, "sensor.rate");
  }
  if (!(s.noise >= 0 && s.noise <= kValidRange.depth)) return fail(ReturnCode::SensorOutOfRange, "sensor.noise");
  if (!(std::abs(s.bias) <= kValidRange.depth)) return fail(ReturnCode::SensorOutOfRange, "sensor.bias");
  const VelocityEstimator::Config& e = c.estimator;
  using K = VelocityEstimator::Kind;
  if (e.kind != K::Observer && e.kind != K::DifferenceFilter && e.kind != K::TrueVelocity) {
    return fail(ReturnCode::SensorOutOfRange, "estimator.kind");
  }
  if (!finite({e.bandwidth})) return fail(ReturnCode::NonFiniteInput, "estimator.bandwidth");
  if (!(e.bandwidth > 0 && e.bandwidth <= 1e9)) return fail(ReturnCode::SensorOutOfRange, "estimator.bandwidth");

  if (ConfigCheck k = check_actuator(c); !k.ok()) return k;
  if (ConfigCheck k = check_controller(c); !k.ok()) return k;

  const MetricsConfig& m = c.metrics;
  if (!finite({m.arrival_tolerance})) return fail(ReturnCode::NonFiniteInput, "metrics.arrival_tolerance");
  if (!finite({m.steady_window})) return fail(ReturnCode::NonFiniteInput, "metrics.steady_window");
  if (!(m.arrival_tolerance > 0 && m.arrival_tolerance <= kValidRange.depth)) {
    return fail(ReturnCode::ToleranceOutOfRange, "metrics.arrival_tolerance");
  }
  if (!(m.steady_window >= 0)) return fail(ReturnCode::ToleranceOutOfRange, "metrics.steady_window");
  if (!(c.series_points >= 0 && c.series_points <= lim.max_series_points)) {
    return fail(ReturnCode::SeriesTooLong, "series_points");
  }

  // Cost last: it depends on horizon, rate and step together.
  const SimulationGrid g = grid(reference, c);
  if (!(g.plant_steps <= lim.max_plant_steps)) return fail(ReturnCode::TooManyPlantSteps, "horizon");
  return check_disturbance(c.disturbance, g.plant_step);
}

}  // namespace heave
