// Each case of the planner by name, with what a user would check on a plot.
#include <gtest/gtest.h>

#include <cmath>

#include "checks.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};
const Constraints kThrust{{-30, 30}};
const double kVDown = std::sqrt(23.0 / 131.0);  // terminal descent speed
const double kVUp = std::sqrt(37.0 / 131.0);    // terminal ascent speed

std::vector<PhaseKind> kinds(const Plan& p) {
  std::vector<PhaseKind> k;
  for (const Phase& ph : p.phases()) k.push_back(ph.kind);
  return k;
}

TEST(Cases, AtRestAtTheTargetHoversWithZeroDuration) {
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({5, 0}, 5).plan;
  EXPECT_EQ(p.kind(), PlanKind::AtTarget);
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_TRUE(p.phases().empty());
  const Sample s = p.at(3.0);
  EXPECT_EQ(s.depth, 5.0);
  EXPECT_EQ(s.velocity, 0.0);
  EXPECT_EQ(s.thrust, 7.0);
}

TEST(Cases, MovingAwayStopsWithTheThrustTowardsTheTargetThenComesBackWithOneSwitch) {
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({0, -0.3}, 2.0).plan;
  EXPECT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::Stop, PhaseKind::Accelerate, PhaseKind::Brake}));
  EXPECT_EQ(p.phases()[0].thrust, 30.0);
  EXPECT_EQ(p.phases()[1].thrust, 30.0);  // no switch at the reversal
  EXPECT_EQ(p.switch_times().size(), 1u);
  EXPECT_LT(p.phases()[0].end.depth, 0.0);  // went up before coming down
  EXPECT_EQ(p.phases()[0].end.velocity, 0.0);
  test::expect_plan_within_bounds(p, kThrust.thrust);
}

TEST(Cases, UnavoidableOvershootBrakesThroughTheTargetAndReturns) {
  // 1.2 m/s down with 0.1 m to go: the braking distance is longer than that.
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({1.9, 1.2}, 2.0).plan;
  EXPECT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::Stop, PhaseKind::Accelerate, PhaseKind::Brake}));
  EXPECT_GT(p.phases()[0].end.depth, 2.0);
  EXPECT_EQ(p.phases()[0].thrust, -30.0);
  EXPECT_EQ(p.phases()[1].thrust, -30.0);  // braking thrust carries on as the ascent's push
  EXPECT_EQ(p.phases()[2].thrust, 30.0);
  test::expect_plan_within_bounds(p, kThrust.thrust);
}

TEST(Cases, StartFasterThanTerminalSpeedKeepsPushThrustWhileDragSlowsTheVehicle) {
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({0, 2 * kVDown}, 0.6).plan;
  ASSERT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::Accelerate, PhaseKind::Brake}));
  EXPECT_EQ(p.phases()[0].thrust, 30.0);
  EXPECT_LT(p.phases()[0].end.velocity, 2 * kVDown);  // coth arc: the push thrust cannot hold that speed
  EXPECT_GT(p.phases()[0].end.velocity, kVDown);
  EXPECT_LT(p.at(0.1).acceleration, 0.0);
  test::expect_plan_within_bounds(p, kThrust.thrust);
}

TEST(Cases, StartFasterThanTheSpeedLimitSlowsToTheLimitFirst) {
  const Constraints limited{{-30, 30}, 0.2};
  const Plan p = TimeOptimalPlanner(kRemus, limited).plan({0, 0.4}, 20.0).plan;
  EXPECT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::SlowDown, PhaseKind::Cruise, PhaseKind::Brake}));
  EXPECT_NEAR(p.phases()[0].end.velocity, 0.2, 1e-15);
  EXPECT_EQ(p.phases()[0].thrust, -30.0);
  EXPECT_NEAR(p.phases()[1].thrust, 7.0 + 131.0 * 0.04, 1e-12);
  EXPECT_EQ(p.kind(), PlanKind::AccelerateCruiseBrake);
  test::expect_plan_within_bounds(p, limited.thrust);
}

TEST(Cases, AscentCruiseThrustIsBuoyancyMinusDrag) {
  const Constraints limited{{-30, 30}, 0.3};
  const Plan p = TimeOptimalPlanner(kRemus, limited).plan({20, 0}, 0).plan;
  ASSERT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::Accelerate, PhaseKind::Cruise, PhaseKind::Brake}));
  EXPECT_NEAR(p.phases()[1].thrust, 7.0 - 131.0 * 0.09, 1e-12);
  EXPECT_NEAR(p.phases()[1].start.velocity, -0.3, 1e-15);
  EXPECT_EQ(p.switch_times().size(), 2u);
}

TEST(Cases, MovingAtTheTargetOvershootsAndReturns) {
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({3, -0.2}, 3).plan;
  EXPECT_EQ(p.phases()[0].kind, PhaseKind::Stop);
  EXPECT_LT(p.phases()[0].end.depth, 3.0);
  EXPECT_GT(p.duration(), 0.0);
  EXPECT_EQ(p.at(p.duration()).depth, 3.0);
}

TEST(Cases, StateOnTheBrakingCurveBrakesAtOnceWithoutASpuriousReversal) {
  const TimeOptimalPlanner planner(kRemus, kThrust);
  const Plan p = planner.plan({0, 0}, 10.0).plan;
  const double t = 0.5 * (p.switch_times()[0] + p.duration());
  const Sample s = p.at(t);
  const Plan again = planner.plan({s.depth, s.velocity}, 10.0).plan;
  ASSERT_EQ(kinds(again), (std::vector<PhaseKind>{PhaseKind::Brake}));
  EXPECT_NEAR(again.duration(), p.duration() - t, 1e-12 * p.duration());
}

TEST(Cases, AtTerminalSpeedTheAccelerateArcIsACruiseAtThatSpeed) {
  const Plan p = TimeOptimalPlanner(kRemus, kThrust).plan({0, kVDown}, 100.0).plan;
  ASSERT_EQ(kinds(p), (std::vector<PhaseKind>{PhaseKind::Accelerate, PhaseKind::Brake}));
  EXPECT_NEAR(p.at(10.0).velocity, kVDown, 1e-14);
  EXPECT_NEAR(p.at(10.0).depth, 10.0 * kVDown, 1e-12);
}

TEST(Cases, SpeedLimitAboveTerminalSpeedChangesNothing) {
  const Plan free = TimeOptimalPlanner(kRemus, kThrust).plan({0, 0}, 30.0).plan;
  const Plan limited = TimeOptimalPlanner(kRemus, Constraints{{-30, 30}, 1.1 * kVUp}).plan({0, 0}, 30.0).plan;
  EXPECT_EQ(free.duration(), limited.duration());
  EXPECT_EQ(limited.kind(), PlanKind::AccelerateBrake);
}

TEST(Cases, EnergyIsTheIntegralOfTheFeedforwardThrust) {
  const Plan p = TimeOptimalPlanner(kRemus, Constraints{{-30, 30}, 0.3}).plan({0, 0}, 10.0).plan;
  // Trapezoidal integral of the sampled thrust (the thrust is piecewise constant; fine samples).
  const int n = 200000;
  double impulse = 0, squared = 0;
  for (int i = 0; i < n; ++i) {
    const double u = p.at((i + 0.5) * p.duration() / n).thrust;
    impulse += std::abs(u) * p.duration() / n;
    squared += u * u * p.duration() / n;
  }
  EXPECT_NEAR(p.energy().thrust_impulse, impulse, 1e-4 * impulse);
  EXPECT_NEAR(p.energy().thrust_squared, squared, 1e-4 * squared);
}

}  // namespace
}  // namespace heave
