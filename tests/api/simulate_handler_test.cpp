// POST /api/v1/simulate through its handler: the answer equals simulate() on a configuration built here
// by hand (so the request's defaults are checked too), the echoed settings replay the run, and the
// reference is the one the library designs.
#include <gtest/gtest.h>

#include <functional>

#include "heave/api/limits.hpp"
#include "heave/schedule.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::json;
using test::kRemus;

// The settings every case starts from, as the API documents its defaults: the nominal model is the
// vehicle, the truth defaults to it, the actuator to the request's "actuator" (else the thrust's
// actuator limits or designed bounds), uncertainty 30 % with D = the disturbance's bound.
SimulationConfig documented_defaults(const ThrustLimits& actuator) {
  SimulationConfig c;
  c.plant = kRemus;
  c.nominal = kRemus;
  c.actuator = {actuator.min, actuator.max, 0, 0};
  c.series_points = 40;
  c.sliding_mode.uncertainty = Uncertainty::relative(kRemus, 0.3, 0.0);
  return c;
}

void finish_defaults(SimulationConfig& c) {
  c.sliding_mode.uncertainty.disturbance = DisturbanceModel(c.disturbance).bound();
}

struct Case {
  const char* name;
  json patch;
  std::function<Reference(SimulationConfig&)> build;  // the reference, and the config changed in place
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SimulateMatchesTheLibrary : public ::testing::TestWithParam<Case> {};

TEST_P(SimulateMatchesTheLibrary, BitForBit) {
  json req = test::simulation_request();
  req.merge_patch(GetParam().patch);
  const json res = test::answer(handle_simulate, req);
  SimulationConfig c = documented_defaults({-40, 40});
  const Reference ref = GetParam().build(c);
  const SimulationResult r = simulate(ref, c);
  test::expect_run(res, r);
  EXPECT_EQ(res["reference"]["duration_s"].get<double>(), ref.duration());
  EXPECT_EQ(res["reference"]["target_depth_m"].get<double>(), ref.target_depth());
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, SimulateMatchesTheLibrary,
    ::testing::Values(
        Case{"sliding_mode_observer_noise_waves",
             json::parse(R"({"truth": {"inertia_kg": 80, "net_buoyancy_n": 8},
               "disturbance": {"constant_n": 0.5, "sine": {"amplitude_n": 1.5, "frequency_hz": 0.2, "phase_rad": 0.3},
                               "random": {"rms_n": 0.4, "components": 8, "seed": 9}},
               "sensor": {"noise_m": 0.001, "seed": 5}, "estimator": {"kind": "observer", "bandwidth_rad_s": 8},
               "controller": {"sliding_mode": {"lambda_per_s": 2, "boundary_layer_m_s": 0.01}},
               "simulation": {"controller_rate_hz": 200, "plant_step_s": 0.001}})"),
             [](SimulationConfig& c) {
               c.plant = {80, 131, 8};
               c.disturbance.constant = 0.5;
               c.disturbance.sine = {1.5, 0.2, 0.3};
               c.disturbance.random.rms = 0.4;
               c.disturbance.random.components = 8;
               c.disturbance.random.seed = 9;
               c.sensor.noise = 0.001;
               c.sensor.seed = 5;
               c.estimator = {VelocityEstimator::Kind::Observer, 8};
               c.sliding_mode.lambda = 2;
               c.sliding_mode.boundary_layer = 0.01;
               c.controller_rate = 200;
               finish_defaults(c);
               return Reference(test::remus_plan(2.0, 20.0));
             }},
        Case{"pid_on_a_step_with_back_calculation",
             json::parse(R"({"reference": "step", "estimator": {"kind": "true_velocity"},
               "controller": {"kind": "pid", "pid": {"bandwidth_rad_s": 1.5, "anti_windup": "back_calculation"}},
               "simulation": {"horizon_s": 20}})"),
             [](SimulationConfig& c) {
               c.controller = ControllerKind::Pid;
               c.pid = PidController::Config::tuned(kRemus, 1.5);
               c.pid.anti_windup = PidController::AntiWindup::BackCalculation;
               c.estimator.kind = VelocityEstimator::Kind::TrueVelocity;
               c.horizon = 20;
               return Reference(StepReference{0.0, 2.0});
             }},
        Case{"feedforward_on_a_schedule_synchronised_from_an_offset_start",
             json::parse(R"({"target_depth_m": null, "legs": [{"target_depth_m": 5, "dwell_s": 3}, {"target_depth_m": 1}],
               "controller": {"kind": "feedforward"}, "initial": {"depth_m": 0.1},
               "simulation": {"sync_to_reference": true, "settle_time_s": 2}})"),
             [](SimulationConfig& c) {
               c.controller = ControllerKind::Feedforward;
               c.sync_to_reference = true;
               c.settle_time = 2;
               c.start_at_reference = false;
               c.initial = {0.1, 0.0};
               finish_defaults(c);
               const Leg legs[] = {{5, 3}, {1, 0}};
               const TimeOptimalPlanner planner(kRemus, Constraints{{-20, 20}});
               return Reference(plan_schedule(planner, {0, 0}, legs).schedule);
             }},
        Case{"quintic_integral_surface_fixed_gain_lagged_thruster_buoyancy_ramp",
             json::parse(R"({"reference": "quintic",
               "actuator": {"min_n": null, "max_n": null, "time_constant_s": 0.05, "rate_limit_n_per_s": 400},
               "disturbance": {"buoyancy_loss_n": 1, "ramp_start_s": 2, "ramp_end_s": 6},
               "controller": {"sliding_mode": {"surface": "integral", "gain_n": 15,
                                               "uncertainty": {"disturbance_n": 1.5, "eta_m_s2": 0.02}}},
               "metrics": {"arrival_tolerance_m": 0.02, "steady_window_s": 2}})"),
             [](SimulationConfig& c) {
               c.actuator = {-20, 20, 0.05, 400};  // the designed bounds: the thrust gave no actuator limits
               c.disturbance.buoyancy_loss = 1;
               c.disturbance.ramp_start = 2;
               c.disturbance.ramp_end = 6;
               c.sliding_mode.surface = SlidingModeController::Surface::Integral;
               c.sliding_mode.gain_mode = SlidingModeController::GainMode::Fixed;
               c.sliding_mode.gain = 15;
               c.sliding_mode.uncertainty = Uncertainty::relative(kRemus, 0.3, 1.5, 0.02);
               c.metrics = {0.02, 2};
               return Reference(fastest_quintic(kRemus, {-20, 20}, 0, 2).reference);
             }},
        Case{"filtered_step_difference_filter_slow_biased_sensor_sign_switching",
             json::parse(R"({"reference": "filtered_step", "actuator": null,
               "thrust": {"min_n": null, "max_n": null, "actuator_min_n": -40, "actuator_max_n": 40, "margin_n": 15},
               "sensor": {"rate_hz": 20, "bias_m": 0.002},
               "estimator": {"kind": "difference_filter", "bandwidth_rad_s": 5},
               "controller": {"sliding_mode": {"switching": "sign"}}})"),
             [](SimulationConfig& c) {
               c.sensor.rate = 20;
               c.sensor.bias = 0.002;
               c.estimator = {VelocityEstimator::Kind::DifferenceFilter, 5};
               c.sliding_mode.switching = SlidingModeController::Switching::Sign;
               return Reference(fastest_filtered_step(kRemus, {-25, 25}, 0, 2, 0.01).reference);
             }}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(SimulateHandler, TheDocumentedDefaultsAreWhatTheResponseReports) {
  json req = test::remus_request(2.0);  // +-30 N designed, no actuator: the actuator is the designed bounds
  req["disturbance"] = {{"sine", {{"amplitude_n", 2.0}, {"frequency_hz", 0.1}}}, {"random", {{"rms_n", 0.5}}}};
  const json res = test::answer(handle_simulate, req);
  const json& s = res["settings"];
  const json& u = s["controller"]["sliding_mode"]["uncertainty"];
  EXPECT_EQ(u["inertia_kg"].get<double>(), 0.3 * kRemus.inertia);
  EXPECT_EQ(u["drag_kg_per_m"].get<double>(), 0.3 * kRemus.drag);
  EXPECT_EQ(u["net_buoyancy_n"].get<double>(), 0.3 * kRemus.net_buoyancy);
  EXPECT_NEAR(u["disturbance_n"].get<double>(), 2.0 + 0.5 * std::sqrt(2.0 * 16), 1e-12);  // |A| + rms sqrt(2M)
  EXPECT_EQ(u["disturbance_n"].get<double>(), res["disturbance_bound_n"].get<double>());
  EXPECT_EQ(u["inertia_max_kg"].get<double>(), kRemus.inertia + 0.3 * kRemus.inertia);
  EXPECT_EQ(u["eta_m_s2"].get<double>(), 0.05);
  EXPECT_EQ(s["controller"]["kind"], "sliding_mode");
  EXPECT_EQ(s["controller"]["sliding_mode"]["lambda_per_s"], 1.0);
  EXPECT_EQ(s["controller"]["sliding_mode"]["boundary_layer_m_s"], 0.02);
  EXPECT_EQ(s["actuator"]["min_n"], -30.0);
  EXPECT_EQ(s["actuator"]["max_n"], 30.0);
  EXPECT_EQ(s["truth"], req["vehicle"]);
  EXPECT_EQ(s["estimator"]["kind"], "observer");
  EXPECT_EQ(s["estimator"]["bandwidth_rad_s"], 10.0);
  EXPECT_EQ(s["simulation"]["settle_time_s"], 5.0);
  EXPECT_EQ(s["simulation"]["plant_step_s"], 0.001);
  EXPECT_EQ(s["simulation"]["controller_rate_hz"], 100.0);
  EXPECT_EQ(s["metrics"]["arrival_tolerance_m"], 0.01);
  EXPECT_EQ(s["series_points"], kDefaultSeriesPoints);
  EXPECT_EQ(res["series"]["count"], kDefaultSeriesPoints);
  EXPECT_FALSE(s.contains("initial"));
  EXPECT_EQ(res["reference"]["kind"], "time_optimal");
  EXPECT_EQ(res["grid"]["horizon_s"].get<double>(), res["reference"]["duration_s"].get<double>() + 5.0);
  // The sliding-mode report covers the truth, which is the nominal vehicle here.
  EXPECT_TRUE(res["sliding_mode"]["bounds_cover_truth"]);
  // The PID's default is the triple pole at -1 rad/s.
  json pid = test::remus_request(2.0);
  pid["controller"] = {{"kind", "pid"}};
  const json p = test::answer(handle_simulate, pid)["settings"]["controller"]["pid"];
  const PidController::Config tuned = PidController::Config::tuned(kRemus, 1.0);
  EXPECT_EQ(p["kp_n_per_m"].get<double>(), tuned.kp);
  EXPECT_EQ(p["ki_n_per_m_s"].get<double>(), tuned.ki);
  EXPECT_EQ(p["kd_n_s_per_m"].get<double>(), tuned.kd);
  EXPECT_EQ(p["anti_windup"], "clamping");
  EXPECT_EQ(p["hover_feedforward"], true);
  EXPECT_EQ(p["trajectory_feedforward"], false);
}

TEST(SimulateHandler, TheEchoedSettingsAreARequestThatReplaysTheRun) {
  json req = test::simulation_request();
  req["reference"] = "quintic";
  req["disturbance"] = {{"random", {{"rms_n", 0.3}, {"seed", 9007199254740991ull}}}};
  req["sensor"] = {{"noise_m", 0.002}};
  req["controller"] = {{"kind", "pid"}, {"pid", {{"kp_n_per_m", 300}, {"kd_n_s_per_m", 200}}}};
  req["initial"] = {{"velocity_m_s", 0.05}};
  const json first = test::answer(handle_simulate, req);
  EXPECT_EQ(first["settings"]["disturbance"]["random"]["seed"].get<std::uint64_t>(), 9007199254740991ull);
  EXPECT_EQ(first["settings"]["initial"]["depth_m"], 0.0);  // the reference's start
  json again = {{"vehicle", req["vehicle"]}, {"thrust", req["thrust"]}, {"target_depth_m", 2.0}, {"reference", "quintic"}};
  again.update(first["settings"]);
  const json second = test::answer(handle_simulate, again);
  EXPECT_EQ(second["metrics"], first["metrics"]);
  EXPECT_EQ(second["series"], first["series"]);
  EXPECT_EQ(second["settings"], first["settings"]);
}

TEST(SimulateHandler, ARunThatNeverArrivesOmitsItsArrivalTime) {
  json req = test::simulation_request();
  req["truth"] = {{"net_buoyancy_n", 9.0}};
  req["controller"] = {{"kind", "feedforward"}};
  const json res = test::answer(handle_simulate, req);
  EXPECT_EQ(res["metrics"]["arrived"], false);
  EXPECT_FALSE(res["metrics"].contains("arrival_time_s"));
  EXPECT_FALSE(res.contains("sliding_mode"));
}

TEST(SimulateHandler, TheTimeOptimalReferenceIsThePlanAsPlanWritesIt) {
  json req = test::simulation_request();
  req["max_speed_m_s"] = 0.25;
  req["start"] = {{"depth_m", 0.5}, {"velocity_m_s", 0.1}};
  json plan_req = req;
  for (const char* k : {"actuator", "series_points"}) plan_req.erase(k);
  plan_req["samples"] = 0;
  const json plan = test::answer(handle_plan, plan_req)["plan"];
  const json res = test::answer(handle_simulate, req);
  EXPECT_EQ(res["reference"]["plan"], plan);
  EXPECT_EQ(res["reference"]["designed_thrust"]["max_n"], 20.0);
  // A schedule reference is the schedule as /schedule writes it.
  json legs = test::simulation_request();
  legs.erase("target_depth_m");
  legs["legs"] = json::array({{{"target_depth_m", 3.0}, {"dwell_s", 2.0}}, {{"target_depth_m", 1.0}}});
  json schedule_req = legs;
  for (const char* k : {"actuator", "series_points"}) schedule_req.erase(k);
  schedule_req["samples"] = 0;
  EXPECT_EQ(test::answer(handle_simulate, legs)["reference"]["schedule"],
            test::answer(handle_schedule, schedule_req)["schedule"]);
}

TEST(SimulateHandler, ADivergingIntegrationIsRefusedNotAnsweredWithNaN) {
  // b/a = 2.5e4 per metre: RK4 at 1 ms is unstable at any speed above a few mm/s.
  json req = {{"vehicle", {{"inertia_kg", 2.0}, {"drag_kg_per_m", 5e4}, {"net_buoyancy_n", 0.0}}},
              {"thrust", {{"min_n", -1e6}, {"max_n", 1e6}}}, {"target_depth_m", 10.0}};
  const json p = test::refusal(handle_simulate, req);
  EXPECT_EQ(p["errors"][0]["code"], "simulation_diverged");
  EXPECT_EQ(p["errors"][0]["field"], "/simulation/plant_step_s");
  // The same vehicle with a plant step the message asks for runs.
  req["simulation"] = {{"plant_step_s", 1e-5}, {"controller_rate_hz", 1000}, {"horizon_s", 1.0}};
  req["estimator"] = {{"kind", "true_velocity"}};
  test::answer(handle_simulate, req);
}

// Regression: depth noise of 50 m drove the observer's velocity estimate past the stable speed of
// its explicit prediction, and the run was refused as "diverged" with advice about plant_step_s.
TEST(SimulateHandler, AVeryNoisyDepthSensorGivesLargeErrorsNotADivergence) {
  for (const char* controller : {"sliding_mode", "pid"}) {
    for (const double noise : {50.0, 1000.0, 20000.0}) {
      json req = test::simulation_request();
      req["sensor"] = {{"noise_m", noise}};
      req["controller"] = {{"kind", controller}};
      const json res = test::answer(handle_simulate, req);
      ASSERT_TRUE(res.contains("metrics")) << controller << " " << noise;
      EXPECT_GT(res["metrics"]["max_error_m"].get<double>(), 0.1) << controller << " " << noise;
    }
  }
}

TEST(SimulateHandler, EveryInvalidFieldIsNamedInOneResponse) {
  json req = test::simulation_request();
  req["truth"] = {{"inertia_kg", -1}};
  req["disturbance"] = {{"sine", {{"frequency_hz", "fast"}}}};
  req["sensor"] = {{"noise_m", -1}};
  req["controller"] = {{"kind", "bang_bang"}};
  req["simulation"] = {{"plant_step_s", 0}};
  req["series_points"] = 1;
  req["colour"] = "red";
  const json p = test::refusal(handle_simulate, req);
  const auto f = test::fields(p);
  for (const char* want : {"/truth/inertia_kg", "/disturbance/sine/frequency_hz", "/sensor/noise_m", "/controller/kind",
                           "/simulation/plant_step_s", "/series_points", "/colour"}) {
    EXPECT_NE(std::find(f.begin(), f.end(), want), f.end()) << want << " in " << p.dump();
  }
  EXPECT_EQ(p["errors"].size(), 7u) << p.dump();
}

}  // namespace
}  // namespace heave::api
