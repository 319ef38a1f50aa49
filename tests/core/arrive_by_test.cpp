#include <gtest/gtest.h>

#include "checks.hpp"
#include "families.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};
const Constraints kThrust{{-30, 30}};

TEST(ArriveBy, ArrivesExactlyByTheDeadlineWithTheLowestSpeedLimit) {
  const TimeOptimalPlanner planner(kRemus, kThrust);
  const double t_min = planner.plan({0, 0}, 20.0).plan.duration();
  const PlanResult r = planner.plan_arrive_by({0, 0}, 20.0, 1.5 * t_min);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(r.plan.duration(), 1.5 * t_min);
  EXPECT_NEAR(r.plan.duration(), 1.5 * t_min, 1e-9 * t_min);
  EXPECT_EQ(r.plan.kind(), PlanKind::AccelerateCruiseBrake);
  // The lowest: a limit a little lower is late.
  const double vm = r.plan.speed_limit();
  const Plan slower = TimeOptimalPlanner(kRemus, Constraints{kThrust.thrust, vm * (1 - 1e-6)}).plan({0, 0}, 20.0).plan;
  EXPECT_GT(slower.duration(), 1.5 * t_min);
  EXPECT_LT(r.plan.energy().thrust_squared, planner.plan({0, 0}, 20.0).plan.energy().thrust_squared);
}

TEST(ArriveBy, DeadlineShorterThanTheMinimumIsRefused) {
  const TimeOptimalPlanner planner(kRemus, kThrust);
  const double t_min = planner.plan({0, 0}, 2.0).plan.duration();
  EXPECT_EQ(planner.plan_arrive_by({0, 0}, 2.0, 0.99 * t_min).code, ReturnCode::DeadlineTooShort);
  const PlanResult at_min = planner.plan_arrive_by({0, 0}, 2.0, t_min);
  ASSERT_TRUE(at_min.ok());
  EXPECT_EQ(at_min.plan.duration(), t_min);
}

TEST(ArriveBy, RandomFamilyMeetsEveryFeasibleDeadline) {
  test::Family f(17);
  for (int i = 0; i < 300; ++i) {
    const test::Case c = f.any();
    const TimeOptimalPlanner planner(c.model, c.constraints);
    const Plan fastest = planner.plan(c.start, c.target).plan;
    const double deadline = fastest.duration() * f.uniform(1.0, 4.0);
    const PlanResult r = planner.plan_arrive_by(c.start, c.target, deadline);
    ASSERT_TRUE(r.ok()) << i;
    EXPECT_LE(r.plan.duration(), deadline);
    if (r.plan.speed_limit() < fastest.peak_speed()) {
      EXPECT_NEAR(r.plan.duration(), deadline, 1e-9 * deadline) << i;
    }
    test::expect_plan_within_bounds(r.plan, c.constraints.thrust, 32);
  }
}

}  // namespace
}  // namespace heave
