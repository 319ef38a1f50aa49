#include <gtest/gtest.h>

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

}  // namespace
}  // namespace heave
