#include <gtest/gtest.h>

#include <cmath>

#include "heave/schedule.hpp"
#include "plant.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};

TEST(Schedule, LegsChainWithDwellsAndTotalsAddUp) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const Leg legs[] = {{10.0, 30.0}, {2.0, 5.0}, {2.0, 1.0}, {25.0, 0.0}};
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(r.ok());
  const auto s = r.schedule.legs();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].plan.duration(), planner.plan({0, 0}, 10.0).plan.duration());
  EXPECT_EQ(s[1].start_time, s[0].plan.duration() + 30.0);
  EXPECT_EQ(s[2].plan.kind(), PlanKind::AtTarget);  // already there
  double total = 0, impulse = 0;
  for (const ScheduledLeg& leg : s) {
    total += leg.plan.duration() + leg.dwell;
    impulse += leg.plan.energy().thrust_impulse + 7.0 * leg.dwell;
  }
  EXPECT_NEAR(r.schedule.duration(), total, 1e-12 * total);
  EXPECT_NEAR(r.schedule.energy().thrust_impulse, impulse, 1e-9 * impulse);
  // During a dwell the vehicle hovers at the target.
  const Sample dwell = r.schedule.at(s[0].arrival_time() + 10.0);
  EXPECT_EQ(dwell.depth, 10.0);
  EXPECT_EQ(dwell.velocity, 0.0);
  EXPECT_EQ(dwell.thrust, 7.0);
}

TEST(Schedule, ReplayOfTheWholeScheduleOnThePlantVisitsEveryTarget) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}, 0.35});
  const Leg legs[] = {{5.0, 2.0}, {-1.0, 0.0}, {8.0, 3.0}};
  const ScheduleResult r = plan_schedule(planner, {0, 0.2}, legs);
  ASSERT_TRUE(r.ok());
  State x{0, 0.2};
  for (const ScheduledLeg& leg : r.schedule.legs()) {
    x = test::replay(leg.plan, test::replay_step(leg.plan));
    EXPECT_NEAR(x.depth, leg.plan.target_depth(), 1e-8);
    EXPECT_NEAR(x.velocity, 0.0, 1e-8);
    x = test::integrate(kRemus, x, 7.0, leg.dwell, 1e-3);  // hover holds it
    EXPECT_NEAR(x.velocity, 0.0, 1e-8);
  }
}

TEST(Schedule, ABadLegIsNamedByItsIndex) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const Leg legs[] = {{10.0, 1.0}, {3e4, 0.0}};
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  EXPECT_EQ(r.code, ReturnCode::DepthOutOfRange);
  EXPECT_EQ(r.failed_leg, 1u);
  const Leg neg[] = {{10.0, -1.0}};
  EXPECT_EQ(plan_schedule(planner, {0, 0}, neg).code, ReturnCode::DwellOutOfRange);
  EXPECT_EQ(plan_schedule(planner, {0, 0}, {}).code, ReturnCode::ScheduleEmpty);
}

// A leg's own speed limit replaces the planner's for that leg only: replayed on the plant (RK4 of the
// thrust schedule alone), each leg arrives at rest and never exceeds the limit it was given.
TEST(Schedule, ALegsOwnSpeedLimitReplacesThePlannersForThatLegOnly) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}, 0.3});
  Leg legs[] = {{8.0, 1.0}, {2.0, 0.0}, {12.0, 0.0}};
  legs[1].max_speed = 0.15;  // slower than the planner's
  legs[2].max_speed = 0.4;   // faster than the planner's (the vehicle's terminal speed is 0.42 m/s)
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(r.ok());
  const double limits[] = {0.3, 0.15, 0.4};
  for (std::size_t i = 0; i < 3; ++i) {
    const Plan& plan = r.schedule.legs()[i].plan;
    EXPECT_EQ(plan.speed_limit(), limits[i]) << i;
    double peak = 0;
    const State end = test::replay(plan, test::replay_step(plan), [&](double, const State& x) {
      peak = std::max(peak, std::abs(x.velocity));
    });
    EXPECT_NEAR(end.depth, legs[i].target_depth, 1e-7) << i;
    EXPECT_NEAR(end.velocity, 0.0, 1e-7) << i;
    EXPECT_LE(peak, limits[i] * (1 + 1e-7)) << i;
    EXPECT_GT(peak, limits[i] * 0.999) << i;  // long enough moves to reach it: the limit binds
  }
}

// An arrive-by time is on the schedule's clock: the leg arrives then (a move from rest can always be
// slowed), the plant replay is at the target at rest at that instant, and a slightly lower limit
// than the one chosen would be late.
TEST(Schedule, ALegArrivesByItsDeadlineOnTheSchedulesClock) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  Leg legs[] = {{10.0, 20.0}, {3.0, 5.0}, {15.0, 0.0}};
  legs[1].arrive_by = 70.0;
  legs[2].arrive_by = 150.0;
  legs[2].max_speed = 0.35;  // the deadline's limit is at most the leg's own
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(r.ok());
  const auto s = r.schedule.legs();
  for (std::size_t i : {1u, 2u}) {
    EXPECT_NEAR(s[i].arrival_time(), *legs[i].arrive_by, 1e-9 * *legs[i].arrive_by) << i;
    EXPECT_LE(s[i].arrival_time(), *legs[i].arrive_by * (1 + 1e-15)) << i;
    EXPECT_EQ(s[i].arrive_by, legs[i].arrive_by);
    const Plan& plan = s[i].plan;
    const State end = test::replay(plan, test::replay_step(plan));
    EXPECT_NEAR(end.depth, legs[i].target_depth, 1e-7) << i;
    EXPECT_NEAR(end.velocity, 0.0, 1e-7) << i;
    EXPECT_LE(plan.speed_limit(), 0.35);
    const Plan slower = TimeOptimalPlanner(kRemus, Constraints{{-30, 30}, plan.speed_limit() * (1 - 1e-6)})
                            .plan(plan.start(), plan.target_depth())
                            .plan;
    EXPECT_GT(s[i].start_time + slower.duration(), *legs[i].arrive_by) << i;
  }
  EXPECT_FALSE(s[0].arrive_by.has_value());
  EXPECT_EQ(s[0].plan.duration(), planner.plan({0, 0}, 10.0).plan.duration());  // no deadline: fastest
}

// Arrivals copied from a printed schedule, given back as deadlines, reproduce it: every such deadline
// is met by the fastest plan (accepted to rounding, never refused).
TEST(Schedule, DeadlinesCopiedFromTheScheduleReproduceIt) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  Leg legs[] = {{1e-4, 3.0}, {250.0, 7.0}, {249.999, 0.0}, {0.5, 0.0}};
  const ScheduleResult fastest = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(fastest.ok());
  for (std::size_t i = 0; i < 4; ++i) legs[i].arrive_by = fastest.schedule.legs()[i].arrival_time();
  const ScheduleResult again = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(again.ok()) << name(again.code) << " at leg " << again.failed_leg;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(again.schedule.legs()[i].arrival_time(), fastest.schedule.legs()[i].arrival_time(),
                1e-12 * fastest.schedule.duration()) << i;
  }
}

TEST(Schedule, ADeadlineTooShortNamesTheLegAndItsEarliestArrival) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  Leg legs[] = {{10.0, 30.0}, {2.0, 0.0}};
  legs[1].arrive_by = 40.0;  // the first leg ends after 30 s of dwell plus its move
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  EXPECT_EQ(r.code, ReturnCode::DeadlineTooShort);
  EXPECT_EQ(r.failed_leg, 1u);
  EXPECT_EQ(r.failed_field, LegField::ArriveBy);
  const double start = planner.plan({0, 0}, 10.0).plan.duration() + 30.0;
  EXPECT_NEAR(r.failed_at, start + planner.plan({10, 0}, 2.0).plan.duration(), 1e-12 * start);
  legs[1].arrive_by = 10.0;  // before the leg even starts
  EXPECT_EQ(plan_schedule(planner, {0, 0}, legs).code, ReturnCode::DeadlineTooShort);
  legs[1].arrive_by = -1.0;
  EXPECT_EQ(plan_schedule(planner, {0, 0}, legs).code, ReturnCode::DeadlineOutOfRange);
  legs[1].arrive_by = std::nan("");
  EXPECT_EQ(plan_schedule(planner, {0, 0}, legs).failed_field, LegField::ArriveBy);
}

TEST(Schedule, ALegsSpeedLimitOutOfRangeIsNamed) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  for (double bad : {0.0, -0.1, 50.5, std::nan("")}) {
    Leg legs[] = {{10.0, 0.0}, {2.0, 0.0}};
    legs[1].max_speed = bad;
    const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.failed_leg, 1u);
    EXPECT_EQ(r.failed_field, LegField::MaxSpeed) << bad;
  }
}

}  // namespace
}  // namespace heave
