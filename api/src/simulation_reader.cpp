// Reading a simulation request: the mission (the plan body) and the simulation settings, every field
// checked against the ranges of the core (kValidRange, kSimulationLimits) and the request limits; the
// relations between fields (a sensor rate dividing the controller rate, a disturbance slow enough for the
// plant step, ...) are the core's validate(), mapped back in simulation_fields.cpp.
#include <cmath>
#include <string>

#include "heave/api/limits.hpp"
#include "heave/api/simulation_codec.hpp"
#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;
const SimulationLimits& L = kSimulationLimits;
// The fastest disturbance any plant step resolves (min_steps_per_period steps of min_plant_step) [Hz]; the
// core refuses one too fast for the request's own plant step.
const double kFastestDisturbance = 1.0 / (L.min_steps_per_period * L.min_plant_step);

std::string reference_phrase(ReferenceChoice r) {
  return r == ReferenceChoice::Step ? "the step reference" : "the " + std::string(name(r)) + " reference";
}

void read_mission_part(ObjectReader& root, Endpoint endpoint, SimulationRequest& req) {
  MissionRequest& m = req.mission;
  const bool compare = endpoint == Endpoint::Compare;
  if (compare) {
    const std::string why = "compare flies the time-optimal plan, the fastest quintic and the fastest filtered "
                            "step of one rest-to-rest depth change";
    root.not_applicable("reference", why + ": there is no reference to choose");
    root.not_applicable("legs", why + ": give target_depth_m");
    root.not_applicable("arrive_by_s", why + ", each as fast as the thrust allows: no arrive-by time");
    root.not_applicable("max_speed_m_s", why + ", each as fast as the thrust allows: no speed limit");
  } else if (const auto r = root.choice("reference", Need::Optional, {"time_optimal", "quintic", "filtered_step", "step"})) {
    m.reference = *r == "quintic" ? ReferenceChoice::Quintic
                  : *r == "filtered_step" ? ReferenceChoice::FilteredStep
                  : *r == "step" ? ReferenceChoice::Step
                                 : ReferenceChoice::TimeOptimal;
  }
  const MissionRead mission = read_mission(root);
  m.start = read_start(root);
  if (!compare && root.has("legs")) {
    m.legs = read_legs(root);
    root.not_applicable("target_depth_m", "give target_depth_m (one depth change) or legs (a schedule), not both");
    root.not_applicable("arrive_by_s", "applies to one depth change (target_depth_m), not to legs");
  } else {
    m.target_depth = root.number("target_depth_m", Need::Required, {-R.depth}, {R.depth}, "m");
    if (!compare) m.arrive_by = root.number("arrive_by_s", Need::Optional, {0}, {R.duration}, "s");
  }
  // The baselines are rest-to-rest designs of one depth change at the designed thrust.
  if (m.reference != ReferenceChoice::TimeOptimal) {
    const std::string what = reference_phrase(m.reference);
    if (root.has("legs")) root.error("legs", what + " is one depth change: give target_depth_m, not legs", InputCode::NotApplicable);
    if (root.has("max_speed_m_s")) root.error("max_speed_m_s", "applies to the time_optimal reference only", InputCode::NotApplicable);
    if (root.has("arrive_by_s")) root.error("arrive_by_s", "applies to the time_optimal reference only", InputCode::NotApplicable);
  }
  if ((compare || m.reference != ReferenceChoice::TimeOptimal) && m.start.velocity != 0) {
    root.errors().push_back({"/start/velocity_m_s",
                             (compare ? std::string("compare") : reference_phrase(m.reference)) +
                                 " starts at rest: must be 0 (got " + format_number(m.start.velocity) + " m/s)",
                             InputCode::Range});
  }
  m.envelope = read_envelope(root, endpoint == Endpoint::MonteCarlo);
  read_energy(root, m.energy, !compare, false, "compare flies each reference at its fastest: the objective is time");
  if (m.energy.objective == Objective::Energy && (root.has("legs") || m.reference != ReferenceChoice::TimeOptimal)) {
    root.error("objective", "energy applies to the time_optimal reference of one depth change (target_depth_m)", InputCode::NotApplicable);
  }
  if (root.errors().empty()) check_mission(mission, root.errors());
  if (mission.model) m.model = *mission.model;
  if (mission.constraints) m.constraints = *mission.constraints;
  m.vehicle_form = mission.vehicle_form;
  m.thrust_form = mission.thrust_form;
}

void read_truth(ObjectReader& root, Endpoint endpoint, SimulationRequest& req) {
  HeaveModel& p = req.config.plant;
  p = req.mission.model;
  if (endpoint == Endpoint::MonteCarlo) {
    root.not_applicable("truth", "the Monte-Carlo draws the true plant of every run around the vehicle: set "
                                 "monte_carlo.spread");
    return;
  }
  std::optional<ObjectReader> t = root.object("truth", Need::Optional);
  if (!t) return;
  p.inertia = t->number("inertia_kg", Need::Optional, {R.inertia_min}, {R.inertia_max}, "kg").value_or(p.inertia);
  p.drag = t->number("drag_kg_per_m", Need::Optional, {R.drag_min}, {R.drag_max}, "kg/m").value_or(p.drag);
  p.net_buoyancy = t->number("net_buoyancy_n", Need::Optional, {-R.force}, {R.force}, "N").value_or(p.net_buoyancy);
  t->no_other_fields();
}

void read_actuator(ObjectReader& root, SimulationRequest& req) {
  ThrusterModel::Config& a = req.config.actuator;
  a = {req.mission.thrust_form.actuator_min, req.mission.thrust_form.actuator_max, 0.0, 0.0};
  std::optional<ObjectReader> r = root.object("actuator", Need::Optional);
  if (!r) return;
  req.form.actuator_min = r->has("min_n");
  req.form.actuator_max = r->has("max_n");
  a.min = r->number("min_n", Need::Optional, {-R.force}, {R.force}, "N").value_or(a.min);
  a.max = r->number("max_n", Need::Optional, {-R.force}, {R.force}, "N").value_or(a.max);
  a.time_constant = r->number("time_constant_s", Need::Optional, {0}, {L.max_horizon}, "s").value_or(0.0);
  a.rate_limit = r->number("rate_limit_n_per_s", Need::Optional, {0}, Bound::none_high(), "N/s").value_or(0.0);
  r->no_other_fields();
}

void read_disturbance(ObjectReader& root, SimulationRequest& req) {
  DisturbanceModel::Config& d = req.config.disturbance;
  std::optional<ObjectReader> r = root.object("disturbance", Need::Optional);
  if (!r) return;
  d.constant = r->number("constant_n", Need::Optional, {-R.force}, {R.force}, "N").value_or(0.0);
  d.buoyancy_loss = r->number("buoyancy_loss_n", Need::Optional, {-R.force}, {R.force}, "N").value_or(0.0);
  d.ramp_start = r->number("ramp_start_s", Need::Optional, {0}, {L.max_horizon}, "s").value_or(0.0);
  d.ramp_end = r->number("ramp_end_s", Need::Optional, {0}, {L.max_horizon}, "s").value_or(d.ramp_start);
  if (std::optional<ObjectReader> s = r->object("sine", Need::Optional)) {
    d.sine.amplitude = s->number("amplitude_n", Need::Optional, {0}, {R.force}, "N").value_or(0.0);
    d.sine.frequency = s->number("frequency_hz", Need::Optional, {0}, {kFastestDisturbance}, "Hz").value_or(0.0);
    d.sine.phase = s->number("phase_rad", Need::Optional, {-1e3}, {1e3}, "rad").value_or(0.0);
    s->no_other_fields();
  }
  if (std::optional<ObjectReader> n = r->object("random", Need::Optional)) {
    DisturbanceModel::RandomBand& b = d.random;
    b.rms = n->number("rms_n", Need::Optional, {0}, {R.force}, "N").value_or(0.0);
    b.frequency_min = n->number("frequency_min_hz", Need::Optional, {0}, {kFastestDisturbance}, "Hz").value_or(b.frequency_min);
    b.frequency_max = n->number("frequency_max_hz", Need::Optional, {0}, {kFastestDisturbance}, "Hz").value_or(b.frequency_max);
    b.components = static_cast<int>(
        n->integer("components", Need::Optional, 1, L.max_disturbance_components).value_or(b.components));
    b.seed = n->seed("seed", Need::Optional).value_or(b.seed);
    n->no_other_fields();
  }
  r->no_other_fields();
}

void read_sensing(ObjectReader& root, SimulationRequest& req) {
  DepthSensor::Config& s = req.config.sensor;
  if (std::optional<ObjectReader> r = root.object("sensor", Need::Optional)) {
    s.rate = r->number("rate_hz", Need::Optional, {0}, {L.max_controller_rate}, "Hz").value_or(0.0);
    s.noise = r->number("noise_m", Need::Optional, {0}, {R.depth}, "m").value_or(0.0);
    s.bias = r->number("bias_m", Need::Optional, {-R.depth}, {R.depth}, "m").value_or(0.0);
    s.seed = r->seed("seed", Need::Optional).value_or(s.seed);
    r->no_other_fields();
  }
  VelocityEstimator::Config& e = req.config.estimator;
  if (std::optional<ObjectReader> r = root.object("estimator", Need::Optional)) {
    using K = VelocityEstimator::Kind;
    const auto kind = r->choice("kind", Need::Optional, {"observer", "difference_filter", "true_velocity"});
    if (kind) e.kind = *kind == "difference_filter" ? K::DifferenceFilter : *kind == "true_velocity" ? K::TrueVelocity : K::Observer;
    if (e.kind == K::TrueVelocity) {
      r->not_applicable("bandwidth_rad_s", "applies to the observer and the difference_filter only");
    } else {
      e.bandwidth = r->number("bandwidth_rad_s", Need::Optional, Bound::above(0), {1e9}, "rad/s").value_or(e.bandwidth);
    }
    r->no_other_fields();
  }
}

void read_timing(ObjectReader& root, SimulationRequest& req) {
  SimulationConfig& c = req.config;
  if (std::optional<ObjectReader> r = root.object("simulation", Need::Optional)) {
    const auto horizon = r->number("horizon_s", Need::Optional, Bound::above(0), {L.max_horizon}, "s");
    req.form.horizon = r->has("horizon_s");
    if (horizon) c.horizon = *horizon;
    if (req.form.horizon) {
      r->not_applicable("settle_time_s", "applies only without horizon_s (the horizon is then the reference's "
                                         "duration plus settle_time_s)");
    } else {
      c.settle_time = r->number("settle_time_s", Need::Optional, {0}, {L.max_settle_time}, "s").value_or(c.settle_time);
    }
    c.plant_step = r->number("plant_step_s", Need::Optional, {L.min_plant_step}, {L.max_plant_step}, "s").value_or(c.plant_step);
    c.controller_rate =
        r->number("controller_rate_hz", Need::Optional, Bound::above(0), {L.max_controller_rate}, "Hz").value_or(c.controller_rate);
    c.sync_to_reference = r->boolean("sync_to_reference", Need::Optional).value_or(false);
    r->no_other_fields();
  }
  if (std::optional<ObjectReader> r = root.object("initial", Need::Optional)) {
    req.form.has_initial = true;
    req.form.initial_depth = r->number("depth_m", Need::Optional, {-R.depth}, {R.depth}, "m");
    req.form.initial_velocity = r->number("velocity_m_s", Need::Optional, {-R.velocity}, {R.velocity}, "m/s");
    r->no_other_fields();
  }
  if (std::optional<ObjectReader> r = root.object("metrics", Need::Optional)) {
    MetricsConfig& m = c.metrics;
    m.arrival_tolerance = r->number("arrival_tolerance_m", Need::Optional, Bound::above(0), {R.depth}, "m").value_or(m.arrival_tolerance);
    m.steady_window = r->number("steady_window_s", Need::Optional, {0}, {L.max_horizon}, "s").value_or(m.steady_window);
    r->no_other_fields();
  }
  c.series_points = read_point_count(root, "series_points", kDefaultSeriesPoints, kMaxSeriesPoints,
                                     "the series includes the start and the end");
}

}  // namespace

std::string_view name(ReferenceChoice r) {
  switch (r) {
    case ReferenceChoice::TimeOptimal: return "time_optimal";
    case ReferenceChoice::Quintic: return "quintic";
    case ReferenceChoice::FilteredStep: return "filtered_step";
    case ReferenceChoice::Step: return "step";
  }
  return "unknown";
}

void read_simulation(ObjectReader& root, Endpoint endpoint, SimulationRequest& req) {
  read_mission_part(root, endpoint, req);
  req.config.nominal = req.mission.model;
  read_truth(root, endpoint, req);
  read_actuator(root, req);
  req.config.power = req.mission.energy.power;
  if (root.errors().empty()) {
    check_power_range(req.mission.energy, req.mission.constraints.thrust, "the designed thrust range", root.errors());
  }
  if (root.errors().empty()) {
    check_power_range(req.mission.energy, {req.config.actuator.min, req.config.actuator.max}, "the actuator range",
                      root.errors());
  }
  read_disturbance(root, req);
  read_sensing(root, req);
  read_controller(root, req);
  read_timing(root, req);
  if (root.errors().empty()) resolve_controller(req);
}

}  // namespace heave::api
