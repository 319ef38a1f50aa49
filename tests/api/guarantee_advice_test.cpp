// The guarantee advice of /simulate and /compare (sliding_mode.advice): for each condition a request
// fails, the advice names it, and the request with the advised changes applied, simulated again by the
// handler, passes that condition (the simulator's own report is the judge, not the advice's formulas).
// A run whose guarantee applies has no advice.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "heave/guarantee_advice.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::json;

// The case: a request that fails `condition`, and the words its advice must use.
struct Case {
  const char* name;
  const char* condition;
  json patch;
  const char* words;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The tests' base: section 6 of docs/simulation.md in small (a 2 m dive, +-20 N designed in +-40 N,
// exact sensing, true velocity, an ideal thruster at 1 kHz): its guarantee applies.
json base() {
  json req = test::simulation_request();
  req["estimator"] = {{"kind", "true_velocity"}};
  req["simulation"] = {{"controller_rate_hz", 1000}};
  req["controller"] = {{"kind", "sliding_mode"}, {"sliding_mode", {{"lambda_per_s", 2}, {"boundary_layer_m_s", 0.05}}}};
  return req;
}

json with(const json& patch) {
  json req = base();
  req.merge_patch(patch);
  return req;
}

const json& sliding(const json& res) { return res.at("sliding_mode"); }

TEST(GuaranteeAdvice, NoneWhenTheGuaranteeApplies) {
  const json res = test::answer(handle_simulate, base());
  ASSERT_TRUE(sliding(res)["guarantee_applies"].get<bool>()) << sliding(res).dump();
  EXPECT_EQ(sliding(res)["advice"], json::array());
}

class AdviceMakesItHold : public ::testing::TestWithParam<Case> {};

TEST_P(AdviceMakesItHold, AppliedAndSimulatedAgain) {
  const Case& c = GetParam();
  json req = with(c.patch);
  const json res = test::answer(handle_simulate, req);
  ASSERT_FALSE(sliding(res)[c.condition].get<bool>()) << "the case must fail " << c.condition;
  const json& advice = sliding(res)["advice"];
  int items = 0;
  std::string words;
  for (const json& item : advice) {
    if (item["condition"] != c.condition) continue;
    ++items;
    words += item["message"].get<std::string>() + "\n";
    if (items > 1) continue;  // the first item of the condition is the one applied ("or ..." follow)
    ASSERT_FALSE(item["changes"].empty()) << item.dump();
    for (const json& change : item["changes"]) req[json::json_pointer(change["field"].get<std::string>())] = change["value"];
  }
  ASSERT_GE(items, 1) << advice.dump();
  EXPECT_NE(words.find(c.words), std::string::npos) << words;
  // Other items of the same condition (sensing: noise and the estimator) are applied too.
  for (const json& item : advice) {
    if (item["condition"] != c.condition || item["message"].get<std::string>().rfind("or ", 0) == 0) continue;
    for (const json& change : item["changes"]) req[json::json_pointer(change["field"].get<std::string>())] = change["value"];
  }
  const json again = test::answer(handle_simulate, req);
  EXPECT_TRUE(sliding(again)[c.condition].get<bool>()) << req.dump() << "\n" << sliding(again).dump();
}

INSTANTIATE_TEST_SUITE_P(
    Conditions, AdviceMakesItHold,
    ::testing::Values(
        Case{"slow_controller", "sampling_fast_enough", {{"simulation", {{"controller_rate_hz", 10}}}}, "controller rate to at least"},
        Case{"fixed_gain_below_the_bounds", "gain_covers_bounds", {{"controller", {{"sliding_mode", {{"gain_n", 1.0}}}}}}, "fixed gain K to at least"},
        Case{"truth_outside_the_bounds", "bounds_cover_truth",
             {{"truth", {{"inertia_kg", 65.979 * 1.5}, {"drag_kg_per_m", 131.0 * 0.5}, {"net_buoyancy_n", 12.0}}}}, "inertia bound to at least"},
        Case{"disturbance_above_its_bound", "bounds_cover_truth",
             {{"disturbance", {{"constant_n", 3.0}}}, {"controller", {{"sliding_mode", {{"uncertainty", {{"disturbance_n", 1.0}}}}}}}},
             "disturbance bound to at least 3 N"},
        Case{"sign_switching", "sampling_fast_enough", {{"controller", {{"sliding_mode", {{"switching", "sign"}, {"boundary_layer_m_s", nullptr}}}}}}, "boundary layer"},
        Case{"noisy_depth_and_an_observer", "sensing_exact",
             {{"sensor", {{"noise_m", 0.001}}}, {"estimator", {{"kind", "observer"}}}}, "true velocity"},
        Case{"slow_depth_sensor", "sensing_exact", {{"sensor", {{"rate_hz", 100}}}}, "every controller tick"},
        Case{"thruster_lag", "actuator_ideal", {{"actuator", {{"time_constant_s", 0.2}}}}, "without lag"},
        Case{"no_margin_actuator_form", "command_within_actuator",
             {{"thrust", {{"min_n", nullptr}, {"max_n", nullptr}, {"actuator_min_n", -40.0}, {"actuator_max_n", 40.0}, {"margin_n", 0.0}}},
              {"actuator", nullptr}},
             "N of thrust margin"},
        Case{"no_margin_designed_form", "command_within_actuator",
             {{"thrust", {{"min_n", -40.0}, {"max_n", 40.0}}}, {"actuator", nullptr}}, "plan within designed bounds"}),
    [](const auto& p) { return std::string(p.param.name); });

// The sampled-loop rate: the advised rate is the first on its two-digit grid at which the condition
// holds (one grid step below, it does not), so the advice is the need, not a generous guess.
TEST(GuaranteeAdvice, TheAdvisedRateIsTight) {
  json req = with({{"simulation", {{"controller_rate_hz", 2}, {"sync_to_reference", true}}}});
  const json res = test::answer(handle_simulate, req);
  ASSERT_EQ(sliding(res)["advice"].size(), 1u) << sliding(res).dump();
  const json& item = sliding(res)["advice"][0];
  ASSERT_EQ(item["condition"], "sampling_fast_enough");
  const double rate = item["changes"][0]["value"].get<double>();
  const double step = std::pow(10.0, std::floor(std::log10(rate)) - 1);
  req["simulation"]["controller_rate_hz"] = rate - 2 * step;
  EXPECT_FALSE(sliding(test::answer(handle_simulate, req))["sampling_fast_enough"].get<bool>()) << rate;
  req["simulation"]["controller_rate_hz"] = rate;
  EXPECT_TRUE(sliding(test::answer(handle_simulate, req))["sampling_fast_enough"].get<bool>()) << rate;
}

// The unsynchronised thrust switch: without sync the rate must absorb the kick; the "or" item
// (sync_to_reference) makes it hold at a lower rate.
TEST(GuaranteeAdvice, SyncIsTheAlternativeToAFasterController) {
  json req = with({{"simulation", {{"controller_rate_hz", 100}}}, {"controller", {{"sliding_mode", {{"boundary_layer_m_s", 0.01}}}}}});
  const json res = test::answer(handle_simulate, req);
  ASSERT_FALSE(sliding(res)["sampling_fast_enough"].get<bool>());
  const json* alt = nullptr;
  for (const json& item : sliding(res)["advice"]) {
    if (item["message"].get<std::string>().find("sync_to_reference") != std::string::npos) alt = &item;
  }
  ASSERT_NE(alt, nullptr) << sliding(res).dump();
  for (const json& change : (*alt)["changes"]) req[json::json_pointer(change["field"].get<std::string>())] = change["value"];
  EXPECT_TRUE(req["simulation"]["sync_to_reference"].get<bool>());
  EXPECT_TRUE(sliding(test::answer(handle_simulate, req))["sampling_fast_enough"].get<bool>());
}

// Compare's three runs carry their own advice.
TEST(GuaranteeAdvice, CompareRunsCarryAdvice) {
  json req = with({{"simulation", {{"controller_rate_hz", 2}}}});
  req.erase("series_points");
  const json res = test::answer(handle_compare, req);
  for (const char* run : {"time_optimal", "quintic", "filtered_step"}) {
    const json& sm = res["runs"][run]["sliding_mode"];
    EXPECT_FALSE(sm["sampling_fast_enough"].get<bool>()) << run;
    ASSERT_FALSE(sm["advice"].empty()) << run;
    EXPECT_EQ(sm["advice"][0]["condition"], "sampling_fast_enough") << run;
  }
}

TEST(GuaranteeAdvice, RoundsUpNeverBelowTheNeed) {
  EXPECT_EQ(round_up_significant(12.31), 12.4);
  EXPECT_EQ(round_up_significant(237.0, 2), 240.0);
  EXPECT_EQ(round_up_significant(240.0, 2), 240.0);
  EXPECT_EQ(round_up_significant(0.0012301), 0.00124);
  for (double x = 0.37; x < 5e4; x *= 1.37) EXPECT_GE(round_up_significant(x), x) << x;
}

}  // namespace
}  // namespace heave::api
