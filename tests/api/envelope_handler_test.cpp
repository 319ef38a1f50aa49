// The envelope through the endpoints: refusals of code envelope_violated naming the leg, the depth
// reached and the limit; invalid envelopes named by field; the reports of plans, simulations and
// Monte-Carlo runs.
#include <gtest/gtest.h>

#include <algorithm>

#include "heave/api/handlers.hpp"
#include "support_api.hpp"
#include "support_simulation.hpp"

namespace heave::api {
namespace {

using test::json;

json only_error(const Response& r) {
  const json p = test::expect_problem(r, 422);
  EXPECT_EQ(p["errors"].size(), 1u) << p.dump();
  return p["errors"].empty() ? json::object() : p["errors"][0];
}

TEST(EnvelopeHandler, ATargetBeyondTheDepthRatingIsRefusedWithDepthAndLimit) {
  json req = test::remus_request(120);
  req["envelope"] = {{"min_depth_m", 0.5}, {"max_depth_m", 100}};
  req["start"] = {{"depth_m", 1}};
  const json e = only_error(handle_plan(req.dump()));
  EXPECT_EQ(e["code"], "envelope_violated");
  EXPECT_EQ(e["field"], "/target_depth_m");
  EXPECT_EQ(e["depth_m"].get<double>(), 120.0);
  EXPECT_EQ(e["limit_m"].get<double>(), 100.0);
  EXPECT_NE(e["message"].get<std::string>().find("max_depth_m"), std::string::npos) << e.dump();
}

TEST(EnvelopeHandler, TheSeabedLessTheAltitudeBindsWhenShallower) {
  json req = test::remus_request(70);
  req["envelope"] = {{"max_depth_m", 100}, {"seabed_depth_m", 72}, {"min_altitude_m", 3}};
  const json e = only_error(handle_plan(req.dump()));
  EXPECT_EQ(e["limit_m"].get<double>(), 69.0);
  EXPECT_NE(e["message"].get<std::string>().find("seabed_depth_m less min_altitude_m"), std::string::npos);
  req["target_depth_m"] = 69;
  const Response ok = handle_plan(req.dump());
  ASSERT_EQ(ok.status, 200) << ok.body;
  const json env = json::parse(ok.body)["envelope"];
  EXPECT_EQ(env["deepest_allowed_m"].get<double>(), 69.0);
  EXPECT_EQ(env["deepest_m"].get<double>(), 69.0);
  EXPECT_EQ(env["shallowest_m"].get<double>(), 0.0);
}

TEST(EnvelopeHandler, AnUnavoidableOvershootFromAMovingStartBlamesTheStartVelocity) {
  json req = test::remus_request(0.2);
  req["start"] = {{"depth_m", 0}, {"velocity_m_s", 0.8}};
  const Response free_plan = handle_plan(req.dump());
  ASSERT_EQ(free_plan.status, 200);
  double deepest = 0;
  const json plan = json::parse(free_plan.body)["plan"];
  for (const json& p : plan["phases"]) deepest = std::max(deepest, p["end_depth_m"].get<double>());
  ASSERT_GT(deepest, 0.2);
  req["envelope"] = {{"max_depth_m", 0.5 * (0.2 + deepest)}};
  const json e = only_error(handle_plan(req.dump()));
  EXPECT_EQ(e["field"], "/start/velocity_m_s");
  EXPECT_EQ(e["depth_m"].get<double>(), deepest);
  req["envelope"] = {{"max_depth_m", deepest}};
  EXPECT_EQ(handle_plan(req.dump()).status, 200);
}

// A deep overshoot on the way to a target above min_depth: the target is outside too, but on the other
// side; the deep side is reported first, and that breach is the start's motion, not the target's.
TEST(EnvelopeHandler, ADeepOvershootToAShallowTargetOutsideStillBlamesTheStartVelocity) {
  json req = test::remus_request(0.2);
  req["thrust"] = {{"min_n", -40}, {"max_n", 40}};
  req["start"] = {{"depth_m", 5}, {"velocity_m_s", 2}};
  req["envelope"] = {{"min_depth_m", 0.5}, {"max_depth_m", 5.5}};
  const json e = only_error(handle_plan(req.dump()));
  EXPECT_EQ(e["code"], "envelope_violated");
  EXPECT_EQ(e["field"], "/start/velocity_m_s");
  EXPECT_GT(e["depth_m"].get<double>(), 5.5);
  EXPECT_EQ(e["limit_m"].get<double>(), 5.5);
  EXPECT_NE(e["message"].get<std::string>().find("moving at 2 m/s"), std::string::npos) << e["message"];
  // With room below, the shallow target is the one outside: its own field and bound.
  req["envelope"] = {{"min_depth_m", 0.5}, {"max_depth_m", 50}};
  const json t = only_error(handle_plan(req.dump()));
  EXPECT_EQ(t["field"], "/target_depth_m");
  EXPECT_EQ(t["limit_m"].get<double>(), 0.5);
}

TEST(EnvelopeHandler, AScheduleNamesTheLegThatLeaves) {
  json req = test::remus_request(0);
  req.erase("target_depth_m");
  req["legs"] =
      json::array({{{"target_depth_m", 10}}, {{"target_depth_m", 30}, {"dwell_s", 5}}, {{"target_depth_m", 2}}});
  req["envelope"] = {{"min_depth_m", 0}, {"max_depth_m", 25}};
  const json e = only_error(handle_schedule(req.dump()));
  EXPECT_EQ(e["field"], "/legs/1/target_depth_m");
  EXPECT_EQ(e["leg"], 1);
  EXPECT_EQ(e["depth_m"].get<double>(), 30.0);
  EXPECT_EQ(e["limit_m"].get<double>(), 25.0);
  req["legs"][1]["target_depth_m"] = 20;
  req["envelope"]["min_depth_m"] = 3;  // now leg 2's target is above the surface band
  const json s = only_error(handle_schedule(req.dump()));
  EXPECT_EQ(s["field"], "/start/depth_m");  // the start at 0 m is already outside
  req["start"] = {{"depth_m", 4}};
  const json l = only_error(handle_schedule(req.dump()));
  EXPECT_EQ(l["field"], "/legs/2/target_depth_m");
  EXPECT_EQ(l["limit_m"].get<double>(), 3.0);
}

TEST(EnvelopeHandler, InvalidEnvelopesAreNamedByField) {
  const std::pair<json, std::string> cases[] = {
      {{{"min_depth_m", 10}, {"max_depth_m", 5}}, "/envelope/max_depth_m"},
      {{{"min_depth_m", 10}, {"max_depth_m", 10}}, "/envelope/max_depth_m"},
      {{{"min_altitude_m", 2}}, "/envelope/min_altitude_m"},
      {{{"seabed_depth_m", 50}, {"min_altitude_m", -1}}, "/envelope/min_altitude_m"},
      {{{"min_depth_m", 40}, {"seabed_depth_m", 50}, {"min_altitude_m", 10}}, "/envelope/min_altitude_m"},
      {{{"min_depth_m", 40}, {"seabed_depth_m", 30}}, "/envelope/seabed_depth_m"},
      {json::object(), "/envelope"},
      {{{"max_depth_m", 30000}}, "/envelope/max_depth_m"},
      {{{"max_depth_m", "deep"}}, "/envelope/max_depth_m"},
      {{{"max_depth_m", 100}, {"max_breach_probability", 0.01}}, "/envelope/max_breach_probability"},
      {{{"max_depth", 100}}, "/envelope/max_depth"},
  };
  for (const auto& [env, field] : cases) {
    json req = test::remus_request(2);
    req["envelope"] = env;
    const json p = test::expect_problem(handle_plan(req.dump()), 422);
    const auto f = test::fields(p);
    EXPECT_NE(std::find(f.begin(), f.end(), field), f.end()) << env.dump() << " -> " << p.dump();
  }
}

TEST(EnvelopeHandler, ASimulationReportsItsTrueExtremesAndTheBreach) {
  // A 2 m dive flown by a PID, which overshoots; the envelope ends 1 mm below the target.
  json req = test::simulation_request();
  req["controller"] = {{"kind", "pid"}};
  req["series_points"] = 2000;
  req["envelope"] = {{"min_depth_m", -0.5}, {"max_depth_m", 2.001}};
  const json res = test::answer(handle_simulate, req);
  const json& m = res["metrics"];
  const auto& depth = res["series"]["depth_m"];
  const double series_max = *std::max_element(
      depth.begin(), depth.end(), [](const json& a, const json& b) { return a.get<double>() < b.get<double>(); });
  EXPECT_GE(m["deepest_depth_m"].get<double>(), series_max);
  EXPECT_NEAR(m["deepest_depth_m"].get<double>(), series_max, 1e-3);
  EXPECT_EQ(m["shallowest_depth_m"].get<double>(), 0.0);  // starts at rest at 0 m and dives
  const json& env = res["envelope"];
  const bool breached = m["deepest_depth_m"].get<double>() > 2.001;
  EXPECT_EQ(env["breached"].get<bool>(), breached);
  ASSERT_TRUE(breached) << m.dump();  // the PID's overshoot is several centimetres
  EXPECT_EQ(env["breach"]["side"], "deep");
  EXPECT_EQ(env["breach"]["limit_m"].get<double>(), 2.001);
  EXPECT_EQ(res["settings"].contains("envelope"), false);  // the mission is echoed in the reference
}

TEST(EnvelopeHandler, MonteCarloCountsBreachesAndAnswersTheRiskQuestion) {
  json req = test::simulation_request();
  req["controller"] = {{"kind", "pid"}};
  req["series_points"] = 0;
  req["monte_carlo"] = {{"runs", 40}, {"seed", 3}, {"band_points", 0}};
  req["envelope"] = {{"max_depth_m", 2.001}, {"max_breach_probability", 0.001}};
  const json res = test::answer(handle_montecarlo, req);
  const json& env = res["envelope"];
  EXPECT_EQ(env["runs"], 40);
  const auto k = env["breached_runs"].get<long long>();
  EXPECT_GT(k, 0);
  EXPECT_EQ(env["breach_probability"]["estimate"].get<double>(), static_cast<double>(k) / 40.0);
  EXPECT_LE(env["breach_probability"]["lower"].get<double>(), static_cast<double>(k) / 40.0);
  EXPECT_EQ(env["below_max"], "no");
  EXPECT_EQ(env["runs_for_yes_without_breach"], 3838);
  // The deepest run is the worst replay's deepest when the worst is by overshoot.
  req["monte_carlo"]["worst_by"] = "overshoot_m";
  const json by_overshoot = test::answer(handle_montecarlo, req);
  EXPECT_EQ(by_overshoot["envelope"]["deepest_m"]["max"].get<double>(),
            by_overshoot["worst"]["metrics"]["deepest_depth_m"].get<double>());
  // The replay request carries the envelope (without the Monte-Carlo's risk) and is accepted by /simulate.
  const json replay = by_overshoot["worst"]["replay"];
  EXPECT_EQ(replay["envelope"], json({{"max_depth_m", 2.001}}));
  const json one = test::answer(handle_simulate, replay);
  EXPECT_TRUE(one["envelope"]["breached"].get<bool>());
}

}  // namespace
}  // namespace heave::api
