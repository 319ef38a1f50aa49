// The core's ConfigCheck fields (dotted paths of SimulationConfig and MonteCarloConfig) mapped back to the
// JSON pointers of the request as the user wrote it, with messages that quote the request's own numbers.
#include <array>
#include <string>

#include "heave/api/simulation_codec.hpp"

namespace heave::api {
namespace {

struct Mapping {
  std::string_view core, pointer;
};

// Fields that map one to one; the others depend on how the request gave them (config_pointer).
constexpr std::array kPointers{
    Mapping{"initial.depth", "/initial/depth_m"},
    Mapping{"initial.velocity", "/initial/velocity_m_s"},
    Mapping{"settle_time", "/simulation/settle_time_s"},
    Mapping{"plant_step", "/simulation/plant_step_s"},
    Mapping{"controller_rate", "/simulation/controller_rate_hz"},
    Mapping{"sensor.rate", "/sensor/rate_hz"},
    Mapping{"sensor.noise", "/sensor/noise_m"},
    Mapping{"sensor.bias", "/sensor/bias_m"},
    Mapping{"estimator.kind", "/estimator/kind"},
    Mapping{"estimator.bandwidth", "/estimator/bandwidth_rad_s"},
    Mapping{"actuator.time_constant", "/actuator/time_constant_s"},
    Mapping{"actuator.rate_limit", "/actuator/rate_limit_n_per_s"},
    Mapping{"initial_thrust", "/actuator"},
    Mapping{"disturbance.constant", "/disturbance/constant_n"},
    Mapping{"disturbance.buoyancy_loss", "/disturbance/buoyancy_loss_n"},
    Mapping{"disturbance.ramp_end", "/disturbance/ramp_end_s"},
    Mapping{"disturbance.sine", "/disturbance/sine"},
    Mapping{"disturbance.sine.amplitude", "/disturbance/sine/amplitude_n"},
    Mapping{"disturbance.sine.frequency", "/disturbance/sine/frequency_hz"},
    Mapping{"disturbance.random", "/disturbance/random"},
    Mapping{"disturbance.random.rms", "/disturbance/random/rms_n"},
    Mapping{"disturbance.random.frequency_min", "/disturbance/random/frequency_min_hz"},
    Mapping{"disturbance.random.frequency_max", "/disturbance/random/frequency_max_hz"},
    Mapping{"disturbance.random.components", "/disturbance/random/components"},
    Mapping{"controller", "/controller/kind"},
    Mapping{"sliding_mode.lambda", "/controller/sliding_mode/lambda_per_s"},
    Mapping{"sliding_mode.boundary_layer", "/controller/sliding_mode/boundary_layer_m_s"},
    Mapping{"sliding_mode.gain", "/controller/sliding_mode/gain_n"},
    Mapping{"sliding_mode.gain_mode", "/controller/sliding_mode/gain_n"},
    Mapping{"sliding_mode.switching", "/controller/sliding_mode/switching"},
    Mapping{"sliding_mode.surface", "/controller/sliding_mode/surface"},
    Mapping{"sliding_mode.uncertainty", "/controller/sliding_mode/uncertainty"},
    Mapping{"sliding_mode.uncertainty.inertia", "/controller/sliding_mode/uncertainty/inertia_kg"},
    Mapping{"sliding_mode.uncertainty.drag", "/controller/sliding_mode/uncertainty/drag_kg_per_m"},
    Mapping{"sliding_mode.uncertainty.net_buoyancy", "/controller/sliding_mode/uncertainty/net_buoyancy_n"},
    Mapping{"sliding_mode.uncertainty.disturbance", "/controller/sliding_mode/uncertainty/disturbance_n"},
    Mapping{"sliding_mode.uncertainty.inertia_max", "/controller/sliding_mode/uncertainty/inertia_max_kg"},
    Mapping{"sliding_mode.uncertainty.eta", "/controller/sliding_mode/uncertainty/eta_m_s2"},
    Mapping{"pid", "/controller/pid"},
    Mapping{"pid.kp", "/controller/pid/kp_n_per_m"},
    Mapping{"pid.ki", "/controller/pid/ki_n_per_m_s"},
    Mapping{"pid.kd", "/controller/pid/kd_n_s_per_m"},
    Mapping{"pid.tracking_gain", "/controller/pid/tracking_gain_per_s"},
    Mapping{"pid.anti_windup", "/controller/pid/anti_windup"},
    Mapping{"metrics.arrival_tolerance", "/metrics/arrival_tolerance_m"},
    Mapping{"metrics.steady_window", "/metrics/steady_window_s"},
    Mapping{"series_points", "/series_points"},
    Mapping{"runs", "/monte_carlo/runs"},
    Mapping{"threads", "/monte_carlo"},
    Mapping{"lanes", "/monte_carlo"},
    Mapping{"shard", "/monte_carlo/shard"},
    Mapping{"sampling", "/monte_carlo/sampling"},
    Mapping{"worst_by", "/monte_carlo/worst_by"},
    Mapping{"spread", "/monte_carlo/spread"},
    Mapping{"spread.inertia", "/monte_carlo/spread/inertia_fraction"},
    Mapping{"spread.drag", "/monte_carlo/spread/drag_fraction"},
    Mapping{"spread.net_buoyancy", "/monte_carlo/spread/net_buoyancy_n"},
    Mapping{"band_points", "/monte_carlo/band_points"},
};

std::string plant_pointer(ReturnCode code) {
  switch (code) {
    case ReturnCode::InertiaOutOfRange: return "/truth/inertia_kg";
    case ReturnCode::DragOutOfRange: return "/truth/drag_kg_per_m";
    case ReturnCode::ForceOutOfRange: return "/truth/net_buoyancy_n";
    default: return "/truth";
  }
}

std::string thrust_pointer(const ThrustForm& t, bool low) {
  if (t.actuator) return t.pointer + (low ? "/actuator_min_n" : "/actuator_max_n");
  return t.pointer + (low ? "/min_n" : "/max_n");
}

std::string reason(std::string_view field, ReturnCode code, const SimulationRequest& req, const Reference& ref) {
  const SimulationConfig& c = req.config;
  const SimulationGrid g = grid(ref, c);
  switch (code) {
    case ReturnCode::DisturbanceTooFast: {
      const bool sine = field == "disturbance.sine.frequency";
      const double f = sine ? c.disturbance.sine.frequency : c.disturbance.random.frequency_max;
      const double fastest = 1.0 / (kSimulationLimits.min_steps_per_period * g.plant_step);
      return format_number(f) + " Hz leaves " + format_number(1.0 / (f * g.plant_step)) + " plant steps of " +
             format_number(g.plant_step) + " s per period; at least " +
             format_number(kSimulationLimits.min_steps_per_period) + " are needed: at most " + format_number(fastest) +
             " Hz at this plant step, or a shorter plant_step_s";
    }
    case ReturnCode::SensorRateInvalid:
      return format_number(c.sensor.rate) + " Hz must be at most the controller rate " +
             format_number(c.controller_rate) + " Hz and divide it a whole number of times (0: a sample at every tick)";
    case ReturnCode::ActuatorOutOfRange:
      if (field == "actuator.max" || field == "actuator.min") {
        return "the actuator range [" + format_number(c.actuator.min) + ", " + format_number(c.actuator.max) +
               "] N must have its minimum below its maximum, both within " + format_number(kValidRange.force) + " N";
      }
      break;
    case ReturnCode::UncertaintyOutOfRange:
      if (field == "sliding_mode.uncertainty.inertia_max") {
        return format_number(c.sliding_mode.uncertainty.inertia_max) + " kg must be at least the nominal inertia " +
               format_number(c.nominal.inertia) + " kg";
      }
      break;
    case ReturnCode::HorizonOutOfRange:
      if (field == "settle_time") {
        return "the reference lasts " + format_number(ref.duration()) + " s: with settle_time_s " +
               format_number(c.settle_time) + " s the horizon must be above 0 and at most " +
               format_number(kSimulationLimits.max_horizon) + " s (or give horizon_s)";
      }
      break;
    case ReturnCode::DisturbanceOutOfRange:
      if (field == "disturbance.ramp_end") return "must not be before ramp_start_s";
      if (field == "disturbance.random.frequency_max") return "must be at least frequency_min_hz";
      break;
    default: break;
  }
  return message(code);
}

}  // namespace

std::string config_pointer(std::string_view field, ReturnCode code, const SimulationRequest& req) {
  const MissionRequest& m = req.mission;
  if (field == "plant") return plant_pointer(code);
  if (field == "nominal" || field == "designed") {
    return field_error(code, m.vehicle_form, m.thrust_form, m.model, m.constraints, m.thrust_form.pointer).field;
  }
  if (field == "reference") {
    if (!m.legs.empty()) return "/legs";
    return m.target_depth ? "/target_depth_m" : "/reference";
  }
  if (field == "actuator.min") return req.form.actuator_min ? "/actuator/min_n" : thrust_pointer(m.thrust_form, true);
  if (field == "actuator.max") {
    // min < max fails here: point at the end the request gave itself.
    if (req.form.actuator_max) return "/actuator/max_n";
    return req.form.actuator_min ? "/actuator/min_n" : thrust_pointer(m.thrust_form, false);
  }
  if (field == "horizon") {
    if (code == ReturnCode::TooManyPlantSteps && !req.form.horizon) return "/simulation/plant_step_s";
    return "/simulation/horizon_s";
  }
  for (const Mapping& p : kPointers) {
    if (p.core == field) return std::string(p.pointer);
  }
  return "";
}

FieldError config_error(std::string_view field, ReturnCode code, const SimulationRequest& req, const Reference& ref) {
  if (code == ReturnCode::TooManyPlantSteps) return cost_error(req, ref, 1, kSimulationLimits.max_plant_steps);
  if (field == "nominal" || field == "designed") {
    const MissionRequest& m = req.mission;
    return field_error(code, m.vehicle_form, m.thrust_form, m.model, m.constraints, m.thrust_form.pointer);
  }
  const std::string pointer = config_pointer(field, code, req);
  return {pointer, reason(field, code, req, ref), code};
}

}  // namespace heave::api
