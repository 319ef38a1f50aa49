// Precision: rest-to-rest minimum times against the textbook formulas of heave-model.md sections 4
// and 5 evaluated in long double (64-bit mantissa), where they are accurate, and against their
// large-distance asymptote beyond long double's exponent range. The planner's double results must
// agree to 1e-12 relative from micrometres to ocean depth.
#include <gtest/gtest.h>

#include <cmath>

#include "families.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

using ld = long double;

struct Forces {
  ld a, b, f2, F1;  // descent frame: push f2, brake F1
};

Forces frame(const HeaveModel& m, const ThrustLimits& u, double target) {
  const ld f2 = static_cast<ld>(u.max) - m.net_buoyancy, F1 = static_cast<ld>(m.net_buoyancy) - u.min;
  if (target > 0) return {m.inertia, m.drag, f2, F1};
  return {m.inertia, m.drag, F1, f2};  // ascent: the forces exchange roles
}

// Plan II, textbook form (section 4).
ld plan_ii_duration(const Forces& f, ld D) {
  const ld k2 = std::sqrt(f.b * f.f2) / f.a, k1 = std::sqrt(f.b * f.F1) / f.a;
  const ld L = 2 * f.b * D / f.a;
  if (L < 11000) {
    const ld em1 = std::expm1(L), E = std::exp(L);
    const ld ts = std::asinh(std::sqrt(f.F1 * em1 / (f.F1 + f.f2))) / k2;
    const ld tb = std::atan(std::sqrt(f.f2 * em1 / (f.f2 + f.F1 * E))) / k1;
    return ts + tb;
  }
  // Asymptote; its error is O(exp(-L)), far below any rounding here.
  const ld V2 = std::sqrt(f.f2 / f.b);
  return D / V2 + (std::log(2.0L) + 0.5L * std::log(f.F1 / (f.F1 + f.f2))) / k2 +
         std::atan(std::sqrt(f.f2 / f.F1)) / k1;
}

// Plan I, textbook form (section 5).
ld plan_i_duration(const Forces& f, ld D, ld vm) {
  const ld V2 = std::sqrt(f.f2 / f.b), V1 = std::sqrt(f.F1 / f.b);
  const ld k2 = std::sqrt(f.b * f.f2) / f.a, k1 = std::sqrt(f.b * f.F1) / f.a;
  const ld z1 = -(f.a / (2 * f.b)) * std::log1p(-f.b * vm * vm / f.f2);
  const ld z3 = (f.a / (2 * f.b)) * std::log1p(f.b * vm * vm / f.F1);
  return std::atanh(vm / V2) / k2 + (D - z1 - z3) / vm + std::atan(vm / V1) / k1;
}

TEST(Precision, RestToRestMatchesLongDoubleFromMicrometresToOceanDepth) {
  test::Family family(2);
  double worst = 0;
  for (int i = 0; i < 4000; ++i) {
    test::Case c = family.rest_to_rest();
    c.start = {0, 0};
    c.target = (family.coin() ? 1 : -1) * family.log_uniform(1e-6, 11000);
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    const ld ref = plan_ii_duration(frame(c.model, c.constraints.thrust, c.target), std::abs(c.target));
    const double rel = static_cast<double>(std::abs((r.plan.duration() - ref) / ref));
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-12) << "a=" << c.model.inertia << " b=" << c.model.drag << " N=" << c.model.net_buoyancy
                          << " u=" << c.constraints.thrust.min << ".." << c.constraints.thrust.max
                          << " ze=" << c.target;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Precision, SpeedLimitedCruiseMatchesLongDouble) {
  test::Family family(3);
  int cruises = 0;
  for (int i = 0; i < 3000; ++i) {
    test::Case c = family.rest_to_rest();
    c.start = {0, 0};
    c.target = (family.coin() ? 1 : -1) * family.log_uniform(1e-3, 11000);
    const Forces f = frame(c.model, c.constraints.thrust, c.target);
    const double v_push = static_cast<double>(std::sqrt(f.f2 / f.b));
    c.constraints.max_speed = v_push * family.uniform(0.01, 0.999);
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    if (r.plan.kind() != PlanKind::AccelerateCruiseBrake) continue;
    ++cruises;
    const ld ref = plan_i_duration(f, std::abs(c.target), c.constraints.max_speed);
    EXPECT_LE(static_cast<double>(std::abs((r.plan.duration() - ref) / ref)), 1e-12)
        << "ze=" << c.target << " vm=" << c.constraints.max_speed;
  }
  EXPECT_GT(cruises, 1000);
}

// Depth is a coordinate: the same move from a moving start takes the same time at the surface and
// 11 km down. Far from zero, ze - z0 is exact (Sterbenz), so the two requests are the same problem.
// Regression: after a stop phase the remaining distance was re-derived from rounded depths and
// micrometre moves far down lost six digits (found against a 50-digit reference).
TEST(Precision, MovingStartsTakeTheSameTimeAtAnyReferenceDepth) {
  test::Family family(11);
  int stops = 0;
  for (int i = 0; i < 4000; ++i) {
    test::Case c = family.any();
    const double z0 = (family.coin() ? 1 : -1) * family.uniform(5000, 11000);
    const double ze = z0 + (family.coin() ? 1 : -1) * family.log_uniform(1e-6, 1e3);
    const TimeOptimalPlanner planner(c.model, c.constraints);
    const PlanResult far = planner.plan({z0, c.start.velocity}, ze);
    const PlanResult near = planner.plan({0, c.start.velocity}, ze - z0);
    ASSERT_EQ(far.code, near.code);
    if (!far.ok()) continue;
    if (!far.plan.phases().empty() && far.plan.phases().front().kind == PhaseKind::Stop) ++stops;
    EXPECT_NEAR(far.plan.duration(), near.plan.duration(), 1e-12 * near.plan.duration())
        << "z0=" << z0 << " v0=" << c.start.velocity << " ze=" << ze << " vm=" << c.constraints.max_speed;
  }
  EXPECT_GT(stops, 1000);
}

TEST(Precision, PlanIAndPlanIIJoinContinuouslyAtTheCruiseThreshold) {
  const HeaveModel m{65.979, 131.0, 7.0};
  const Constraints c{{-30, 30}, 0.3};
  const TimeOptimalPlanner planner(m, c);
  const double threshold = planner.feasibility().descent.cruise_threshold;
  const Plan below = planner.plan({0, 0}, threshold * (1 - 1e-13)).plan;
  const Plan at = planner.plan({0, 0}, threshold).plan;
  const Plan above = planner.plan({0, 0}, threshold * (1 + 1e-13)).plan;
  EXPECT_EQ(below.kind(), PlanKind::AccelerateBrake);
  EXPECT_EQ(above.kind(), PlanKind::AccelerateCruiseBrake);
  EXPECT_NEAR(below.duration(), at.duration(), 1e-13 * at.duration());
  EXPECT_NEAR(above.duration(), at.duration(), 1e-13 * at.duration());
  EXPECT_NEAR(below.peak_speed(), 0.3, 1e-7);
}

}  // namespace
}  // namespace heave
