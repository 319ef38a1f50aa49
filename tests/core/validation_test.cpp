#include <gtest/gtest.h>

#include <cmath>

#include "heave/planner.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};

ReturnCode status(const HeaveModel& m, const Constraints& c) { return TimeOptimalPlanner(m, c).status(); }

TEST(Validation, ModelOutOfDomainIsRefusedWithItsCode) {
  const Constraints c{{-30, 30}};
  EXPECT_EQ(status({0.0, 131, 7}, c), ReturnCode::InertiaOutOfRange);
  EXPECT_EQ(status({-5.0, 131, 7}, c), ReturnCode::InertiaOutOfRange);
  EXPECT_EQ(status({65, 0.0, 7}, c), ReturnCode::DragOutOfRange);
  EXPECT_EQ(status({65, -1.0, 7}, c), ReturnCode::DragOutOfRange);
  EXPECT_EQ(status({NAN, 131, 7}, c), ReturnCode::NonFiniteInput);
  EXPECT_EQ(status({65, INFINITY, 7}, c), ReturnCode::NonFiniteInput);
  EXPECT_EQ(status({65, 131, 2e6}, c), ReturnCode::ForceOutOfRange);
}

TEST(Validation, ThrustBoundsAreCheckedAgainstTheModel) {
  EXPECT_EQ(status(kRemus, {{30, -30}}), ReturnCode::ThrustBoundsInverted);
  EXPECT_EQ(status(kRemus, {{30, 30}}), ReturnCode::ThrustBoundsInverted);
  EXPECT_EQ(status(kRemus, {{8, 30}}), ReturnCode::HoverImpossible);
  EXPECT_EQ(status(kRemus, {{-30, 7}}), ReturnCode::HoverImpossible);
  EXPECT_EQ(status(kRemus, {{-30, 7 + 1e-6}}), ReturnCode::NetForceTooSmall);
  EXPECT_EQ(status(kRemus, {{-30, 30}, 0.0}), ReturnCode::SpeedLimitOutOfRange);
  EXPECT_EQ(status(kRemus, {{-30, 30}, -1.0}), ReturnCode::SpeedLimitOutOfRange);
  EXPECT_EQ(status(kRemus, {{-30, 30}, NAN}), ReturnCode::NonFiniteInput);
  EXPECT_EQ(status(kRemus, {{-30, 30}, kInfinity}), ReturnCode::Ok);
}

TEST(Validation, RequestsOutOfRangeAreRefused) {
  const TimeOptimalPlanner p(kRemus, {{-30, 30}});
  EXPECT_EQ(p.plan({0, 0}, 2.1e4).code, ReturnCode::DepthOutOfRange);
  EXPECT_EQ(p.plan({0, 60}, 1).code, ReturnCode::VelocityOutOfRange);
  EXPECT_EQ(p.plan({NAN, 0}, 1).code, ReturnCode::NonFiniteInput);
  EXPECT_EQ(p.plan_arrive_by({0, 0}, 1, -1).code, ReturnCode::DeadlineOutOfRange);
  EXPECT_EQ(p.plan_arrive_by({0, 0}, 1, INFINITY).code, ReturnCode::NonFiniteInput);
}

TEST(Validation, PhysicalParametersBuildTheModelOfTheSeed) {
  // Prestero's REMUS: m = 30.479 kg, -Z_wdot = 35.5 kg, -Z_w|w| = 131 kg/m, W = 299 N, B = 306 N.
  const PhysicalParameters p{30.479, 35.5, 131.0, 299.0, 306.0};
  EXPECT_EQ(validate(p), ReturnCode::Ok);
  const HeaveModel m = HeaveModel::from_physical(p);
  EXPECT_DOUBLE_EQ(m.inertia, 65.979);
  EXPECT_EQ(m.drag, 131.0);
  EXPECT_EQ(m.net_buoyancy, 7.0);
  EXPECT_EQ(validate(PhysicalParameters{0.0, 35.5, 131, 299, 306}), ReturnCode::MassOutOfRange);
  EXPECT_EQ(validate(PhysicalParameters{30, -1.0, 131, 299, 306}), ReturnCode::MassOutOfRange);
}

TEST(Validation, MarginInsideActuatorGivesDesignedBounds) {
  const ThrustLimits t = ThrustLimits::inside_actuator(-40, 40, 20);
  EXPECT_EQ(t.min, -20.0);
  EXPECT_EQ(t.max, 20.0);
}

TEST(Validation, EveryCodeHasAMessageAndAName) {
  for (int i = 0; i <= static_cast<int>(kLastReturnCode); ++i) {
    const auto c = static_cast<ReturnCode>(i);
    EXPECT_FALSE(message(c).empty());
    EXPECT_NE(name(c), "unknown");
  }
}

}  // namespace
}  // namespace heave
