#include <gtest/gtest.h>

#include "heave/api/handlers.hpp"
#include "heave/schedule.hpp"
#include "support_api.hpp"

namespace heave::api {
namespace {

using test::json;

json schedule_request() {
  json req = test::remus_request(0);
  req.erase("target_depth_m");
  req["legs"] = json::array({{{"target_depth_m", 10.0}, {"dwell_s", 30.0}}, {{"target_depth_m", 2.0}}});
  req["samples"] = 500;
  return req;
}

TEST(ScheduleHandler, TotalsAndSamplesMatchTheLibrary) {
  const Response r = handle_schedule(schedule_request().dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json res = json::parse(r.body);
  const TimeOptimalPlanner planner({65.979, 131.0, 7.0}, Constraints{{-30, 30}});
  const Leg legs[] = {{10.0, 30.0}, {2.0, 0.0}};
  const Schedule s = plan_schedule(planner, {0, 0}, legs).schedule;
  EXPECT_EQ(res["schedule"]["duration_s"].get<double>(), s.duration());
  ASSERT_EQ(res["schedule"]["legs"].size(), 2u);
  EXPECT_EQ(res["schedule"]["legs"][1]["start_s"].get<double>(), s.legs()[1].start_time);
  EXPECT_EQ(res["samples"]["count"], 500);
  EXPECT_EQ(res["samples"]["time_s"][499].get<double>(), s.duration());
  EXPECT_EQ(res["samples"]["depth_m"][499].get<double>(), 2.0);
  test::expect_all_finite(res);
}

TEST(ScheduleHandler, BadLegsAreNamedByIndex) {
  json req = schedule_request();
  req["legs"][1]["dwell_s"] = -5;
  req["legs"].push_back({{"depth", 3}});
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  const auto f = test::fields(p);
  EXPECT_NE(std::find(f.begin(), f.end(), "/legs/1/dwell_s"), f.end()) << p.dump();
  EXPECT_NE(std::find(f.begin(), f.end(), "/legs/2/target_depth_m"), f.end());
  EXPECT_NE(std::find(f.begin(), f.end(), "/legs/2/depth"), f.end());
}

TEST(ScheduleHandler, LegCountIsBounded) {
  json req = schedule_request();
  req["legs"] = json::array();
  EXPECT_EQ(test::fields(test::expect_problem(handle_schedule(req.dump()), 422)), std::vector<std::string>{"/legs"});
  for (int i = 0; i < 1001; ++i) req["legs"].push_back({{"target_depth_m", i % 2}});
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  EXPECT_NE(p["errors"][0]["message"].get<std::string>().find("1000"), std::string::npos);
}

TEST(ScheduleHandler, ALegTooLongIsNamed) {
  json req = schedule_request();
  req["thrust"]["max_n"] = 7.0001;
  req["legs"][1]["target_depth_m"] = 20000;
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  EXPECT_EQ(test::fields(p), std::vector<std::string>{"/legs/1/target_depth_m"});
}

// Regression: a schedule pushed over the duration limit by a dwell named the leg's target depth.
TEST(ScheduleHandler, ADwellThatPassesTheDurationLimitIsNamed) {
  json req = schedule_request();
  req["legs"][0]["dwell_s"] = 1e7;
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  EXPECT_EQ(test::fields(p), std::vector<std::string>{"/legs/0/dwell_s"});
  EXPECT_EQ(p["errors"][0]["code"], "duration_too_long");
  EXPECT_NE(p["errors"][0]["message"].get<std::string>().find("dwell"), std::string::npos);
}

TEST(VehiclesHandler, ListsPresetsThatPlan) {
  const json res = json::parse(handle_vehicles().body);
  ASSERT_GE(res["vehicles"].size(), 2u);
  EXPECT_EQ(res["vehicles"][0]["id"], "remus-like");
  for (const auto& v : res["vehicles"]) {
    json req = test::remus_request(5.0);
    req["vehicle"] = {{"preset", v["id"]}};
    req["thrust"] = v["thrust"];
    EXPECT_EQ(handle_plan(req.dump()).status, 200) << v["id"];
    EXPECT_FALSE(v["source"].get<std::string>().empty());
  }
}

}  // namespace
}  // namespace heave::api
