#include "heave/api/plan_codec.hpp"

#include <cmath>

#include "heave/api/limits.hpp"
#include "heave/least_energy.hpp"
#include "heave/limits.hpp"

namespace heave::api {
namespace {

using Need = ObjectReader::Need;
const ValidRange& R = kValidRange;

int read_samples(ObjectReader& root) {
  return static_cast<int>(
      read_point_count(root, "samples", kDefaultSamples, kMaxSamples, "the samples include the start and the arrival"));
}

void write_energy_fields(JsonWriter& w, const Energy& e) {
  w.field("energy_thrust_impulse_n_s", e.thrust_impulse).field("energy_thrust_squared_n2_s", e.thrust_squared);
}

void write_direction(JsonWriter& w, const DirectionCapability& d) {
  w.begin_object();
  w.field("net_force_n", d.net_force).field("braking_force_n", d.braking_force);
  w.field("terminal_speed_m_s", d.terminal_speed);
  w.field("speed_limit_binds", std::isfinite(d.cruise_speed));
  if (std::isfinite(d.cruise_speed)) {
    w.field("cruise_speed_m_s", d.cruise_speed).field("cruise_thrust_n", d.cruise_thrust);
    w.field("cruise_threshold_m", d.cruise_threshold);
  }
  w.end_object();
}

}  // namespace

MissionRead read_mission(ObjectReader& root) {
  MissionRead m;
  m.model = read_vehicle(root, m.vehicle_form);
  const std::optional<ThrustLimits> thrust = read_thrust(root, m.thrust_form);
  const std::optional<double> vm = read_speed_limit(root);
  if (thrust && (vm || !root.has("max_speed_m_s"))) m.constraints = Constraints{*thrust, vm.value_or(kInfinity)};
  return m;
}

void check_mission(const MissionRead& m, std::vector<FieldError>& errors) {
  if (!m.model || !m.constraints) return;
  const ReturnCode c = TimeOptimalPlanner(*m.model, *m.constraints).status();
  if (c != ReturnCode::Ok) {
    errors.push_back(field_error(c, m.vehicle_form, m.thrust_form, *m.model, *m.constraints, "/max_speed_m_s"));
  }
}

// Copies what read_mission() read, once check_mission() found nothing wrong with it, into a request.
template <class Request>
void take_mission(const MissionRead& m, Request& req) {
  req.model = *m.model;
  req.constraints = *m.constraints;
  req.vehicle_form = m.vehicle_form;
  req.thrust_form = m.thrust_form;
}

std::variant<PlanRequest, Problem> read_plan_request(const Json& doc) {
  std::vector<FieldError> errors;
  ObjectReader root(&doc, "", errors);
  PlanRequest req;
  const MissionRead mission = read_mission(root);
  req.start = read_start(root);
  const auto target = root.number("target_depth_m", Need::Required, {-R.depth}, {R.depth}, "m");
  req.arrive_by = root.number("arrive_by_s", Need::Optional, {0}, {R.duration}, "s");
  req.samples = read_samples(root);
  req.envelope = read_envelope(root, false);
  read_energy(root, req.energy, true, true);
  root.no_other_fields();
  if (errors.empty()) check_mission(mission, errors);
  if (errors.empty()) check_power_range(req.energy, mission.constraints->thrust, "the designed thrust range", errors);
  if (!errors.empty()) return Problem::invalid(std::move(errors));
  take_mission(mission, req);
  req.target_depth = *target;
  return req;
}

std::variant<ScheduleRequest, Problem> read_schedule_request(const Json& doc) {
  std::vector<FieldError> errors;
  ObjectReader root(&doc, "", errors);
  ScheduleRequest req;
  const MissionRead mission = read_mission(root);
  req.start = read_start(root);
  req.legs = read_legs(root);
  req.samples = read_samples(root);
  req.envelope = read_envelope(root, false);
  read_energy(root, req.energy, false, true, "applies to /plan (one depth change): a schedule is planned for time");
  root.no_other_fields();
  if (errors.empty()) check_mission(mission, errors);
  if (errors.empty()) check_power_range(req.energy, mission.constraints->thrust, "the designed thrust range", errors);
  if (!errors.empty()) return Problem::invalid(std::move(errors));
  take_mission(mission, req);
  return req;
}

std::vector<Leg> read_legs(ObjectReader& root) {
  std::vector<Leg> out;
  if (const Json* legs = root.array("legs", Need::Required, static_cast<std::size_t>(R.max_legs))) {
    if (legs->empty()) root.error("legs", "needs at least one leg", InputCode::Size);
    for (std::size_t i = 0; i < legs->size(); ++i) {
      ObjectReader leg(&(*legs)[i], json_pointer(root.pointer_of("legs"), i), root.errors());
      if (!leg.is_object()) continue;
      const auto target = leg.number("target_depth_m", Need::Required, {-R.depth}, {R.depth}, "m");
      const auto dwell = leg.number("dwell_s", Need::Optional, {0}, {R.duration}, "s");
      const auto max_speed = leg.number("max_speed_m_s", Need::Optional, Bound::above(0), {R.velocity}, "m/s");
      const auto arrive_by = leg.number("arrive_by_s", Need::Optional, {0}, {R.duration}, "s");
      leg.no_other_fields();
      if (target) out.push_back({*target, dwell.value_or(0.0), max_speed, arrive_by});
    }
  }
  return out;
}

std::variant<Plan, FieldError> make_plan(const PlanRequest& r) {
  std::optional<Plan> fastest;
  return make_plan_and_fastest(r, fastest);
}

std::variant<Plan, FieldError> make_plan_and_fastest(const PlanRequest& r, std::optional<Plan>& fastest) {
  const TimeOptimalPlanner planner(r.model, r.constraints);
  PlanResult res;
  if (r.energy.objective == Objective::Energy && r.energy.power) {
    // The search keeps to the envelope (the answer is then checked below like any plan: if the
    // time-optimal plan leaves, so does every candidate, and the refusal is the usual one).
    LeastEnergyResult least = plan_least_energy(planner, *r.energy.power, r.start, r.target_depth, r.arrive_by,
                                                r.envelope ? &r.envelope->envelope : nullptr);
    res.code = least.code;
    res.plan = std::move(least.plan);
    if (least.ok()) fastest = least.time_optimal;
  } else {
    res = r.arrive_by ? planner.plan_arrive_by(r.start, r.target_depth, *r.arrive_by)
                      : planner.plan(r.start, r.target_depth);
  }
  if (res.ok() && r.envelope) {
    if (auto e = envelope_error(r.envelope->envelope, res.plan, "/target_depth_m")) return *e;
  }
  if (res.ok()) return std::move(res.plan);
  FieldError e = field_error(res.code, r.vehicle_form, r.thrust_form, r.model, r.constraints, "/target_depth_m");
  if (res.code == ReturnCode::DeadlineTooShort) {
    const double t_min = planner.plan(r.start, r.target_depth).plan.duration();
    e.field = "/arrive_by_s";
    // Round-trip digits: the deadline may be short by less than the usual ten digits show.
    e.message = format_exact(*r.arrive_by) + " s is shorter than the minimum time " + format_exact(t_min) +
                " s of this depth change";
  } else if (res.code == ReturnCode::DurationTooLong) {
    // Blame the speed limit when the move would fit without it.
    const bool limited = r.constraints.max_speed != kInfinity &&
                         TimeOptimalPlanner(r.model, {r.constraints.thrust}).plan(r.start, r.target_depth).ok();
    if (limited) e.field = "/max_speed_m_s";
    const double t = res.plan.duration();
    e.message = "the plan would take " + (std::isfinite(t) ? format_number(t) + " s" : std::string("forever")) +
                (limited ? " at the speed limit of " + format_number(r.constraints.max_speed) + " m/s" : "") +
                ", longer than the limit of " + format_number(kValidRange.duration) + " s on a plan's duration";
  }
  return e;
}

std::variant<Schedule, FieldError> make_schedule(const ScheduleRequest& r) {
  const TimeOptimalPlanner planner(r.model, r.constraints);
  ScheduleResult res = plan_schedule(planner, r.start, r.legs);
  if (res.ok() && r.envelope) {
    if (auto e = envelope_error(r.envelope->envelope, res.schedule)) return *e;
  }
  if (res.ok()) return std::move(res.schedule);
  const std::string leg = json_pointer("/legs", res.failed_leg);
  const auto leg_field = [&](LegField f) {
    switch (f) {
      case LegField::Dwell: return leg + "/dwell_s";
      case LegField::MaxSpeed: return leg + "/max_speed_m_s";
      case LegField::ArriveBy: return leg + "/arrive_by_s";
      case LegField::TargetDepth: break;
    }
    return leg + "/target_depth_m";
  };
  FieldError e =
      field_error(res.code, r.vehicle_form, r.thrust_form, r.model, r.constraints, leg_field(res.failed_field));
  if (res.failed_leg >= r.legs.size()) return e;  // a code about the planner or the list as a whole
  const Leg& failed = r.legs[res.failed_leg];
  const double start_s = res.schedule.duration();  // the failed leg starts where the planned ones end
  if (res.code == ReturnCode::DeadlineTooShort) {
    // Round-trip digits: the deadline may be short by less than the usual ten digits show.
    e.message = "cannot arrive by " + format_exact(*failed.arrive_by) + " s: the leg starts at " +
                format_exact(start_s) + " s and its minimum time is " + format_exact(res.failed_at - start_s) +
                " s, so it arrives at " + format_exact(res.failed_at) + " s at the earliest";
  } else if (res.code == ReturnCode::DurationTooLong) {
    const bool in_dwell = res.failed_field == LegField::Dwell;
    // A move too slow under a speed limit blames the limit (the leg's own or the request's) when it
    // would fit without one.
    const double limit = failed.max_speed.value_or(r.constraints.max_speed);
    const State from = res.failed_leg == 0 ? r.start : State{r.legs[res.failed_leg - 1].target_depth, 0.0};
    const PlanResult unlimited = TimeOptimalPlanner(r.model, {r.constraints.thrust}).plan(from, failed.target_depth);
    const bool limited = !in_dwell && limit != kInfinity && unlimited.ok() &&
                         start_s + unlimited.plan.duration() <= kValidRange.duration;
    if (limited) e.field = failed.max_speed ? leg + "/max_speed_m_s" : "/max_speed_m_s";
    e.message = "the schedule would reach " + format_number(res.failed_at) + " s " +
                (in_dwell ? "in this leg's dwell" : "on this leg's move") +
                (limited ? " at the speed limit of " + format_number(limit) + " m/s" : "") + ", beyond the limit of " +
                format_number(kValidRange.duration) + " s on a schedule's duration";
  }
  return e;
}

void write_plan(JsonWriter& w, const Plan& plan, const PowerModel* power) {
  w.begin_object();
  w.field("duration_s", plan.duration());
  w.field("kind", name(plan.kind()));
  w.key("switch_times_s").numbers(plan.switch_times());
  w.field("peak_speed_m_s", plan.peak_speed());
  if (std::isfinite(plan.speed_limit())) w.field("speed_limit_m_s", plan.speed_limit());
  write_energy_fields(w, plan.energy());
  if (power) w.field("energy_wh", energy_wh(*power, plan));
  w.key("start")
      .begin_object()
      .field("depth_m", plan.start().depth)
      .field("velocity_m_s", plan.start().velocity)
      .end_object();
  w.field("target_depth_m", plan.target_depth());
  w.key("phases").begin_array();
  for (const Phase& p : plan.phases()) {
    w.begin_object();
    w.field("kind", name(p.kind)).field("start_s", p.start_time).field("end_s", p.end_time).field("thrust_n", p.thrust);
    w.field("start_depth_m", p.start.depth).field("start_velocity_m_s", p.start.velocity);
    w.field("end_depth_m", p.end.depth).field("end_velocity_m_s", p.end.velocity);
    if (power) {
      w.field("power_w", power->power(p.thrust))
          .field("energy_wh", energy_wh(*power, p.thrust, p.end_time - p.start_time));
    }
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

void write_feasibility(JsonWriter& w, const Feasibility& f, const Constraints& c, const ThrustForm& thrust,
                       const EnergyRequest* energy, std::span<const double> legs_wh) {
  w.begin_object();
  w.field("hover_thrust_n", f.hover_thrust).field("length_scale_m", f.length_scale);
  w.key("designed_thrust").begin_object().field("min_n", c.thrust.min).field("max_n", c.thrust.max).end_object();
  if (thrust.actuator) {
    w.key("actuator_thrust")
        .begin_object()
        .field("min_n", thrust.actuator_min)
        .field("max_n", thrust.actuator_max)
        .end_object();
  }
  w.key("descent");
  write_direction(w, f.descent);
  w.key("ascent");
  write_direction(w, f.ascent);
  if (energy && energy->power) {
    w.field("hover_power_w", energy->power->power(f.hover_thrust));
    if (energy->battery_wh) {
      w.key("battery");
      write_battery(w, *energy->battery_wh, energy->reserve_fraction, legs_wh);
    }
  }
  w.end_object();
}

void write_schedule(JsonWriter& w, const Schedule& s, const PowerModel* power) {
  w.begin_object();
  w.field("duration_s", s.duration());
  write_energy_fields(w, s.energy());
  if (power) w.field("energy_wh", energy_wh(*power, s));
  w.key("legs").begin_array();
  for (const ScheduledLeg& leg : s.legs()) {
    w.begin_object();
    w.field("start_s", leg.start_time).field("arrival_s", leg.arrival_time()).field("end_s", leg.end_time());
    w.field("dwell_s", leg.dwell).field("target_depth_m", leg.plan.target_depth());
    if (leg.arrive_by) w.field("arrive_by_s", *leg.arrive_by);
    write_energy_fields(w, leg.energy());
    if (power) w.field("energy_wh", energy_wh(*power, leg));
    w.key("plan");
    write_plan(w, leg.plan, power);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

std::string plan_response(const PlanRequest& req, const Plan& plan, const std::optional<Plan>& time_optimal) {
  JsonWriter w;
  w.begin_object();
  const PowerModel* power = req.energy.power ? &*req.energy.power : nullptr;
  w.key("plan");
  write_plan(w, plan, power);
  if (power && req.energy.objective == Objective::Energy) {
    // The time-optimal plan beside the least-energy one (under the request's own speed limit): the
    // least-energy search's own when the caller has it.
    const Plan fastest = time_optimal
                             ? *time_optimal
                             : TimeOptimalPlanner(req.model, req.constraints).plan(req.start, req.target_depth).plan;
    w.field("objective", "energy");
    w.key("time_optimal").begin_object();
    w.field("duration_s", fastest.duration()).field("energy_wh", energy_wh(*power, fastest));
    w.field("peak_speed_m_s", fastest.peak_speed());
    w.end_object();
  }
  // For an arrive-by plan, the report is of the speed limit the planner chose.
  const Constraints used{req.constraints.thrust, plan.speed_limit()};
  const double legs_wh[] = {power ? energy_wh(*power, plan) : 0.0};
  w.key("feasibility");
  write_feasibility(w, TimeOptimalPlanner(req.model, used).feasibility(), used, req.thrust_form, &req.energy, legs_wh);
  if (req.envelope) {
    w.key("envelope");
    write_planned_envelope(w, *req.envelope, depth_extremes(plan));
  }
  if (req.samples > 0) {
    w.key("samples");
    // A batch of times in one walk over the phases (Plan::sample), not a search per time: the same
    // numbers as at().
    write_sample_batches(w, 0.0, plan.duration(), req.samples,
                         [&](std::span<const double> times, std::span<Sample> out) { plan.sample(times, out); });
  }
  w.end_object();
  return w.take();
}

std::string schedule_response(const ScheduleRequest& req, const Schedule& s) {
  JsonWriter w;
  w.begin_object();
  const PowerModel* power = req.energy.power ? &*req.energy.power : nullptr;
  w.key("schedule");
  write_schedule(w, s, power);
  std::vector<double> legs_wh;
  if (power) {
    for (const ScheduledLeg& leg : s.legs()) legs_wh.push_back(energy_wh(*power, leg));
  }
  w.key("feasibility");
  write_feasibility(w, TimeOptimalPlanner(req.model, req.constraints).feasibility(), req.constraints, req.thrust_form,
                    &req.energy, legs_wh);
  if (req.envelope) {
    w.key("envelope");
    write_planned_envelope(w, *req.envelope, depth_extremes(s));
  }
  if (req.samples > 0) {
    w.key("samples");
    write_samples(w, 0.0, s.duration(), req.samples, [&](double t) { return s.at(t); });
  }
  w.end_object();
  return w.take();
}

}  // namespace heave::api
