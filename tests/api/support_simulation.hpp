#pragma once
// Shared by the simulation endpoint tests: a small REMUS-like request (a 2 m dive at +-20 N designed
// inside a +-40 N actuator, about 13 simulated seconds), and exact comparisons of a response with the
// core's result.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "heave/api/handlers.hpp"
#include "heave/metrics.hpp"
#include "heave/planner.hpp"
#include "heave/simulation.hpp"
#include "support_api.hpp"

namespace heave::api::test {

inline const HeaveModel kRemus{65.979, 131.0, 7.0};

inline json simulation_request() {
  json req = remus_request(2.0);
  req["thrust"] = {{"min_n", -20.0}, {"max_n", 20.0}};
  req["actuator"] = {{"min_n", -40.0}, {"max_n", 40.0}};
  req["series_points"] = 40;
  return req;
}

inline Plan remus_plan(double target, double thrust) {
  return TimeOptimalPlanner(kRemus, Constraints{{-thrust, thrust}}).plan({0, 0}, target).plan;
}

using Handler = Response (*)(std::string_view);

inline json answer(Handler handler, const json& request) {
  const Response r = handler(request.dump());
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  if (r.status != 200) return json::object();
  json res = json::parse(r.body);
  expect_all_finite(res);
  return res;
}

inline json refusal(Handler handler, const json& request) { return expect_problem(handler(request.dump()), 422); }

// Every metric equal to the last bit; arrival_time_s present exactly when the run arrived.
inline void expect_metrics(const json& j, const Metrics& m) {
  EXPECT_EQ(j["arrived"], m.arrived);
  if (m.arrived) {
    EXPECT_EQ(j["arrival_time_s"].get<double>(), m.arrival_time);
  } else {
    EXPECT_FALSE(j.contains("arrival_time_s"));
  }
  EXPECT_EQ(j["reference_duration_s"].get<double>(), m.reference_duration);
  EXPECT_EQ(j["overshoot_m"].get<double>(), m.overshoot);
  EXPECT_EQ(j["max_error_m"].get<double>(), m.max_error);
  EXPECT_EQ(j["rms_error_m"].get<double>(), m.rms_error);
  EXPECT_EQ(j["steady_state_error_m"].get<double>(), m.steady_state_error);
  EXPECT_EQ(j["max_sliding_m_s"].get<double>(), m.max_sliding);
  EXPECT_EQ(j["time_saturated_s"].get<double>(), m.time_saturated);
  EXPECT_EQ(j["chattering_n_per_s"].get<double>(), m.chattering);
  EXPECT_EQ(j["thrust_impulse_n_s"].get<double>(), m.thrust_impulse);
  EXPECT_EQ(j["thrust_squared_n2_s"].get<double>(), m.thrust_squared);
  EXPECT_EQ(j["max_velocity_estimate_error_m_s"].get<double>(), m.max_velocity_estimate_error);
  EXPECT_EQ(j["shallowest_depth_m"].get<double>(), m.shallowest_depth);
  EXPECT_EQ(j["deepest_depth_m"].get<double>(), m.deepest_depth);
  EXPECT_EQ(j.size(), m.arrived ? 15u : 14u) << j.dump();
}

inline void expect_sliding_mode(const json& j, const SlidingModeReport& r) {
  EXPECT_EQ(j["gain_required_n"].get<double>(), r.gain_required);
  EXPECT_EQ(j["gain_max_n"].get<double>(), r.gain_max);
  EXPECT_EQ(j["error_bound_m"].get<double>(), r.error_bound);
  EXPECT_EQ(j["feedforward_min_n"].get<double>(), r.feedforward_min);
  EXPECT_EQ(j["feedforward_max_n"].get<double>(), r.feedforward_max);
  EXPECT_EQ(j["margin_low_n"].get<double>(), r.margin_low);
  EXPECT_EQ(j["margin_high_n"].get<double>(), r.margin_high);
  EXPECT_EQ(j["margin_covers_gain"], r.margin_covers_gain);
  EXPECT_EQ(j["gain_covers_bounds"], r.gain_covers_bounds);
  EXPECT_EQ(j["bounds_cover_truth"], r.bounds_cover_truth);
  EXPECT_EQ(j["starts_in_layer"], r.starts_in_layer);
  EXPECT_EQ(j["sampling_fast_enough"], r.sampling_fast_enough);
  EXPECT_EQ(j["sensing_exact"], r.sensing_exact);
  EXPECT_EQ(j["actuator_ideal"], r.actuator_ideal);
  EXPECT_EQ(j["command_within_actuator"], r.command_within_actuator);
  EXPECT_EQ(j["guarantee_applies"], r.guarantee_applies);
  EXPECT_EQ(j["bound_held"], r.bound_held);
  // ...and the guarantee advice of /simulate and /compare (guarantee_advice_test.cpp), empty when it applies.
  const std::size_t advice = j.contains("advice") ? 1 : 0;
  if (advice) {
    EXPECT_TRUE(j["advice"].is_array());
    EXPECT_EQ(j["advice"].empty(), r.guarantee_applies);
  }
  EXPECT_EQ(j.size(), 17u + advice);
}

inline void expect_column(const json& j, const std::vector<double>& v, const char* name) {
  ASSERT_EQ(j.size(), v.size()) << name;
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(j[i].get<double>(), v[i]) << name << "[" << i << "]";
}

// A run's fields (metrics, sliding_mode, grid, disturbance_bound_n, series) against simulate()'s result.
inline void expect_run(const json& j, const SimulationResult& r) {
  ASSERT_TRUE(r.ok()) << message(r.code) << " " << r.field;
  expect_metrics(j["metrics"], r.metrics);
  EXPECT_EQ(j.contains("sliding_mode"), r.sliding_mode.valid);
  if (r.sliding_mode.valid) expect_sliding_mode(j["sliding_mode"], r.sliding_mode);
  EXPECT_EQ(j["grid"]["horizon_s"].get<double>(), r.grid.horizon);
  EXPECT_EQ(j["grid"]["plant_step_s"].get<double>(), r.grid.plant_step);
  EXPECT_EQ(j["grid"]["plant_steps"], r.grid.plant_steps);
  EXPECT_EQ(j["grid"]["controller_ticks"], r.grid.controller_ticks);
  EXPECT_EQ(j["grid"]["plant_steps_taken"], r.plant_steps);
  EXPECT_EQ(j["grid"]["controller_ticks_taken"], r.controller_ticks);
  EXPECT_EQ(j["disturbance_bound_n"].get<double>(), r.disturbance_bound);
  const TimeSeries& s = r.series;
  EXPECT_EQ(j.contains("series"), s.size() > 0);
  if (s.size() == 0) return;
  const json& c = j["series"];
  EXPECT_EQ(c["count"], s.size());
  expect_column(c["time_s"], s.time, "time_s");
  expect_column(c["depth_m"], s.depth, "depth_m");
  expect_column(c["reference_depth_m"], s.reference_depth, "reference_depth_m");
  expect_column(c["velocity_m_s"], s.velocity, "velocity_m_s");
  expect_column(c["reference_velocity_m_s"], s.reference_velocity, "reference_velocity_m_s");
  expect_column(c["thrust_command_n"], s.thrust_command, "thrust_command_n");
  expect_column(c["thrust_applied_n"], s.thrust_applied, "thrust_applied_n");
  expect_column(c["error_m"], s.error, "error_m");
  expect_column(c["sliding_m_s"], s.sliding, "sliding_m_s");
  expect_column(c["measured_depth_m"], s.measured_depth, "measured_depth_m");
  expect_column(c["estimated_velocity_m_s"], s.estimated_velocity, "estimated_velocity_m_s");
}

// A refused field: the patch is merged into simulation_request().
struct BadField {
  const char* name;
  json patch;
  const char* field;
  const char* code;
  const char* says = "";  // a part of the message
};

inline void PrintTo(const BadField& b, std::ostream* os) { *os << b.name; }

inline void expect_refused(Handler handler, const BadField& b) {
  json req = simulation_request();
  req.merge_patch(b.patch);
  const json p = refusal(handler, req);
  ASSERT_EQ(p["errors"].size(), 1u) << p.dump();
  EXPECT_EQ(p["errors"][0]["field"], b.field) << p.dump();
  EXPECT_EQ(p["errors"][0]["code"], b.code) << p.dump();
  const std::string message = p["errors"][0]["message"];
  EXPECT_FALSE(message.empty());
  EXPECT_NE(message.find(b.says), std::string::npos) << message;
}

}  // namespace heave::api::test
