#pragma once
// JSON mapping of plans, schedules and the feasibility report.
#include <optional>
#include <variant>
#include <vector>

#include "heave/api/envelope_codec.hpp"
#include "heave/api/json_writer.hpp"
#include "heave/api/mission_codec.hpp"
#include "heave/api/power_codec.hpp"
#include "heave/schedule.hpp"

namespace heave::api {

struct PlanRequest {
  HeaveModel model;
  Constraints constraints;
  State start;
  double target_depth = 0;             // [m]
  std::optional<double> arrive_by;     // [s]
  int samples = 0;
  VehicleForm vehicle_form;
  ThrustForm thrust_form;
  std::optional<EnvelopeRequest> envelope;  // a plan that leaves it is refused
  EnergyRequest energy;                     // power model, battery, objective
};

struct ScheduleRequest {
  HeaveModel model;
  Constraints constraints;
  State start;
  std::vector<Leg> legs;
  int samples = 0;
  VehicleForm vehicle_form;
  ThrustForm thrust_form;
  std::optional<EnvelopeRequest> envelope;  // a schedule that leaves it is refused
  EnergyRequest energy;                     // power model and battery (objective: time only)
};

std::variant<PlanRequest, Problem> read_plan_request(const Json& doc);
std::variant<ScheduleRequest, Problem> read_schedule_request(const Json& doc);

// "legs": [{target_depth_m, dwell_s}], 1 to kValidRange.max_legs of them (required).
std::vector<Leg> read_legs(ObjectReader& root);

// The core's answer to a read request: the plan (or schedule), or the error naming the request field
// at fault with the request's own numbers.
std::variant<Plan, FieldError> make_plan(const PlanRequest& req);
// The same, and with the energy objective the time-optimal plan under the request's own limit in
// `fastest` (the least-energy search's own, for plan_response).
std::variant<Plan, FieldError> make_plan_and_fastest(const PlanRequest& req, std::optional<Plan>& fastest);
std::variant<Schedule, FieldError> make_schedule(const ScheduleRequest& req);

// Reads the common "vehicle", "thrust", "max_speed_m_s" and checks them together with the core:
// the planner, or the problem naming the field at fault.
struct MissionRead {
  std::optional<HeaveModel> model;
  std::optional<Constraints> constraints;
  VehicleForm vehicle_form;
  ThrustForm thrust_form;
};
MissionRead read_mission(ObjectReader& root);
void check_mission(const MissionRead& m, std::vector<FieldError>& errors);

// Writers: each writes one JSON value (an object) at the writer's position.
// With a power model, energy_wh in the plan and in each phase (and in each leg and the schedule).
void write_plan(JsonWriter& w, const Plan& plan, const PowerModel* power = nullptr);
// `thrust` says whether the request gave actuator limits, which are then echoed beside the designed
// bounds.
// With battery_wh, "battery": the report of write_battery over `legs_wh`.
void write_feasibility(JsonWriter& w, const Feasibility& f, const Constraints& c, const ThrustForm& thrust,
                       const EnergyRequest* energy = nullptr, std::span<const double> legs_wh = {});
void write_schedule(JsonWriter& w, const Schedule& s, const PowerModel* power = nullptr);
// Uniform samples over [t0, t1] inclusive (count >= 2; one sample when t1 == t0) of any function
// t -> Sample, as columns.
template <class At>
void write_samples(JsonWriter& w, double t0, double t1, int count, const At& at);

// With the energy objective, `fastest` is the time-optimal plan reported beside it (planned here when
// not given).
std::string plan_response(const PlanRequest& req, const Plan& plan, const std::optional<Plan>& fastest = std::nullopt);
std::string schedule_response(const ScheduleRequest& req, const Schedule& s);

}  // namespace heave::api

#include "heave/api/plan_codec_samples.hpp"
