// The least-energy answer keeps the bounds every plan keeps (found by the review of the coasting
// search): its thrusts inside the designed range to the last bit, its duration within the valid range
// even when the energy falls without bound as the move slows, and its refusals quoting real numbers.
#include <gtest/gtest.h>

#include <string>

#include "heave/api/handlers.hpp"
#include "support_api.hpp"

namespace heave::api {
namespace {

using test::json;

json momentum_request(double hotel_w) {
  return {{"vehicle", {{"inertia_kg", 65.979}, {"drag_kg_per_m", 131}, {"net_buoyancy_n", 0}}},
          {"thrust", {{"min_n", -40}, {"max_n", 40}}},
          {"target_depth_m", 25},
          {"samples", 0},
          {"power", {{"hotel_w", hotel_w}, {"thrusters", {{"disk_area_m2", 0.01}, {"efficiency", 0.5}}}}},
          {"objective", "energy"}};
}

// A neutral vehicle without a hotel load: the slower, the cheaper, without end. The answer is a plan of
// at most 1e7 s (the valid range of a plan's duration), as the family's speed search keeps; the
// coasting search answered 2.97e7 s.
TEST(LeastEnergyBounds, WithoutAHotelLoadTheAnswerLastsAtMostTheValidDuration) {
  const Response r = handle_plan(momentum_request(0).dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json plan = json::parse(r.body)["plan"];
  EXPECT_LE(plan["duration_s"].get<double>(), 1e7);
  EXPECT_GT(plan["duration_s"].get<double>(), 1e6);  // it does go slow: the energy falls with the speed
}

// The refusal of a speed limit too slow for the valid duration quotes the time-optimal plan's duration
// under that limit (it said "0 s" with the energy objective).
TEST(LeastEnergyBounds, ATooSlowLimitIsRefusedWithTheDurationItWouldTake) {
  json req = momentum_request(0);
  req["max_speed_m_s"] = 1e-6;
  const json e = test::expect_problem(handle_plan(req.dump()), 422)["errors"][0];
  EXPECT_EQ(e["field"], "/max_speed_m_s");
  EXPECT_NE(e["message"].get<std::string>().find("would take 25000000 s"), std::string::npos) << e["message"];
}

// Every phase's thrust lies inside [min_n, max_n] exactly: N + x (u2 - N) rounded one ulp above u2
// (20.000000000000004 N for 20) on this vehicle's brake.
TEST(LeastEnergyBounds, EveryThrustIsInsideTheDesignedRangeToTheLastBit) {
  const json table = json::array({json::array({-90, 900}), json::array({-45.0, 270}), json::array({0, 0}),
                                  json::array({10.0, 60}), json::array({20, 180})});
  const json req = {{"vehicle", {{"inertia_kg", 10}, {"drag_kg_per_m", 131}, {"net_buoyancy_n", -12.830173983857673}}},
                    {"thrust", {{"min_n", -90}, {"max_n", 20}}},
                    {"start", {{"depth_m", 36.458463249776436}, {"velocity_m_s", 0}}},
                    {"target_depth_m", 36.44846324977644},
                    {"samples", 0},
                    {"power", {{"hotel_w", 400}, {"thrusters", {{"table", table}}}}},
                    {"objective", "energy"}};
  const Response r = handle_plan(req.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json plan = json::parse(r.body)["plan"];  // (a range-for over a temporary's member would dangle)
  for (const json& p : plan["phases"]) {
    EXPECT_GE(p["thrust_n"].get<double>(), -90.0) << p;
    EXPECT_LE(p["thrust_n"].get<double>(), 20.0) << p;
  }
}

}  // namespace
}  // namespace heave::api
