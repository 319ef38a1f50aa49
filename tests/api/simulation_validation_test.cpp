// The validation of simulation requests: every field refused with its JSON pointer and a reason, the
// core's ConfigCheck fields mapped to the pointer the user wrote, and the cost bounds of limits.hpp
// (the same numbers as the core's, or tighter).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "heave/api/limits.hpp"
#include "heave/api/simulation_codec.hpp"
#include "heave/monte_carlo.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::BadField;
using test::json;

class SimulateRefuses : public ::testing::TestWithParam<BadField> {};

TEST_P(SimulateRefuses, NamesTheFieldAndTheReason) { test::expect_refused(handle_simulate, GetParam()); }

json j(const char* text) { return json::parse(text); }

INSTANTIATE_TEST_SUITE_P(
    Fields, SimulateRefuses,
    ::testing::Values(
        // The mission and the reference.
        BadField{"reference_unknown", j(R"({"reference": "bezier"})"), "/reference", "choice", "time_optimal"},
        BadField{"hover_impossible", j(R"({"thrust": {"min_n": 8}})"), "/thrust/min_n", "hover_impossible"},
        BadField{"arrive_by_too_short", j(R"({"arrive_by_s": 1})"), "/arrive_by_s", "deadline_too_short", "minimum time"},
        BadField{"legs_and_target", j(R"({"legs": [{"target_depth_m": 3}]})"), "/target_depth_m", "not_applicable"},
        BadField{"arrive_by_with_legs", j(R"({"target_depth_m": null, "legs": [{"target_depth_m": 3}], "arrive_by_s": 60})"),
                 "/arrive_by_s", "not_applicable", "not to legs"},
        BadField{"quintic_with_legs", j(R"({"reference": "quintic", "target_depth_m": null, "legs": [{"target_depth_m": 3}]})"),
                 "/legs", "not_applicable", "one depth change"},
        BadField{"quintic_with_speed_limit", j(R"({"reference": "quintic", "max_speed_m_s": 0.3})"), "/max_speed_m_s",
                 "not_applicable"},
        BadField{"step_with_arrive_by", j(R"({"reference": "step", "arrive_by_s": 30})"), "/arrive_by_s", "not_applicable"},
        BadField{"filtered_step_from_a_moving_start", j(R"({"reference": "filtered_step", "start": {"velocity_m_s": 0.1}})"),
                 "/start/velocity_m_s", "range", "starts at rest"},
        // The truth and the actuator.
        BadField{"truth_drag_zero", j(R"({"truth": {"drag_kg_per_m": 0}})"), "/truth/drag_kg_per_m", "range", "0.01"},
        BadField{"truth_unknown", j(R"({"truth": {"mass_kg": 3}})"), "/truth/mass_kg", "unknown_field"},
        BadField{"actuator_lag_negative", j(R"({"actuator": {"time_constant_s": -1}})"), "/actuator/time_constant_s", "range"},
        BadField{"actuator_huge", j(R"({"actuator": {"max_n": 2e6}})"), "/actuator/max_n", "range", "1000000 N"},
        BadField{"actuator_inverted", j(R"({"actuator": {"min_n": 50, "max_n": 40}})"), "/actuator/max_n",
                 "actuator_out_of_range", "[50, 40] N"},
        // Only min_n given: the maximum is the designed 20 N, and the fault is the field the user wrote.
        BadField{"actuator_min_above_the_default_max", j(R"({"actuator": {"min_n": 30, "max_n": null}})"),
                 "/actuator/min_n", "actuator_out_of_range", "[30, 20] N"},
        // Disturbances.
        BadField{"sine_too_fast", j(R"({"disturbance": {"sine": {"amplitude_n": 1, "frequency_hz": 150}}})"),
                 "/disturbance/sine/frequency_hz", "disturbance_too_fast", "at most 100 Hz"},
        BadField{"random_too_fast", j(R"({"disturbance": {"random": {"rms_n": 1, "frequency_max_hz": 150}}})"),
                 "/disturbance/random/frequency_max_hz", "disturbance_too_fast", "plant steps"},
        BadField{"random_band_inverted",
                 j(R"({"disturbance": {"random": {"rms_n": 1, "frequency_min_hz": 2, "frequency_max_hz": 1}}})"),
                 "/disturbance/random/frequency_max_hz", "disturbance_out_of_range", "frequency_min_hz"},
        BadField{"random_components", j(R"({"disturbance": {"random": {"components": 65}}})"),
                 "/disturbance/random/components", "range", "64"},
        BadField{"random_seed_negative", j(R"({"disturbance": {"random": {"seed": -1}}})"), "/disturbance/random/seed", "range"},
        BadField{"random_seed_beyond_2_53", j(R"({"disturbance": {"random": {"seed": 9007199254740992}}})"),
                 "/disturbance/random/seed", "range", "2^53 - 1"},
        BadField{"sensor_seed_beyond_2_64", j(R"({"sensor": {"seed": 18446744073709551616}})"), "/sensor/seed", "range"},  // an integer (JSON Schema), too large
        BadField{"random_seed_fraction", j(R"({"disturbance": {"random": {"seed": 1.5}}})"), "/disturbance/random/seed", "type"},
        BadField{"ramp_backwards", j(R"({"disturbance": {"buoyancy_loss_n": 1, "ramp_start_s": 5, "ramp_end_s": 2}})"),
                 "/disturbance/ramp_end_s", "disturbance_out_of_range", "ramp_start_s"},
        BadField{"sine_unknown", j(R"({"disturbance": {"sine": {"period_s": 3}}})"), "/disturbance/sine/period_s", "unknown_field"},
        BadField{"sine_amplitude_huge", j(R"({"disturbance": {"sine": {"amplitude_n": 1e7}}})"), "/disturbance/sine/amplitude_n",
                 "range"},
        // Sensing.
        BadField{"sensor_rate_not_dividing", j(R"({"sensor": {"rate_hz": 30}})"), "/sensor/rate_hz", "sensor_rate_invalid",
                 "100 Hz"},
        BadField{"sensor_faster_than_the_controller", j(R"({"sensor": {"rate_hz": 200}})"), "/sensor/rate_hz",
                 "sensor_rate_invalid"},
        BadField{"noise_negative", j(R"({"sensor": {"noise_m": -0.1}})"), "/sensor/noise_m", "range"},
        BadField{"estimator_unknown", j(R"({"estimator": {"kind": "kalman"}})"), "/estimator/kind", "choice"},
        BadField{"estimator_bandwidth_zero", j(R"({"estimator": {"bandwidth_rad_s": 0}})"), "/estimator/bandwidth_rad_s", "range"},
        BadField{"bandwidth_of_true_velocity", j(R"({"estimator": {"kind": "true_velocity", "bandwidth_rad_s": 5}})"),
                 "/estimator/bandwidth_rad_s", "not_applicable"},
        // Controllers.
        BadField{"controller_unknown", j(R"({"controller": {"kind": "fuzzy"}})"), "/controller/kind", "choice"},
        BadField{"pid_settings_for_sliding_mode", j(R"({"controller": {"pid": {}}})"), "/controller/pid", "not_applicable"},
        BadField{"sliding_mode_settings_for_pid", j(R"({"controller": {"kind": "pid", "sliding_mode": {}}})"),
                 "/controller/sliding_mode", "not_applicable"},
        BadField{"lambda_zero", j(R"({"controller": {"sliding_mode": {"lambda_per_s": 0}}})"),
                 "/controller/sliding_mode/lambda_per_s", "range", "greater than 0"},
        BadField{"layer_with_sign_switching",
                 j(R"({"controller": {"sliding_mode": {"switching": "sign", "boundary_layer_m_s": 0.01}}})"),
                 "/controller/sliding_mode/boundary_layer_m_s", "not_applicable"},
        BadField{"uncertainty_negative", j(R"({"controller": {"sliding_mode": {"uncertainty": {"drag_kg_per_m": -1}}}})"),
                 "/controller/sliding_mode/uncertainty/drag_kg_per_m", "range"},
        BadField{"inertia_max_below_nominal",
                 j(R"({"controller": {"sliding_mode": {"uncertainty": {"inertia_max_kg": 10}}}})"),
                 "/controller/sliding_mode/uncertainty/inertia_max_kg", "uncertainty_out_of_range", "65.979 kg"},
        BadField{"pid_bandwidth_and_gains", j(R"({"controller": {"kind": "pid", "pid": {"bandwidth_rad_s": 1, "kp_n_per_m": 5}}})"),
                 "/controller/pid/bandwidth_rad_s", "not_applicable"},
        BadField{"pid_gain_huge", j(R"({"controller": {"kind": "pid", "pid": {"kp_n_per_m": 1e16}}})"),
                 "/controller/pid/kp_n_per_m", "range", "1e+15"},
        BadField{"tracking_gain_without_back_calculation",
                 j(R"({"controller": {"kind": "pid", "pid": {"tracking_gain_per_s": 2}}})"),
                 "/controller/pid/tracking_gain_per_s", "not_applicable", "back_calculation"},
        BadField{"anti_windup_unknown", j(R"({"controller": {"kind": "pid", "pid": {"anti_windup": "magic"}}})"),
                 "/controller/pid/anti_windup", "choice"},
        // Time, metrics, series.
        BadField{"horizon_zero", j(R"({"simulation": {"horizon_s": 0}})"), "/simulation/horizon_s", "range"},
        BadField{"horizon_and_settle_time", j(R"({"simulation": {"horizon_s": 10, "settle_time_s": 2}})"),
                 "/simulation/settle_time_s", "not_applicable"},
        BadField{"plant_step_tiny", j(R"({"simulation": {"plant_step_s": 1e-6}})"), "/simulation/plant_step_s", "range", "1e-05"},
        BadField{"controller_rate_huge", j(R"({"simulation": {"controller_rate_hz": 2e5}})"),
                 "/simulation/controller_rate_hz", "range"},
        BadField{"sync_not_a_boolean", j(R"({"simulation": {"sync_to_reference": "yes"}})"),
                 "/simulation/sync_to_reference", "type"},
        BadField{"no_travel_no_settle_time", j(R"({"target_depth_m": 0, "simulation": {"settle_time_s": 0}})"),
                 "/simulation/settle_time_s", "horizon_out_of_range", "reference lasts 0 s"},
        BadField{"initial_too_deep", j(R"({"initial": {"depth_m": 3e4}})"), "/initial/depth_m", "range"},
        BadField{"initial_unknown", j(R"({"initial": {"thrust_n": 3}})"), "/initial/thrust_n", "unknown_field"},
        BadField{"tolerance_zero", j(R"({"metrics": {"arrival_tolerance_m": 0}})"), "/metrics/arrival_tolerance_m", "range"},
        BadField{"series_too_long", j(R"({"series_points": 20001})"), "/series_points", "range", "20000"},
        BadField{"series_of_one", j(R"({"series_points": 1})"), "/series_points", "range", "start and the end"},
        BadField{"monte_carlo_here", j(R"({"monte_carlo": {}})"), "/monte_carlo", "unknown_field"},
        // Cost: the request's own numbers and the limit.
        BadField{"too_many_plant_steps", j(R"({"simulation": {"horizon_s": 30000}})"), "/simulation/horizon_s",
                 "too_many_plant_steps", "needs 3e7 plant steps (horizon 30000 s / plant step 0.001 s); the limit is 2e7"},
        // Regression: 2.001e7 read "needs 2e7 ...; the limit is 2e7".
        BadField{"just_over_the_plant_step_limit",
                 j(R"({"simulation": {"horizon_s": 2001, "plant_step_s": 0.0001, "controller_rate_hz": 100}})"),
                 "/simulation/horizon_s", "too_many_plant_steps", "needs 2.001e7 plant steps"},
        BadField{"too_many_plant_steps_of_an_automatic_horizon",
                 j(R"({"simulation": {"plant_step_s": 1e-5, "controller_rate_hz": 1e5, "settle_time_s": 300}})"),
                 "/simulation/plant_step_s", "too_many_plant_steps", "plus settle_time_s 300 s"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every field name the core's validation can return (read from its sources, so that a new check
// cannot be added without its pointer) maps to a pointer into the request.
TEST(SimulationFields, EveryCoreConfigCheckFieldHasAPointer) {
  std::set<std::string> names;
  const std::regex literal(R"re((?:fail|check_model)\([^;]*?"([a-z_.]+)"\))re");
  for (const char* file : {"simulation_config.cpp", "monte_carlo.cpp", "simulation.cpp", "tracking_comparison.cpp"}) {
    const std::string src = slurp(std::string(HEAVE_SOURCE_DIR) + "/core/src/" + file);
    ASSERT_FALSE(src.empty()) << file;
    for (auto it = std::sregex_iterator(src.begin(), src.end(), literal); it != std::sregex_iterator(); ++it) {
      names.insert((*it)[1]);
    }
  }
  EXPECT_GT(names.size(), 50u);
  for (const char* known : {"disturbance.sine.frequency", "actuator.time_constant", "band_points", "designed", "plant"}) {
    EXPECT_TRUE(names.count(known)) << known;
  }
  SimulationRequest req;
  for (const std::string& n : names) {
    const std::string p = config_pointer(n, ReturnCode::Ok, req);
    EXPECT_TRUE(p.starts_with("/")) << n << " -> \"" << p << "\"";
  }
  EXPECT_EQ(config_pointer("sliding_mode.uncertainty.eta", ReturnCode::UncertaintyOutOfRange, req),
            "/controller/sliding_mode/uncertainty/eta_m_s2");
  EXPECT_EQ(config_pointer("spread.inertia", ReturnCode::SpreadOutOfRange, req), "/monte_carlo/spread/inertia_fraction");
  EXPECT_EQ(config_pointer("plant", ReturnCode::DragOutOfRange, req), "/truth/drag_kg_per_m");
  EXPECT_EQ(config_pointer("no.such.field", ReturnCode::Ok, req), "");
}

TEST(SimulationLimits, TheRequestBoundsAreTheCoresOrTighter) {
  const SimulationLimits& core = kSimulationLimits;
  EXPECT_EQ(kMaxPlantStepsPerRun, core.max_plant_steps);  // the core's own, in every build the tests run in
  EXPECT_EQ(kMaxMonteCarloPlantSteps, 500'000'000);
  EXPECT_LE(kMaxMonteCarloPlantSteps, core.max_monte_carlo_steps);
  EXPECT_LE(kMaxMonteCarloRuns, core.max_monte_carlo_runs);
  EXPECT_LE(kMaxSeriesPoints, core.max_series_points);
  EXPECT_LE(kMaxBandPoints, core.max_band_points);
  EXPECT_LE(kMaxBandSamples, core.max_band_samples);
  EXPECT_LE(kDefaultSeriesPoints, kMaxSeriesPoints);
  EXPECT_LE(kDefaultBandPoints * kMaxMonteCarloRuns, kMaxBandSamples);  // the default bands fit any run count
}

TEST(SimulationLimits, ARunJustInsideTheBoundIsAccepted) {
  // 2e7 plant steps exactly: 2000 s at 0.1 ms, the controller at 100 Hz. Checked, not run: the
  // refusal of one step more is the table's too_many_plant_steps.
  json req = test::simulation_request();
  req["simulation"] = {{"horizon_s", 2000.0}, {"plant_step_s", 1e-4}};
  SimulationRequest sim;
  std::vector<FieldError> errors;
  ObjectReader root(&req, "", errors);
  read_simulation(root, Endpoint::Simulate, sim);
  ASSERT_TRUE(errors.empty());
  auto made = make_reference(sim);
  const Reference& ref = std::get<Reference>(made);
  EXPECT_EQ(grid(ref, sim.config).plant_steps, kMaxPlantStepsPerRun);
  EXPECT_FALSE(check_run(sim, ref).has_value());
  sim.config.horizon = 2000.001;
  ASSERT_TRUE(check_run(sim, ref).has_value());
  EXPECT_EQ(check_run(sim, ref)->code.name(), "too_many_plant_steps");
  // The disturbance's sinusoids weigh each step: a sine alone makes the same run 25 % too expensive.
  sim.config.horizon = 2000.0;
  sim.config.disturbance.sine = {1.0, 0.1, 0.0};
  ASSERT_TRUE(check_run(sim, ref).has_value());
  EXPECT_NE(check_run(sim, ref)->message.find("weighted x1.25"), std::string::npos) << check_run(sim, ref)->message;
}

}  // namespace
}  // namespace heave::api
