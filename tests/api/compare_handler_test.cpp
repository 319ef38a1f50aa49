// POST /api/v1/compare through its handler: the answer is compare_tracking()'s, bit for bit, with the
// three references described as the library designs them; the fields that do not apply are refused.
#include <gtest/gtest.h>

#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::BadField;
using test::json;
using test::kRemus;

TEST(CompareHandler, AnswerEqualsCompareTrackingBitForBit) {
  json req = test::simulation_request();
  req["truth"] = {{"inertia_kg", 60.0}, {"drag_kg_per_m", 150.0}};
  req["disturbance"] = {{"sine", {{"amplitude_n", 1.0}, {"frequency_hz", 0.1}}}};
  req["controller"] = {{"sliding_mode", {{"lambda_per_s", 2.0}, {"boundary_layer_m_s", 0.01}}}};
  req["simulation"] = {{"settle_time_s", 2.0}};
  const json res = test::answer(handle_compare, req);

  SimulationConfig c;
  c.plant = {60, 150, 7};
  c.nominal = kRemus;
  c.actuator = {-40, 40, 0, 0};
  c.disturbance.sine = {1.0, 0.1, 0.0};
  c.sliding_mode.lambda = 2;
  c.sliding_mode.boundary_layer = 0.01;
  c.sliding_mode.uncertainty = Uncertainty::relative(kRemus, 0.3, 1.0);
  c.settle_time = 2;
  c.series_points = 40;
  const TrackingComparison t = compare_tracking({-20, 20}, 0.0, 2.0, c);
  ASSERT_TRUE(t.ok());
  const json& d = res["durations"];
  EXPECT_EQ(d["time_optimal_s"].get<double>(), t.durations.time_optimal);
  EXPECT_EQ(d["quintic_s"].get<double>(), t.durations.quintic);
  EXPECT_EQ(d["filtered_step_s"].get<double>(), t.durations.filtered_step);
  EXPECT_EQ(d["quintic_longer_percent"].get<double>(), 100.0 * t.durations.quintic_excess());
  EXPECT_EQ(d["filtered_step_longer_percent"].get<double>(), 100.0 * t.durations.filtered_step_excess());
  EXPECT_GT(d["quintic_longer_percent"].get<double>(), 20.0);  // heave-model.md section 7
  test::expect_run(res["runs"]["time_optimal"], t.time_optimal);
  test::expect_run(res["runs"]["quintic"], t.quintic);
  test::expect_run(res["runs"]["filtered_step"], t.filtered_step);
  EXPECT_EQ(res["runs"]["time_optimal"]["reference"]["kind"], "time_optimal");
  EXPECT_EQ(res["runs"]["quintic"]["reference"]["duration_s"].get<double>(), t.durations.quintic);
  EXPECT_EQ(res["runs"]["filtered_step"]["reference"]["natural_frequency_rad_s"].get<double>(),
            fastest_filtered_step(kRemus, {-20, 20}, 0, 2, 0.01).reference.natural_frequency);
  EXPECT_EQ(res["runs"]["time_optimal"]["reference"]["plan"]["duration_s"].get<double>(), t.durations.time_optimal);
  EXPECT_EQ(res["settings"]["truth"]["drag_kg_per_m"], 150.0);
}

TEST(CompareHandler, NoDepthChangeHasNoPercentagesAndNothingNonFinite) {
  json req = test::simulation_request();
  req["target_depth_m"] = 0.0;
  const json res = test::answer(handle_compare, req);
  EXPECT_EQ(res["durations"]["time_optimal_s"], 0.0);
  EXPECT_FALSE(res["durations"].contains("quintic_longer_percent"));
  EXPECT_FALSE(res["durations"].contains("filtered_step_longer_percent"));
}

class CompareRefuses : public ::testing::TestWithParam<BadField> {};

TEST_P(CompareRefuses, NamesTheFieldAndTheReason) { test::expect_refused(handle_compare, GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Fields, CompareRefuses,
    ::testing::Values(
        BadField{"reference", json{{"reference", "quintic"}}, "/reference", "not_applicable"},
        BadField{"legs", json{{"legs", json::array({{{"target_depth_m", 3}}})}}, "/legs",
                 "not_applicable"},
        BadField{"no_target", json{{"target_depth_m", nullptr}}, "/target_depth_m", "required"},
        BadField{"speed_limit", json{{"max_speed_m_s", 0.3}}, "/max_speed_m_s", "not_applicable"},
        BadField{"arrive_by", json{{"arrive_by_s", 30}}, "/arrive_by_s", "not_applicable"},
        BadField{"moving_start", json{{"start", {{"velocity_m_s", -0.1}}}}, "/start/velocity_m_s", "range", "at rest"},
        BadField{"sensor_rate", json{{"sensor", {{"rate_hz", 7}}}}, "/sensor/rate_hz", "sensor_rate_invalid"},
        // The filtered step lasts about 3 times the plan: its run is the one over the bound.
        BadField{"filtered_step_too_long", json{{"target_depth_m", 20}, {"simulation", {{"plant_step_s", 1e-5}}}},
                 "/simulation/plant_step_s", "too_many_plant_steps", "the filtered_step run needs"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace heave::api
