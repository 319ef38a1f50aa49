// The set-point stream document (api/stream_codec.hpp): which set-points, at which times, with which
// values, and what is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "heave/api/handlers.hpp"
#include "heave/api/limits.hpp"
#include "heave/api/stream_codec.hpp"
#include "heave/planner.hpp"
#include "heave/presets.hpp"

namespace heave::api {
namespace {

using nlohmann::json;

json plan_doc(double target = 2.0) {
  return {
      {"vehicle", {{"preset", "remus-like"}}}, {"thrust", {{"min_n", -30}, {"max_n", 30}}}, {"target_depth_m", target}};
}

SetpointStream read_ok(const json& doc, StreamTransport t = StreamTransport::Http) {
  auto r = read_stream(doc.dump(), t);
  if (auto* p = std::get_if<Problem>(&r)) ADD_FAILURE() << p->to_json();
  return std::get<SetpointStream>(r);
}

Problem read_refused(const json& doc, StreamTransport t = StreamTransport::Http, std::optional<double> rate = {}) {
  auto r = read_stream(doc.dump(), t, rate);
  EXPECT_TRUE(std::holds_alternative<Problem>(r)) << doc.dump();
  return std::holds_alternative<Problem>(r) ? std::get<Problem>(r) : Problem{};
}

TEST(SetpointStream, TimesAreMultiplesOfThePeriodThenTheArrival) {
  json doc = plan_doc();
  doc["rate_hz"] = 10;
  const SetpointStream s = read_ok(doc);
  // The plan of the README's example: 5.948291187992135 s, so t = 0, 0.1, ..., 5.9 and the arrival.
  const double duration = 5.948291187992135;
  EXPECT_EQ(s.duration(), duration);
  ASSERT_EQ(s.count(), 61);
  for (std::int64_t i = 0; i + 1 < s.count(); ++i) EXPECT_EQ(s.at(i).time, static_cast<double>(i) / 10.0) << i;
  EXPECT_EQ(s.at(60).time, duration);
  EXPECT_EQ(s.at(60).depth, 2.0);
  EXPECT_EQ(s.at(60).velocity, 0.0);
  // The values are the plan's, from an independent call of the planner.
  const VehiclePreset& remus = *find_preset("remus-like");
  const PlanResult plan = TimeOptimalPlanner(remus.model(), Constraints{{-30, 30}}).plan({0, 0}, 2.0);
  for (std::int64_t i : {0, 17, 53, 59}) {
    const Sample expect = plan.plan.at(s.at(i).time);
    EXPECT_EQ(s.at(i).depth, expect.depth);
    EXPECT_EQ(s.at(i).velocity, expect.velocity);
    EXPECT_EQ(s.at(i).acceleration, expect.acceleration);
    EXPECT_EQ(s.at(i).thrust, expect.thrust);
  }
  EXPECT_EQ(
      json::parse(SetpointStream::line(s.at(0))),
      json::parse(R"({"time_s":0,"depth_m":0,"velocity_m_s":0,"acceleration_m_s2":0.3485957653192683,"thrust_n":30})"));
}

TEST(SetpointStream, ADurationOnTheGridEndsOnItOnceAndAZeroPlanHasOneSetpoint) {
  json doc = plan_doc(0.0);  // at the target at rest
  EXPECT_EQ(read_ok(doc).count(), 1);
  // Rates k / duration put the grid's point k on the duration or an ulp beside it: exactly on it,
  // the arrival is sent once; an ulp before, that point and the arrival; never a point after it.
  const double duration = 5.948291187992135;
  int exact = 0;
  for (int k = 1; k <= 40; ++k) {
    json at_rate = plan_doc();
    const double rate = k / duration;
    at_rate["rate_hz"] = rate;
    const SetpointStream s = read_ok(at_rate);
    const double tk = k / rate;
    exact += tk == duration ? 1 : 0;
    EXPECT_EQ(s.count(), tk < duration ? k + 2 : k + 1) << k;
    EXPECT_EQ(s.at(s.count() - 1).time, duration) << k;
    EXPECT_LT(s.at(s.count() - 2).time, duration) << k;
  }
  EXPECT_GT(exact, 0);  // the case the rule is for occurs
}

TEST(SetpointStream, SchedulesStreamTheirLegsAndDwells) {
  json doc = plan_doc();
  doc.erase("target_depth_m");
  doc["legs"] = json::array({{{"target_depth_m", 1}, {"dwell_s", 3}}, {{"target_depth_m", 0}}});
  doc["rate_hz"] = 4;
  const SetpointStream s = read_ok(doc);
  json as_schedule = doc;
  as_schedule.erase("rate_hz");
  as_schedule["samples"] = 0;
  const Response schedule = handle_schedule(as_schedule.dump());
  ASSERT_EQ(schedule.status, 200) << schedule.body;
  EXPECT_EQ(s.duration(), json::parse(schedule.body)["schedule"]["duration_s"].get<double>());
  EXPECT_EQ(json::parse(s.header())["kind"], "schedule");
  // Through the dwell the set-point hovers at the first target with u = N.
  const double arrival = json::parse(schedule.body)["schedule"]["legs"][0]["arrival_s"];
  const auto i = static_cast<std::int64_t>(std::ceil(arrival * 4)) + 1;
  EXPECT_EQ(s.at(i).depth, 1.0);
  EXPECT_EQ(s.at(i).thrust, 7.0);
}

TEST(SetpointStream, RefusesWithTheFieldAndTheLimit) {
  json zero = plan_doc();
  zero["rate_hz"] = 0;
  EXPECT_EQ(read_refused(zero).errors.at(0).field, "/rate_hz");
  json fast = plan_doc();
  fast["rate_hz"] = kMaxSetpointRateHz * 2;
  EXPECT_EQ(read_refused(fast).errors.at(0).field, "/rate_hz");
  json samples = plan_doc();
  samples["samples"] = 10;
  const Problem s = read_refused(samples);
  EXPECT_EQ(s.errors.at(0).field, "/samples");
  EXPECT_EQ(s.errors.at(0).code.name(), "not_applicable");
  json typo = plan_doc();
  typo["rate"] = 5;
  EXPECT_EQ(read_refused(typo).errors.at(0).field, "/rate");
  json no_wait = plan_doc();
  no_wait["no_wait"] = "yes";
  EXPECT_EQ(read_refused(no_wait).errors.at(0).field, "/no_wait");
  // Both the stream's and the plan's fields at fault: every one is named.
  json both = plan_doc();
  both["rate_hz"] = -1;
  both["thrust"] = {{"min_n", 8}, {"max_n", 30}};
  both["target_depth_m"] = "deep";
  EXPECT_GE(read_refused(both).errors.size(), 2u);
  // Over HTTP a stream lasts at most kMaxStreamDurationS; the CLI has only the set-point bound.
  json long_dive = plan_doc(3000.0);  // about 7200 s at 0.419 m/s
  long_dive["rate_hz"] = 1;
  const Problem http = read_refused(long_dive);
  EXPECT_NE(http.errors.at(0).message.find("3600"), std::string::npos) << http.errors.at(0).message;
  EXPECT_EQ(http.errors.at(0).code.name(), "too_expensive");
  EXPECT_GT(read_ok(long_dive, StreamTransport::Cli).count(), 7000);
  long_dive["rate_hz"] = 1000;
  const Problem many = read_refused(long_dive, StreamTransport::Cli);
  EXPECT_EQ(many.errors.at(0).field, "/rate_hz");
  EXPECT_NE(many.errors.at(0).message.find(std::to_string(kMaxStreamSetpoints)), std::string::npos);
  EXPECT_EQ(many.errors.at(0).code.name(), "too_many_setpoints");
  // The CLI's --rate replaces the document's rate and is named when at fault.
  EXPECT_EQ(read_refused(long_dive, StreamTransport::Cli, 1000.0).errors.at(0).field, "--rate");
  auto over = read_stream(long_dive.dump(), StreamTransport::Cli, 2.0);
  ASSERT_TRUE(std::holds_alternative<SetpointStream>(over));
  EXPECT_EQ(std::get<SetpointStream>(over).rate_hz(), 2.0);
}

}  // namespace
}  // namespace heave::api
