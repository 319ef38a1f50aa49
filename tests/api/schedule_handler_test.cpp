#include <gtest/gtest.h>

#include <map>

#include "heave/api/handlers.hpp"
#include "heave/api/reader.hpp"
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

// Per-leg speed limits and arrive-by times, checked leg by leg against /plan: each leg planned alone
// from the previous target at rest, with the leg's limit (or the request's) and its deadline less the
// leg's start time, gives the same plan.
TEST(ScheduleHandler, PerLegLimitsAndDeadlinesMatchEachLegPlannedAloneByPlan) {
  json req = schedule_request();
  req["max_speed_m_s"] = 0.3;
  req["start"] = {{"depth_m", 1.0}, {"velocity_m_s", 0.1}};
  req["legs"] = json::array({{{"target_depth_m", 10.0}, {"dwell_s", 30.0}, {"max_speed_m_s", 0.2}},
                             {{"target_depth_m", 2.0}, {"arrive_by_s", 150.0}},
                             {{"target_depth_m", 2.0}, {"dwell_s", 4.0}, {"arrive_by_s", 151.0}},
                             {{"target_depth_m", 14.0}, {"max_speed_m_s", 0.35}, {"arrive_by_s", 300.0}},
                             {{"target_depth_m", 0.0}}});
  const Response r = handle_schedule(req.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const json legs = json::parse(r.body)["schedule"]["legs"];
  ASSERT_EQ(legs.size(), 5u);
  json start = req["start"];
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const json& given = req["legs"][i];
    json alone = test::remus_request(given["target_depth_m"]);
    alone["start"] = start;
    alone["samples"] = 0;
    alone["max_speed_m_s"] = given.value("max_speed_m_s", 0.3);
    const double start_s = legs[i]["start_s"];
    if (given.contains("arrive_by_s")) alone["arrive_by_s"] = given["arrive_by_s"].get<double>() - start_s;
    const Response one = handle_plan(alone.dump());
    ASSERT_EQ(one.status, 200) << i << one.body;
    const json plan = json::parse(one.body)["plan"];
    const json& leg = legs[i];
    EXPECT_NEAR(leg["plan"]["duration_s"].get<double>(), plan["duration_s"].get<double>(), 1e-9) << i;
    EXPECT_NEAR(leg["plan"]["peak_speed_m_s"].get<double>(), plan["peak_speed_m_s"].get<double>(), 1e-9) << i;
    EXPECT_NEAR(leg["plan"]["speed_limit_m_s"].get<double>(), plan["speed_limit_m_s"].get<double>(), 1e-9) << i;
    EXPECT_EQ(leg["plan"]["kind"], plan["kind"]) << i;
    if (given.contains("arrive_by_s")) {
      EXPECT_EQ(leg["arrive_by_s"], given["arrive_by_s"]) << i;
      EXPECT_LE(leg["arrival_s"].get<double>(), given["arrive_by_s"].get<double>() * (1 + 1e-15)) << i;
    } else {
      EXPECT_FALSE(leg.contains("arrive_by_s")) << i;
    }
    start = {{"depth_m", given["target_depth_m"]}, {"velocity_m_s", 0.0}};
  }
  // Leg 2 is already at its target: it arrives at once, well before its deadline.
  EXPECT_EQ(legs[2]["plan"]["kind"], "at_target");
  // Leg 1 (from rest, 8 m up) is slowed to arrive exactly by its deadline.
  EXPECT_NEAR(legs[1]["arrival_s"].get<double>(), 150.0, 1e-9);
}

TEST(ScheduleHandler, BadPerLegFieldsAreNamedWithTheirCodes) {
  json req = schedule_request();
  req["legs"].push_back({{"target_depth_m", 4.0}, {"max_speed_m_s", 0}, {"arrive_by_s", -1}});
  req["legs"].push_back({{"target_depth_m", 5.0}, {"max_speed_m_s", "fast"}, {"arrive_by_s", 2e7}});
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  std::map<std::string, std::string> codes;
  for (const auto& e : p["errors"]) codes[e["field"]] = e["code"];
  EXPECT_EQ(codes["/legs/2/max_speed_m_s"], "range") << p.dump();
  EXPECT_EQ(codes["/legs/2/arrive_by_s"], "range");
  EXPECT_EQ(codes["/legs/3/max_speed_m_s"], "type");
  EXPECT_EQ(codes["/legs/3/arrive_by_s"], "range");
  EXPECT_EQ(codes.size(), 4u);
}

TEST(ScheduleHandler, ADeadlineTooShortIsNamedWithTheEarliestArrival) {
  json req = schedule_request();
  req["legs"].push_back({{"target_depth_m", 6.0}, {"dwell_s", 1.0}});
  req["legs"].push_back({{"target_depth_m", 9.0}, {"arrive_by_s", 45.0}});  // leg 3 starts after 45 s
  const json p = test::expect_problem(handle_schedule(req.dump()), 422);
  ASSERT_EQ(test::fields(p), std::vector<std::string>{"/legs/3/arrive_by_s"}) << p.dump();
  EXPECT_EQ(p["errors"][0]["code"], "deadline_too_short");
  // The message gives the leg's start and earliest arrival, which /schedule without the deadline confirms.
  req["legs"][3].erase("arrive_by_s");
  const json ok = json::parse(handle_schedule(req.dump()).body)["schedule"]["legs"][3];
  const std::string m = p["errors"][0]["message"];
  EXPECT_NE(m.find(format_exact(ok["start_s"].get<double>()) + " s"), std::string::npos) << m;
  EXPECT_NE(m.find(format_exact(ok["arrival_s"].get<double>()) + " s at the earliest"), std::string::npos) << m;
}

TEST(ScheduleHandler, AMoveTooSlowUnderALegsOwnLimitBlamesThatLimit) {
  json req = schedule_request();
  req["legs"][1]["max_speed_m_s"] = 1e-9;  // 8 m at a nanometre per second: 8e9 s
  json p = test::expect_problem(handle_schedule(req.dump()), 422);
  EXPECT_EQ(test::fields(p), std::vector<std::string>{"/legs/1/max_speed_m_s"}) << p.dump();
  EXPECT_EQ(p["errors"][0]["code"], "duration_too_long");
  req["legs"][1].erase("max_speed_m_s");
  req["max_speed_m_s"] = 1e-9;  // inherited from the request: the request's field is at fault
  p = test::expect_problem(handle_schedule(req.dump()), 422);
  EXPECT_EQ(test::fields(p), std::vector<std::string>{"/max_speed_m_s"}) << p.dump();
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
