// The reference values of heave-model.md section 8, computed there by independent means (adaptive
// ODE integration, bisection and direct collocation), quoted to 4 decimals.
#include <gtest/gtest.h>

#include "heave/planner.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{30.479 + 35.5, 131.0, 7.0};  // Prestero (2001)
const Constraints kRemusThrust{{-30.0, 30.0}};
const HeaveModel kGeneric{150.0, 120.0, 10.0};
const Constraints kGenericThrust{{-70.0, 110.0}};

struct Reference {
  double target, duration, switch_time;
};

class RemusRestToRest : public ::testing::TestWithParam<Reference> {};

TEST_P(RemusRestToRest, MatchesPublishedMinimumTimeAndSwitch) {
  const Reference r = GetParam();
  const PlanResult res = TimeOptimalPlanner(kRemus, kRemusThrust).plan({0, 0}, r.target);
  ASSERT_TRUE(res.ok());
  EXPECT_EQ(res.plan.kind(), PlanKind::AccelerateBrake);
  EXPECT_NEAR(res.plan.duration(), r.duration, 5e-5);
  if (r.switch_time > 0) {
    ASSERT_EQ(res.plan.switch_times().size(), 1u);
    EXPECT_NEAR(res.plan.switch_times()[0], r.switch_time, 5e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Section8, RemusRestToRest,
                         ::testing::Values(Reference{0.5, 2.2987, 1.7181}, Reference{2.0, 5.9483, 5.3157},
                                           Reference{10.0, 25.0409, 24.4082}, Reference{-2.0, 5.0512, -1}));

TEST(GenericVehicle, FiveMetreDescentMatchesPublishedMinimumTime) {
  const PlanResult res = TimeOptimalPlanner(kGeneric, kGenericThrust).plan({0, 0}, 5.0);
  ASSERT_TRUE(res.ok());
  EXPECT_NEAR(res.plan.duration(), 7.1585, 5e-5);
}

TEST(RemusRestToRest, DescentUsesMaxThenMinThrustAndAscentTheReverse) {
  const TimeOptimalPlanner planner(kRemus, kRemusThrust);
  const Plan down = planner.plan({0, 0}, 2.0).plan;
  ASSERT_EQ(down.phases().size(), 2u);
  EXPECT_EQ(down.phases()[0].thrust, 30.0);
  EXPECT_EQ(down.phases()[1].thrust, -30.0);
  const Plan up = planner.plan({0, 0}, -2.0).plan;
  ASSERT_EQ(up.phases().size(), 2u);
  EXPECT_EQ(up.phases()[0].thrust, -30.0);
  EXPECT_EQ(up.phases()[1].thrust, 30.0);
  EXPECT_EQ(up.at(up.duration() + 1).thrust, 7.0);  // hover: u = N
}

}  // namespace
}  // namespace heave
