// POST /api/v1/plan through its handler: answers equal the library's, every invalid field is named.
#include <gtest/gtest.h>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/planner.hpp"
#include "support_api.hpp"

namespace heave::api {
namespace {

using test::fields;
using test::json;

const HeaveModel kRemus{65.979, 131.0, 7.0};

json ok(const json& request) {
  const Response r = handle_plan(request.dump());
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  return json::parse(r.body);
}

json refused(const json& request, int status = 422) { return test::expect_problem(handle_plan(request.dump()), status); }

TEST(PlanHandler, AnswerEqualsTheLibrarysPlanToTheLastBit) {
  json req = test::remus_request(10.0);
  req["start"] = {{"depth_m", 1.0}, {"velocity_m_s", -0.2}};
  req["max_speed_m_s"] = 0.35;
  const json res = ok(req);
  const Plan plan = TimeOptimalPlanner(kRemus, Constraints{{-30, 30}, 0.35}).plan({1.0, -0.2}, 10.0).plan;
  EXPECT_EQ(res["plan"]["duration_s"].get<double>(), plan.duration());
  EXPECT_EQ(res["plan"]["kind"], "accelerate_cruise_brake");
  ASSERT_EQ(res["plan"]["phases"].size(), plan.phases().size());
  for (std::size_t i = 0; i < plan.phases().size(); ++i) {
    EXPECT_EQ(res["plan"]["phases"][i]["end_s"].get<double>(), plan.phases()[i].end_time);
    EXPECT_EQ(res["plan"]["phases"][i]["thrust_n"].get<double>(), plan.phases()[i].thrust);
  }
  EXPECT_EQ(res["plan"]["energy_thrust_squared_n2_s"].get<double>(), plan.energy().thrust_squared);
  const json& s = res["samples"];
  ASSERT_EQ(s["count"], kDefaultSamples);
  for (const char* col : {"time_s", "depth_m", "velocity_m_s", "acceleration_m_s2", "thrust_n"}) {
    ASSERT_EQ(s[col].size(), static_cast<std::size_t>(kDefaultSamples)) << col;
  }
  EXPECT_EQ(s["time_s"][0].get<double>(), 0.0);
  EXPECT_EQ(s["time_s"][kDefaultSamples - 1].get<double>(), plan.duration());  // includes the arrival
  EXPECT_EQ(s["depth_m"][0].get<double>(), 1.0);
  EXPECT_EQ(s["depth_m"][kDefaultSamples - 1].get<double>(), 10.0);
  for (int i = 0; i < kDefaultSamples; ++i) {
    const Sample x = plan.at(s["time_s"][i].get<double>());
    EXPECT_EQ(s["depth_m"][i].get<double>(), x.depth);
    EXPECT_EQ(s["velocity_m_s"][i].get<double>(), x.velocity);
  }
  test::expect_all_finite(res);
}

// The samples come from Plan::sample (one walk over the phases); every column must be at() of its
// time to the last bit, at the most samples a response may hold and on a plan of three phases with a
// reversal (a start moving away from the target), where a walk that missed a phase would show.
TEST(PlanHandler, EverySampleIsThePlansStateAtItsTimeToTheLastBit) {
  json req = test::remus_request(10.0);
  req["start"] = {{"depth_m", 1.0}, {"velocity_m_s", -0.2}};
  req["max_speed_m_s"] = 0.35;
  req["samples"] = kMaxSamples;
  const json res = ok(req);
  const Plan plan = TimeOptimalPlanner(kRemus, Constraints{{-30, 30}, 0.35}).plan({1.0, -0.2}, 10.0).plan;
  ASSERT_GE(plan.phases().size(), 3U);
  const json& s = res["samples"];
  ASSERT_EQ(s["count"], kMaxSamples);
  for (int i = 0; i < kMaxSamples; ++i) {
    const double t = s["time_s"][i].get<double>();
    ASSERT_EQ(t, i + 1 == kMaxSamples ? plan.duration() : plan.duration() * i / (kMaxSamples - 1)) << i;
    const Sample x = plan.at(t);
    ASSERT_EQ(s["depth_m"][i].get<double>(), x.depth) << i;
    ASSERT_EQ(s["velocity_m_s"][i].get<double>(), x.velocity) << i;
    ASSERT_EQ(s["acceleration_m_s2"][i].get<double>(), x.acceleration) << i;
    ASSERT_EQ(s["thrust_n"][i].get<double>(), x.thrust) << i;
  }
}

TEST(PlanHandler, PhysicalPresetAndActuatorFormsGiveTheSameVehicle) {
  const json coeff = ok(test::remus_request(2.0));
  json physical = test::remus_request(2.0);
  physical["vehicle"] = {{"mass_kg", 30.479}, {"added_mass_kg", 35.5}, {"drag_kg_per_m", 131.0},
                         {"weight_n", 299.0}, {"buoyancy_n", 306.0}};
  json preset = test::remus_request(2.0);
  preset["vehicle"] = {{"preset", "remus-like"}};
  preset["thrust"] = {{"actuator_min_n", -40.0}, {"actuator_max_n", 40.0}, {"margin_n", 10.0}};
  EXPECT_NEAR(ok(physical)["plan"]["duration_s"].get<double>(), coeff["plan"]["duration_s"].get<double>(), 1e-12);
  EXPECT_NEAR(ok(preset)["plan"]["duration_s"].get<double>(), coeff["plan"]["duration_s"].get<double>(), 1e-12);
  EXPECT_EQ(ok(preset)["feasibility"]["designed_thrust"]["max_n"], 30.0);
  EXPECT_EQ(ok(preset)["feasibility"]["actuator_thrust"]["max_n"], 40.0);
  EXPECT_FALSE(coeff["feasibility"].contains("actuator_thrust"));
}

TEST(PlanHandler, ArriveByReturnsTheSlowestPlanThatStillArrivesInTime) {
  json req = test::remus_request(20.0);
  const double t_min = ok(req)["plan"]["duration_s"];
  req["arrive_by_s"] = 2 * t_min;
  const json res = ok(req);
  EXPECT_LE(res["plan"]["duration_s"].get<double>(), 2 * t_min);
  EXPECT_NEAR(res["plan"]["duration_s"].get<double>(), 2 * t_min, 1e-9 * t_min);
  EXPECT_LT(res["plan"]["speed_limit_m_s"].get<double>(), 0.3);
  // The feasibility report is of the limit found.
  EXPECT_EQ(res["feasibility"]["descent"]["speed_limit_binds"], true);
  EXPECT_EQ(res["feasibility"]["descent"]["cruise_speed_m_s"], res["plan"]["speed_limit_m_s"]);
  req["arrive_by_s"] = 0.5 * t_min;
  const json p = refused(req);
  EXPECT_EQ(fields(p), std::vector<std::string>{"/arrive_by_s"});
  EXPECT_NE(p["errors"][0]["message"].get<std::string>().find("minimum time"), std::string::npos);
}

// Regression: the message printed both times to ten digits, so a deadline a few picoseconds short
// read "5.948291188 s is shorter than the minimum time 5.948291188 s".
TEST(PlanHandler, ADeadlineJustShortOfTheMinimumShowsTheDifference) {
  json req = test::remus_request(2.0);
  const double t_min = ok(req)["plan"]["duration_s"];
  req["arrive_by_s"] = t_min - 1e-11;
  const json p = refused(req);
  ASSERT_EQ(fields(p), std::vector<std::string>{"/arrive_by_s"});
  const std::string m = p["errors"][0]["message"];
  const auto number_after = [&](const std::string& prefix) {
    const std::size_t at = m.find(prefix);
    EXPECT_NE(at, std::string::npos) << m;
    return std::stod(m.substr(at == 0 ? 0 : at + prefix.size()));
  };
  EXPECT_EQ(number_after(""), req["arrive_by_s"].get<double>()) << m;
  EXPECT_EQ(number_after("minimum time "), t_min) << m;
}

// Regression: a plan too long because of its speed limit named the target depth.
TEST(PlanHandler, APlanTooLongBecauseOfItsSpeedLimitNamesTheLimit) {
  json req = test::remus_request(2.0);
  req["max_speed_m_s"] = 1e-300;
  const json p = refused(req);
  EXPECT_EQ(fields(p), std::vector<std::string>{"/max_speed_m_s"});
  EXPECT_EQ(p["errors"][0]["code"], "duration_too_long");
  EXPECT_NE(p["errors"][0]["message"].get<std::string>().find("10000000 s"), std::string::npos);
  req["max_speed_m_s"] = 5e-324;  // so slow the duration overflows: still a clear message, no "inf"
  const json q = refused(req);
  EXPECT_EQ(fields(q), std::vector<std::string>{"/max_speed_m_s"});
  EXPECT_EQ(q["errors"][0]["message"].get<std::string>().find("inf"), std::string::npos) << q.dump();
}

TEST(PlanHandler, EveryInvalidFieldIsNamedInOneResponse) {
  json req = test::remus_request(1.0);
  req["vehicle"]["inertia_kg"] = 0.0;
  req["vehicle"]["drag_kg_per_m"] = "big";
  req["thrust"].erase("max_n");
  req["target_depth_m"] = 3e4;
  req["samples"] = 1;
  req["colour"] = "red";
  const json p = refused(req);
  const auto f = fields(p);
  for (const char* want : {"/vehicle/inertia_kg", "/vehicle/drag_kg_per_m", "/thrust/max_n", "/target_depth_m",
                           "/samples", "/colour"}) {
    EXPECT_NE(std::find(f.begin(), f.end(), want), f.end()) << want << " in " << p.dump();
  }
  EXPECT_EQ(p["errors"].size(), 6u);
}

struct BadField {
  const char* name;
  json patch;  // merged into the REMUS request
  const char* field;
  const char* code;
};

void PrintTo(const BadField& b, std::ostream* os) { *os << b.name; }

class PlanHandlerRefuses : public ::testing::TestWithParam<BadField> {};

TEST_P(PlanHandlerRefuses, NamesTheFieldAndTheReason) {
  json req = test::remus_request(2.0);
  req.merge_patch(GetParam().patch);
  const json p = refused(req);
  ASSERT_EQ(p["errors"].size(), 1u) << p.dump();
  EXPECT_EQ(p["errors"][0]["field"], GetParam().field);
  EXPECT_EQ(p["errors"][0]["code"], GetParam().code);
  EXPECT_FALSE(p["errors"][0]["message"].get<std::string>().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Fields, PlanHandlerRefuses,
    ::testing::Values(
        BadField{"missing_target", json{{"target_depth_m", nullptr}}, "/target_depth_m", "required"},
        BadField{"string_target", json{{"target_depth_m", "deep"}}, "/target_depth_m", "type"},
        BadField{"negative_drag", json{{"vehicle", {{"drag_kg_per_m", -1}}}}, "/vehicle/drag_kg_per_m", "range"},
        BadField{"huge_inertia", json{{"vehicle", {{"inertia_kg", 1e9}}}}, "/vehicle/inertia_kg", "range"},
        BadField{"hover_impossible_low", json{{"thrust", {{"min_n", 8}}}}, "/thrust/min_n", "hover_impossible"},
        BadField{"hover_impossible_high", json{{"thrust", {{"max_n", 6}}}}, "/thrust/max_n", "hover_impossible"},
        BadField{"inverted", json{{"thrust", {{"min_n", 40}, {"max_n", 30}}}}, "/thrust/min_n", "thrust_bounds_inverted"},
        BadField{"net_force_tiny", json{{"thrust", {{"max_n", 7.000001}}}}, "/thrust/max_n", "net_force_too_small"},
        BadField{"zero_speed_limit", json{{"max_speed_m_s", 0}}, "/max_speed_m_s", "range"},
        BadField{"fast_start", json{{"start", {{"velocity_m_s", 51}}}}, "/start/velocity_m_s", "range"},
        BadField{"start_unknown", json{{"start", {{"speed", 1}}}}, "/start/speed", "unknown_field"},
        BadField{"start_not_object", json{{"start", 3}}, "/start", "type"},
        BadField{"samples_too_many", json{{"samples", 20001}}, "/samples", "range"},
        BadField{"samples_fraction", json{{"samples", 10.5}}, "/samples", "type"},
        BadField{"samples_negative", json{{"samples", -3}}, "/samples", "range"},
        BadField{"arrive_by_negative", json{{"arrive_by_s", -1}}, "/arrive_by_s", "range"},
        BadField{"unknown_preset", json{{"vehicle", {{"preset", "nautilus"}, {"inertia_kg", nullptr},
                                                     {"drag_kg_per_m", nullptr}, {"net_buoyancy_n", nullptr}}}},
                 "/vehicle/preset", "choice"},
        BadField{"margin_too_big", json{{"thrust", {{"min_n", nullptr}, {"max_n", nullptr}, {"actuator_min_n", -10},
                                                    {"actuator_max_n", 10}, {"margin_n", 10}}}},
                 "/thrust/margin_n", "range"},
        BadField{"actuator_inverted_with_margin",
                 json{{"thrust", {{"min_n", nullptr}, {"max_n", nullptr}, {"actuator_min_n", 40}, {"actuator_max_n", -40},
                                  {"margin_n", 0}}}},
                 "/thrust/actuator_min_n", "thrust_bounds_inverted"},
        BadField{"hover_impossible_margin", json{{"thrust", {{"min_n", nullptr}, {"max_n", nullptr}, {"actuator_min_n", -10},
                                                             {"actuator_max_n", 10}, {"margin_n", 4}}}},
                 "/thrust/actuator_max_n", "hover_impossible"},
        BadField{"physical_zero_mass", json{{"vehicle", {{"inertia_kg", nullptr}, {"net_buoyancy_n", nullptr}, {"mass_kg", 0},
                                                        {"added_mass_kg", 1}, {"weight_n", 1}, {"buoyancy_n", 1}}}},
                 "/vehicle/mass_kg", "range"},
        BadField{"too_long", json{{"thrust", {{"max_n", 7.0001}}}, {"target_depth_m", 20000}}, "/target_depth_m",
                 "duration_too_long"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(PlanHandler, MalformedJsonIsA400WithTheByteOffset) {
  for (const char* body : {"", "{", "{\"vehicle\":}", "[1,2", "nul", "{\"a\":1}}", "{\"x\": NaN}", "{\"x\": 1e999 1}"}) {
    const json p = test::expect_problem(handle_plan(body), 400);
    EXPECT_EQ(p["type"], "urn:heave:problem:malformed-json") << body;
    // The library's internal error codes stay inside: "[json.exception.parse_error.101] ..."
    EXPECT_EQ(p["detail"].get<std::string>().find("json.exception"), std::string::npos) << p["detail"];
  }
}

// A number too large for a double is the field's error (422 at its pointer), not an unreadable
// document; inside a string it is just text.
TEST(PlanHandler, ANumberBeyondADoubleIsRefusedAtItsField) {
  for (const char* number : {"1e999", "-1e999", "1E+400", "123456789e999"}) {
    json req = test::remus_request(10.0);
    std::string body = req.dump();
    const std::string key = "\"target_depth_m\":";
    const std::size_t at = body.find(key) + key.size();
    body.replace(at, body.find_first_of(",}", at) - at, number);
    const json p = test::expect_problem(handle_plan(body), 422);
    ASSERT_EQ(test::fields(p), std::vector<std::string>{"/target_depth_m"}) << number;
    EXPECT_EQ(p["errors"][0]["code"], "range");
    EXPECT_NE(p["errors"][0]["message"].get<std::string>().find("too large"), std::string::npos) << p;
    EXPECT_EQ(p.dump().find("json.exception"), std::string::npos);
  }
  json req = test::remus_request(10.0);
  std::string body = req.dump();
  body.insert(1, "\"1e999\":1e999,\"samples\":5e400,");  // an unknown key named 1e999 (a string) holding it, and samples
  const json p = test::expect_problem(handle_plan(body), 422);
  const auto f = test::fields(p);
  EXPECT_NE(std::find(f.begin(), f.end(), "/samples"), f.end()) << p;
  EXPECT_NE(std::find(f.begin(), f.end(), "/1e999"), f.end()) << p;
}

// JSON Schema's integer is a number with an integral value: 3.0 is 3, 3.5 is refused.
TEST(PlanHandler, AnIntegerFieldAcceptsAnIntegralNumberWrittenWithAFraction) {
  json req = test::remus_request(10.0);
  req["samples"] = 3;
  const json as_int = json::parse(handle_plan(req.dump()).body);
  std::string body = req.dump();
  const std::size_t at = body.find("\"samples\":3") + std::string("\"samples\":3").size();
  body.insert(at, ".0");
  const api::Response r = handle_plan(body);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(json::parse(r.body), as_int);
  body.replace(at, 2, ".5");
  const json p = test::expect_problem(handle_plan(body), 422);
  EXPECT_EQ(test::fields(p), std::vector<std::string>{"/samples"});
  EXPECT_EQ(p["errors"][0]["code"], "type");
}

// Regression for the fuzz finding pinned in fuzz/corpus/plan/regression-invalid-utf8-echoed-in-parse-error.
TEST(PlanHandler, InvalidUtf8InTheBodyGivesAValidProblemDocument) {
  const json p = test::expect_problem(handle_plan("{\"vehicle\": {\"drag_k\xff\xff\": 1}}"), 400);
  EXPECT_EQ(p["type"], "urn:heave:problem:malformed-json");
  const json q = test::expect_problem(handle_plan("{\"\xc3\xa9\": 1}"), 422);  // valid UTF-8 key, unknown field
  const auto f = test::fields(q);
  EXPECT_NE(std::find(f.begin(), f.end(), "/\xc3\xa9"), f.end());
}

TEST(PlanHandler, DeepNestingIsRefusedWithoutRecursion) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const json p = test::expect_problem(handle_plan(deep), 400);
  EXPECT_NE(p["detail"].get<std::string>().find("nesting"), std::string::npos);
}

TEST(PlanHandler, TopLevelMustBeAnObject) {
  for (const char* body : {"[]", "3", "\"plan\"", "null"}) test::expect_problem(handle_plan(body), 422);
}

TEST(PlanHandler, SamplesZeroOmitsTheColumnsAndAtTargetGivesOneSample) {
  json req = test::remus_request(2.0);
  req["samples"] = 0;
  EXPECT_FALSE(ok(req).contains("samples"));
  json at = test::remus_request(0.0);
  at["samples"] = 50;
  const json res = ok(at);
  EXPECT_EQ(res["plan"]["kind"], "at_target");
  EXPECT_EQ(res["samples"]["count"], 1);
}

}  // namespace
}  // namespace heave::api
