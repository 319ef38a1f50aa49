// From a read simulation request to the core's inputs and back: the reference it asks for, the core's
// ConfigCheck fields (dotted paths of SimulationConfig and MonteCarloConfig) mapped to the JSON pointers
// of the request, messages with the request's own numbers, and the cost bounds of limits.hpp.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "heave/api/limits.hpp"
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
    Mapping{"sampling", "/monte_carlo/sampling"},
    Mapping{"worst_by", "/monte_carlo/worst_by"},
    Mapping{"spread", "/monte_carlo/spread"},
    Mapping{"spread.inertia", "/monte_carlo/spread/inertia_fraction"},
    Mapping{"spread.drag", "/monte_carlo/spread/drag_fraction"},
    Mapping{"spread.net_buoyancy", "/monte_carlo/spread/net_buoyancy_n"},
    Mapping{"band_points", "/monte_carlo/band_points"},
};

// A count for a message: 3 significant digits, "3.2e8" rather than "3.2e+08".
std::string count_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  std::string s(buf);
  if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, s[e + 2] == '0' ? 2 : 1);
  return s;
}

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

void resolve_initial(SimulationRequest& req, const Reference& reference) {
  SimulationConfig& c = req.config;
  c.start_at_reference = !req.form.has_initial;
  if (c.start_at_reference) return;
  c.initial.depth = req.form.initial_depth.value_or(reference.start_depth());
  c.initial.velocity = req.form.initial_velocity.value_or(reference.at(0.0).velocity);
}

std::variant<Reference, FieldError> make_reference(SimulationRequest& req) {
  const MissionRequest& m = req.mission;
  const auto design_error = [&](ReturnCode code) {
    return field_error(code, m.vehicle_form, m.thrust_form, m.model, m.constraints, "/target_depth_m");
  };
  std::optional<Reference> ref;
  switch (m.reference) {
    case ReferenceChoice::TimeOptimal:
      if (!m.legs.empty()) {
        ScheduleRequest s{.model = m.model, .constraints = m.constraints, .start = m.start, .legs = m.legs,
                          .samples = 0, .vehicle_form = m.vehicle_form, .thrust_form = m.thrust_form};
        auto schedule = make_schedule(s);
        if (auto* e = std::get_if<FieldError>(&schedule)) return *e;
        ref = Reference(std::get<Schedule>(schedule));
      } else {
        PlanRequest p{.model = m.model, .constraints = m.constraints, .start = m.start, .target_depth = *m.target_depth,
                      .arrive_by = m.arrive_by, .samples = 0, .vehicle_form = m.vehicle_form, .thrust_form = m.thrust_form};
        auto plan = make_plan(p);
        if (auto* e = std::get_if<FieldError>(&plan)) return *e;
        ref = Reference(std::get<Plan>(plan));
      }
      break;
    case ReferenceChoice::Quintic: {
      const QuinticDesign q = fastest_quintic(m.model, m.constraints.thrust, m.start.depth, *m.target_depth);
      if (!q.ok()) return design_error(q.code);
      ref = Reference(q.reference);
      break;
    }
    case ReferenceChoice::FilteredStep: {
      const FilteredStepDesign f = fastest_filtered_step(m.model, m.constraints.thrust, m.start.depth, *m.target_depth,
                                                         req.config.metrics.arrival_tolerance);
      if (!f.ok()) return design_error(f.code);
      ref = Reference(f.reference);
      break;
    }
    case ReferenceChoice::Step: ref = Reference(StepReference{m.start.depth, *m.target_depth}); break;
  }
  resolve_initial(req, *ref);
  return std::move(*ref);
}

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
  return {pointer, reason(field, code, req, ref), std::string(name(code))};
}

FieldError cost_error(const SimulationRequest& req, const Reference& ref, std::int64_t runs, std::int64_t limit,
                      const std::string& run) {
  const SimulationConfig& c = req.config;
  const SimulationGrid g = grid(ref, c);
  const double total = static_cast<double>(g.plant_steps) * static_cast<double>(runs);
  std::string why = "horizon " + format_number(g.horizon) + " s";
  if (!req.form.horizon) {
    why += ": the reference's " + format_number(ref.duration()) + " s plus settle_time_s " + format_number(c.settle_time) + " s";
  }
  why += " / plant step " + format_number(g.plant_step) + " s";
  std::string text = run.empty() ? "this request" : run;
  if (runs > 1) {
    text += " needs " + count_text(total) + " plant steps (runs x horizon / plant step: " + std::to_string(runs) +
            " runs x " + count_text(static_cast<double>(g.plant_steps)) + " steps, " + why + "); the limit is " +
            count_text(static_cast<double>(limit)) + ": fewer runs, a shorter horizon or a longer plant_step_s";
    return {"/monte_carlo/runs", text, std::string(name(ReturnCode::MonteCarloTooExpensive))};
  }
  text += " needs " + count_text(total) + " plant steps (" + why + "); the limit is " +
          count_text(static_cast<double>(limit)) + " per simulation: a shorter horizon, a longer plant_step_s or a "
          "lower controller_rate_hz";
  return {req.form.horizon ? "/simulation/horizon_s" : "/simulation/plant_step_s", text,
          std::string(name(ReturnCode::TooManyPlantSteps))};
}

std::optional<FieldError> check_run(const SimulationRequest& req, const Reference& ref, const std::string& run) {
  if (const ConfigCheck k = validate(ref, req.config); !k.ok()) {
    FieldError e = k.code == ReturnCode::TooManyPlantSteps
                       ? cost_error(req, ref, 1, kSimulationLimits.max_plant_steps, run)
                       : config_error(k.field, k.code, req, ref);
    if (!run.empty() && k.code != ReturnCode::TooManyPlantSteps) e.message = run + ": " + e.message;
    return e;
  }
  if (grid(ref, req.config).plant_steps > kMaxPlantStepsPerRun) return cost_error(req, ref, 1, kMaxPlantStepsPerRun, run);
  return std::nullopt;
}

bool finite(const Metrics& m) {
  for (const double v : {m.reference_duration, m.overshoot, m.max_error, m.rms_error, m.steady_state_error,
                         m.max_sliding, m.time_saturated, m.chattering, m.thrust_impulse, m.thrust_squared,
                         m.max_velocity_estimate_error}) {
    if (!std::isfinite(v)) return false;
  }
  return !m.arrived || std::isfinite(m.arrival_time);
}

bool finite(const SlidingModeReport& s) {
  for (const double v : {s.gain_required, s.gain_max, s.error_bound, s.feedforward_min, s.feedforward_max,
                         s.margin_low, s.margin_high}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool finite(const SimulationResult& r) {
  if (!finite(r.metrics) || !finite(r.sliding_mode) || !std::isfinite(r.disturbance_bound)) return false;
  const TimeSeries& t = r.series;
  for (const std::vector<double>* col : {&t.time, &t.depth, &t.reference_depth, &t.velocity, &t.reference_velocity,
                                         &t.thrust_command, &t.thrust_applied, &t.error, &t.sliding, &t.measured_depth,
                                         &t.estimated_velocity}) {
    for (const double v : *col) {
      if (!std::isfinite(v)) return false;
    }
  }
  return true;
}

FieldError diverged_error(const SimulationRequest& req) {
  const SimulationConfig& c = req.config;
  const HeaveModel& p = c.plant;
  const double force = std::max(std::abs(c.actuator.max - p.net_buoyancy), std::abs(c.actuator.min - p.net_buoyancy)) +
                       DisturbanceModel(c.disturbance).bound();
  const double speed = std::sqrt(force / p.drag);  // terminal speed under the largest net force
  const double rate = p.drag * speed / p.inertia;  // the drag's linearised rate there [1/s]
  return {"/simulation/plant_step_s",
          "the simulation diverged (its state became non-finite): drag over inertia b v/a reaches " +
              format_number(rate) + " 1/s at the terminal speed " + format_number(speed) +
              " m/s under the actuator's largest net force, and the explicit integration needs plant_step_s well "
              "below 1.4 a/(b v) = " + format_number(1.4 / rate) + " s (the observer's prediction likewise needs "
              "the controller period below it): shorten plant_step_s, raise controller_rate_hz, or choose another "
              "estimator",
          "simulation_diverged"};
}

}  // namespace heave::api
