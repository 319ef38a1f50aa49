// Writers of the simulation endpoints: a run's metrics, sliding-mode report, grid and series, the
// reference it flew, and the request document a run can be replayed from (mission and settings with
// every default resolved).
#include <cmath>

#include "heave/api/simulation_codec.hpp"

namespace heave::api {
namespace {

void write_range(JsonWriter& w, const ThrustLimits& t) {
  w.begin_object().field("min_n", t.min).field("max_n", t.max).end_object();
}

}  // namespace

void write_model(JsonWriter& w, const HeaveModel& m) {
  w.begin_object();
  w.field("inertia_kg", m.inertia).field("drag_kg_per_m", m.drag).field("net_buoyancy_n", m.net_buoyancy);
  w.end_object();
}

void write_metrics(JsonWriter& w, const Metrics& m) {
  w.begin_object();
  w.field("arrived", m.arrived);
  if (m.arrived) w.field("arrival_time_s", m.arrival_time);
  w.field("reference_duration_s", m.reference_duration);
  w.field("overshoot_m", m.overshoot).field("max_error_m", m.max_error).field("rms_error_m", m.rms_error);
  w.field("steady_state_error_m", m.steady_state_error).field("max_sliding_m_s", m.max_sliding);
  w.field("time_saturated_s", m.time_saturated).field("chattering_n_per_s", m.chattering);
  w.field("thrust_impulse_n_s", m.thrust_impulse).field("thrust_squared_n2_s", m.thrust_squared);
  w.field("max_velocity_estimate_error_m_s", m.max_velocity_estimate_error);
  w.field("shallowest_depth_m", m.shallowest_depth).field("deepest_depth_m", m.deepest_depth);
  if (m.energy_wh) w.field("energy_wh", *m.energy_wh);
  w.end_object();
}

void write_sliding_mode(JsonWriter& w, const SlidingModeReport& r, const std::function<void(JsonWriter&)>& more) {
  w.begin_object();
  w.field("gain_required_n", r.gain_required).field("gain_max_n", r.gain_max).field("error_bound_m", r.error_bound);
  w.field("feedforward_min_n", r.feedforward_min).field("feedforward_max_n", r.feedforward_max);
  w.field("margin_low_n", r.margin_low).field("margin_high_n", r.margin_high);
  w.field("margin_covers_gain", r.margin_covers_gain).field("gain_covers_bounds", r.gain_covers_bounds);
  w.field("bounds_cover_truth", r.bounds_cover_truth).field("starts_in_layer", r.starts_in_layer);
  w.field("sampling_fast_enough", r.sampling_fast_enough);
  w.field("sensing_exact", r.sensing_exact).field("actuator_ideal", r.actuator_ideal);
  w.field("command_within_actuator", r.command_within_actuator);
  w.field("guarantee_applies", r.guarantee_applies).field("bound_held", r.bound_held);
  if (more) more(w);
  w.end_object();
}

void write_grid(JsonWriter& w, const SimulationResult& r) {
  const SimulationGrid& g = r.grid;
  w.begin_object();
  w.field("horizon_s", g.horizon).field("controller_period_s", g.controller_period);
  w.field("controller_ticks", static_cast<long long>(g.controller_ticks));
  w.field("steps_per_tick", static_cast<long long>(g.steps_per_tick)).field("plant_step_s", g.plant_step);
  w.field("plant_steps", static_cast<long long>(g.plant_steps));
  w.field("ticks_per_sample", static_cast<long long>(g.ticks_per_sample));
  w.field("plant_steps_taken", static_cast<long long>(r.plant_steps));
  w.field("controller_ticks_taken", static_cast<long long>(r.controller_ticks));
  w.end_object();
}

void write_series(JsonWriter& w, const TimeSeries& s) {
  w.begin_object();
  w.field("count", s.size());
  w.key("time_s").numbers(s.time);
  w.key("depth_m").numbers(s.depth);
  w.key("reference_depth_m").numbers(s.reference_depth);
  w.key("velocity_m_s").numbers(s.velocity);
  w.key("reference_velocity_m_s").numbers(s.reference_velocity);
  w.key("thrust_command_n").numbers(s.thrust_command);
  w.key("thrust_applied_n").numbers(s.thrust_applied);
  w.key("error_m").numbers(s.error);
  w.key("sliding_m_s").numbers(s.sliding);
  w.key("measured_depth_m").numbers(s.measured_depth);
  w.key("estimated_velocity_m_s").numbers(s.estimated_velocity);
  w.end_object();
}

void write_reference(JsonWriter& w, ReferenceChoice kind, const Reference& ref, const SimulationRequest& req) {
  w.begin_object();
  w.field("kind", name(kind)).field("duration_s", ref.duration());
  w.field("start_depth_m", ref.start_depth()).field("target_depth_m", ref.target_depth());
  w.field("peak_speed_m_s", ref.peak_speed()).field("peak_acceleration_m_s2", ref.peak_acceleration());
  w.key("designed_thrust");
  write_range(w, req.mission.constraints.thrust);
  w.key("feedforward_thrust");
  write_range(w, ref.feedforward_range(req.config.nominal));
  if (const Plan* p = ref.plan()) {
    w.key("plan");
    write_plan(w, *p, req.mission.energy.power ? &*req.mission.energy.power : nullptr);
  } else if (const Schedule* s = ref.schedule()) {
    w.key("schedule");
    write_schedule(w, *s, req.mission.energy.power ? &*req.mission.energy.power : nullptr);
  } else if (const FilteredStepReference* f = ref.filtered_step()) {
    w.field("natural_frequency_rad_s", f->natural_frequency);
    w.field("tolerance_m", req.config.metrics.arrival_tolerance);
  }
  w.end_object();
}

void write_run_fields(JsonWriter& w, const SimulationResult& r, const std::function<void(JsonWriter&)>& more_sliding_mode) {
  w.key("metrics");
  write_metrics(w, r.metrics);
  if (r.sliding_mode.valid) {
    w.key("sliding_mode");
    write_sliding_mode(w, r.sliding_mode, more_sliding_mode);
  }
  w.key("grid");
  write_grid(w, r);
  w.field("disturbance_bound_n", r.disturbance_bound);
  if (r.series.size() > 0) {
    w.key("series");
    write_series(w, r.series);
  }
}

void write_mission_fields(JsonWriter& w, const MissionRequest& m, bool with_reference) {
  w.key("vehicle");
  write_model(w, m.model);
  w.key("thrust");
  write_range(w, m.constraints.thrust);
  w.key("start").begin_object().field("depth_m", m.start.depth).field("velocity_m_s", m.start.velocity).end_object();
  if (!m.legs.empty()) {
    w.key("legs").begin_array();
    for (const Leg& leg : m.legs) w.begin_object().field("target_depth_m", leg.target_depth).field("dwell_s", leg.dwell).end_object();
    w.end_array();
  } else if (m.target_depth) {
    w.field("target_depth_m", *m.target_depth);
  }
  if (std::isfinite(m.constraints.max_speed)) w.field("max_speed_m_s", m.constraints.max_speed);
  if (m.arrive_by) w.field("arrive_by_s", *m.arrive_by);
  if (with_reference) w.field("reference", name(m.reference));
  if (m.envelope) write_envelope_fields(w, *m.envelope);
  write_power_request(w, m.energy);
}

void write_settings_fields(JsonWriter& w, const SimulationConfig& c, const SettingsForm& form, bool with_truth) {
  if (with_truth) {
    w.key("truth");
    write_model(w, c.plant);
  }
  const ThrusterModel::Config& a = c.actuator;
  w.key("actuator").begin_object();
  w.field("min_n", a.min).field("max_n", a.max).field("time_constant_s", a.time_constant).field("rate_limit_n_per_s", a.rate_limit);
  w.end_object();
  const DisturbanceModel::Config& d = c.disturbance;
  w.key("disturbance").begin_object();
  w.field("constant_n", d.constant).field("buoyancy_loss_n", d.buoyancy_loss);
  w.field("ramp_start_s", d.ramp_start).field("ramp_end_s", d.ramp_end);
  w.key("sine").begin_object();
  w.field("amplitude_n", d.sine.amplitude).field("frequency_hz", d.sine.frequency).field("phase_rad", d.sine.phase);
  w.end_object();
  w.key("random").begin_object();
  w.field("rms_n", d.random.rms).field("frequency_min_hz", d.random.frequency_min);
  w.field("frequency_max_hz", d.random.frequency_max).field("components", d.random.components);
  w.field("seed", d.random.seed);
  w.end_object();
  w.end_object();
  const DepthSensor::Config& s = c.sensor;
  w.key("sensor").begin_object();
  w.field("rate_hz", s.rate).field("noise_m", s.noise).field("bias_m", s.bias).field("seed", s.seed);
  w.end_object();
  w.key("estimator").begin_object().field("kind", name(c.estimator.kind));
  if (c.estimator.kind != VelocityEstimator::Kind::TrueVelocity) w.field("bandwidth_rad_s", c.estimator.bandwidth);
  w.end_object();
  w.key("controller");
  write_controller(w, c, form);
  w.key("simulation").begin_object();
  if (form.horizon) {
    w.field("horizon_s", c.horizon);
  } else {
    w.field("settle_time_s", c.settle_time);
  }
  w.field("plant_step_s", c.plant_step).field("controller_rate_hz", c.controller_rate);
  w.field("sync_to_reference", c.sync_to_reference);
  w.end_object();
  if (!c.start_at_reference) {
    w.key("initial").begin_object().field("depth_m", c.initial.depth).field("velocity_m_s", c.initial.velocity).end_object();
  }
  w.key("metrics").begin_object();
  w.field("arrival_tolerance_m", c.metrics.arrival_tolerance).field("steady_window_s", c.metrics.steady_window);
  w.end_object();
  w.field("series_points", static_cast<long long>(c.series_points));
}

}  // namespace heave::api
