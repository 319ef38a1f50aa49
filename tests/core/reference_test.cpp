// The baseline references (fastest quintic, fastest filtered step) against independent computations:
// the thrust is reconstructed from the sampled depth alone by finite differences, and the fastest
// duration is found again by bisection on that dense check. Then the paper's argument in numbers: both
// baselines are slower than the time-optimal plan by the margins of heave-model.md section 7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "heave/planner.hpp"
#include "heave/reference.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};
const ThrustLimits kRemusThrust{-30.0, 30.0};
const HeaveModel kGeneric{150.0, 120.0, 10.0};
const ThrustLimits kGenericThrust{-70.0, 110.0};

// The thrust range a*z'' + b*z'|z'| + N over [t0, t1] reconstructed from depth samples only (central
// differences on `samples` + 1 points), i.e. what the motion needs, whatever produced it.
struct Range {
  double min = kInfinity, max = -kInfinity;
};
Range reconstructed_thrust(const HeaveModel& m, const std::function<double(double)>& depth, double t0, double t1,
                           int samples = 20000) {
  Range r;
  const double dt = (t1 - t0) / samples;
  for (int i = 1; i < samples; ++i) {
    const double t = t0 + i * dt;
    const double zm = depth(t - dt), z = depth(t), zp = depth(t + dt);
    const double v = (zp - zm) / (2 * dt), a = (zp - 2 * z + zm) / (dt * dt);
    const double u = m.inertia * a + m.drag * v * std::abs(v) + m.net_buoyancy;
    r.min = std::min(r.min, u);
    r.max = std::max(r.max, u);
  }
  return r;
}

// A filtered step needs its largest thrust at t = 0+: add a fine window at the start to the scan.
Range filtered_thrust(const HeaveModel& m, const std::function<double(double)>& depth, double span, int samples) {
  Range r = reconstructed_thrust(m, depth, 0.0, span, samples);
  const Range start = reconstructed_thrust(m, depth, 0.0, 1e-3 * span, 2000);
  return {std::min(r.min, start.min), std::max(r.max, start.max)};
}

// The test's own quintic and filtered step (the definitions, written again).
double quintic_depth(double z0, double ze, double T, double t) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  return z0 + (ze - z0) * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
}
double filtered_depth(double z0, double ze, double w, double t) {
  const double x = w * std::max(t, 0.0);
  return ze - (ze - z0) * (1 + x) * std::exp(-x);
}

bool inside(const Range& r, const ThrustLimits& t, double tol) { return r.min >= t.min - tol && r.max <= t.max + tol; }

// Bisection for the boundary between infeasible (lo) and feasible (hi) of a monotone predicate.
double bisect(const std::function<bool(double)>& feasible, double lo, double hi) {
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  return hi;
}

struct Case {
  HeaveModel model;
  ThrustLimits thrust;
  double z0, ze;
};

class Baselines : public ::testing::TestWithParam<Case> {};

TEST_P(Baselines, QuinticIsWithinTheBoundsTouchesOneAndIsTheFastestSo) {
  const Case c = GetParam();
  const QuinticDesign q = fastest_quintic(c.model, c.thrust, c.z0, c.ze);
  ASSERT_TRUE(q.ok());
  const double T = q.reference.duration;
  const double tol = 1e-4 * std::max(std::abs(c.thrust.min), std::abs(c.thrust.max));
  const Range r = reconstructed_thrust(c.model, [&](double t) { return q.reference.at(t).depth; }, 0.0, T);
  EXPECT_TRUE(inside(r, c.thrust, tol)) << r.min << " " << r.max;
  EXPECT_TRUE(r.max >= c.thrust.max - tol || r.min <= c.thrust.min + tol) << r.min << " " << r.max;
  // Independently: the shortest T whose densely checked motion stays in bounds, by bisection.
  const double t_min = bisect(
      [&](double t) {
        return inside(reconstructed_thrust(c.model, [&](double x) { return quintic_depth(c.z0, c.ze, t, x); }, 0.0, t, 4000),
                      c.thrust, 0.0);
      },
      0.3 * T, 3.0 * T);
  EXPECT_NEAR(T, t_min, 2e-4 * T);
}

TEST_P(Baselines, FilteredStepIsWithinTheBoundsTouchesOneAndIsTheFastestSo) {
  const Case c = GetParam();
  const FilteredStepDesign f = fastest_filtered_step(c.model, c.thrust, c.z0, c.ze, 0.01);
  ASSERT_TRUE(f.ok());
  const double w = f.reference.natural_frequency;
  const double tol = 1e-4 * std::max(std::abs(c.thrust.min), std::abs(c.thrust.max));
  const double span = 40.0 / w;
  const Range r = filtered_thrust(c.model, [&](double t) { return f.reference.at(t).depth; }, span, 40000);
  EXPECT_TRUE(inside(r, c.thrust, tol)) << r.min << " " << r.max;
  EXPECT_TRUE(r.max >= c.thrust.max - tol || r.min <= c.thrust.min + tol) << r.min << " " << r.max;
  const double w_max = bisect(
      [&](double x) {
        // feasible = slow enough: bisect on 1/w so that "feasible" is the upper side.
        const double ww = 1.0 / x;
        return inside(filtered_thrust(c.model, [&](double t) { return filtered_depth(c.z0, c.ze, ww, t); }, 40.0 / ww, 8000),
                      c.thrust, 0.0);
      },
      0.3 / w, 3.0 / w);
  EXPECT_NEAR(w, 1.0 / w_max, 2e-3 * w);
  // Its duration: the last instant outside the 1 cm band, found by scanning the depth itself.
  double last_outside = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double t = span * i / 200000.0;
    if (std::abs(filtered_depth(c.z0, c.ze, w, t) - c.ze) > 0.01) last_outside = t;
  }
  EXPECT_NEAR(f.reference.duration, last_outside, span / 200000.0 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Sets, Baselines,
                         ::testing::Values(Case{kRemus, kRemusThrust, 0.0, 1.0}, Case{kRemus, kRemusThrust, 0.0, 10.0},
                                           Case{kRemus, kRemusThrust, 5.0, 3.0}, Case{kRemus, {-20, 20}, 0.0, 2.0},
                                           Case{kGeneric, kGenericThrust, 0.0, 5.0},
                                           Case{kGeneric, kGenericThrust, 0.0, -5.0}));

// heave-model.md section 7: on the REMUS-like set (u in [-30, 30] N) the quintic took 42-83 % and the
// filtered step 190-260 % longer than the time-optimal plan. Measured here over 1..20 m (the range over
// which the quintic's quoted span is reached) with the filter's arrival at a 1 cm band: 42.3-83.1 % and
// 186.6-259.2 % (docs/simulation.md). The expected values below came from an independent dense scan
// (pure Python, 20001 samples of g, 200001 of h, bisection for the band) of the same definitions.
TEST(BaselineComparison, RemusReproducesTheSectionSevenMargins) {
  struct Expect {
    double depth, quintic, filtered;
  };
  const Expect expected[] = {{1.0, 0.4233, 2.165}, {2.0, 0.5574, 1.992}, {5.0, 0.7167, 1.866},
                             {10.0, 0.7896, 2.246}, {20.0, 0.8306, 2.592}};
  for (const Expect& e : expected) {
    const BaselineComparison b = compare_baselines(kRemus, kRemusThrust, 0.0, e.depth, 0.01);
    ASSERT_TRUE(b.ok());
    EXPECT_NEAR(b.quintic_excess(), e.quintic, 1e-3) << e.depth;
    EXPECT_NEAR(b.filtered_step_excess(), e.filtered, 2e-3) << e.depth;
    EXPECT_GE(b.quintic_excess(), 0.42);
    EXPECT_LE(b.quintic_excess(), 0.84);
    EXPECT_GE(b.filtered_step_excess(), 1.85);
    EXPECT_LE(b.filtered_step_excess(), 2.60);
  }
  // The reference value of section 8 for the time-optimal one.
  EXPECT_NEAR(compare_baselines(kRemus, kRemusThrust, 0.0, 10.0, 0.01).time_optimal, 25.0409, 5e-5);
}

TEST(BaselineComparison, GenericSetIsSlowerToo) {
  // The generic set of section 8 (u in [-70, 110] N), same independent scan: over 1..20 m the quintic
  // takes 20.9-74.5 % and the filtered step 200-243 % longer (docs/simulation.md).
  struct Expect {
    double depth, quintic, filtered;
  };
  const Expect expected[] = {{1.0, 0.2094, 2.1110}, {2.0, 0.2723, 2.3507}, {5.0, 0.4843, 2.2372},
                             {10.0, 0.6398, 2.0000}, {20.0, 0.7452, 2.4300}};
  for (const Expect& e : expected) {
    const BaselineComparison b = compare_baselines(kGeneric, kGenericThrust, 0.0, e.depth, 0.01);
    ASSERT_TRUE(b.ok());
    EXPECT_NEAR(b.quintic_excess(), e.quintic, 1e-3) << e.depth;
    EXPECT_NEAR(b.filtered_step_excess(), e.filtered, 2e-3) << e.depth;
  }
  EXPECT_NEAR(compare_baselines(kGeneric, kGenericThrust, 0.0, 5.0, 0.01).time_optimal, 7.1585, 5e-5);
}

TEST(BaselineComparison, DragFreeLimitOfTheQuinticIsAnalytic) {
  // Without drag (tiny depth change), g = a p'' with max p'' = 10/sqrt(3) at s = (3 - sqrt 3)/6 and
  // min -10/sqrt(3): T^2 = D a (10/sqrt 3) / min(f2, F1). Time-optimal: te^2 = 2 D a (1/f2 + 1/F1).
  const double d = 1e-6;
  const double f2 = 30 - 7.0, f1 = 7.0 + 30;
  const BaselineComparison b = compare_baselines(kRemus, kRemusThrust, 0.0, d, 1e-9);
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(b.quintic, std::sqrt(d * kRemus.inertia * (10 / std::sqrt(3.0)) / std::min(f2, f1)), 1e-6 * b.quintic);
  EXPECT_NEAR(b.time_optimal, std::sqrt(2 * d * kRemus.inertia * (1 / f2 + 1 / f1)), 1e-6 * b.time_optimal);
}

TEST(References, EvaluationMatchesTheDerivativesOfItsOwnDepth) {
  const QuinticDesign q = fastest_quintic(kRemus, kRemusThrust, 1.0, 6.0);
  const FilteredStepDesign f = fastest_filtered_step(kRemus, kRemusThrust, 1.0, 6.0, 0.01);
  const Plan plan = TimeOptimalPlanner(kRemus, Constraints{kRemusThrust}).plan({1.0, 0}, 6.0).plan;
  const Leg legs[] = {{3.0, 1.0}, {-2.0, 0.5}};
  const Schedule sched = plan_schedule(TimeOptimalPlanner(kRemus, Constraints{kRemusThrust}), {0, 0}, legs).schedule;
  for (const Reference& r : {Reference(q.reference), Reference(f.reference), Reference(plan), Reference(sched)}) {
    const double T = r.duration() * 1.2;
    const double h = 1e-4;
    for (int i = 1; i < 200; ++i) {
      const double t = T * i / 200.0 + 0.5e-4;  // off the switch instants of the plan and schedule
      const ReferencePoint p = r.at(t);
      const double v = (r.at(t + h).depth - r.at(t - h).depth) / (2 * h);
      EXPECT_NEAR(p.velocity, v, 1e-6) << name(r.kind()) << " t=" << t;
    }
  }
}

TEST(References, EnvelopeOfTheQuinticIsItsClosedForm) {
  const QuinticReference q{0.0, 4.0, 10.0};
  const Reference r(q);
  EXPECT_NEAR(r.peak_speed(), 15.0 / 8.0 * 4.0 / 10.0, 1e-12);
  EXPECT_NEAR(r.peak_acceleration(), 10.0 / std::sqrt(3.0) * 4.0 / 100.0, 1e-12);
  // The feedforward range of a fastest quintic for its own model reaches the bound it was designed on.
  const QuinticDesign d = fastest_quintic(kRemus, kRemusThrust, 0.0, 2.0);
  const ThrustLimits ff = Reference(d.reference).feedforward_range(kRemus);
  EXPECT_TRUE(std::abs(ff.max - 30.0) < 1e-9 || std::abs(ff.min + 30.0) < 1e-9) << ff.min << " " << ff.max;
  EXPECT_GE(ff.min, -30.0 - 1e-9);
  EXPECT_LE(ff.max, 30.0 + 1e-9);
}

TEST(References, PlanEnvelopeAndEventsComeFromItsPhases) {
  const Plan plan = TimeOptimalPlanner(kRemus, Constraints{kRemusThrust}).plan({0, 0}, 10.0).plan;
  const Reference r(plan);
  const ThrustLimits ff = r.feedforward_range(kRemus);
  EXPECT_NEAR(ff.min, -30.0, 1e-9);
  EXPECT_NEAR(ff.max, 30.0, 1e-9);
  // The peak speed is the switch speed, checked against a dense scan of the plan.
  // The largest |z''| is the right-hand limit at the switch: scan densely, plus that instant.
  double v = 0, acc = std::abs(plan.at(plan.switch_times()[0]).acceleration);
  for (int i = 0; i <= 100000; ++i) {
    const Sample s = plan.at(plan.duration() * i / 100000.0);
    v = std::max(v, std::abs(s.velocity));
    acc = std::max(acc, std::abs(s.acceleration));
  }
  EXPECT_NEAR(r.peak_speed(), v, 1e-9);
  EXPECT_NEAR(r.peak_acceleration(), acc, 1e-12);
  std::vector<double> events;
  r.events(1e9, events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], plan.switch_times()[0]);
  EXPECT_EQ(events[1], plan.duration());
  // Another model: a 20 % heavier vehicle would need more than the designed thrust.
  const ThrustLimits heavy = r.feedforward_range({kRemus.inertia * 1.2, kRemus.drag, kRemus.net_buoyancy});
  EXPECT_GT(heavy.max, 30.0);
  EXPECT_LT(heavy.min, -30.0);
}

TEST(References, ValidationRefusesEmptyAndDegenerateReferences) {
  EXPECT_EQ(Reference().validate(), ReturnCode::ReferenceInvalid);
  EXPECT_EQ(Reference(QuinticReference{0, 1, 0}).validate(), ReturnCode::ReferenceInvalid);
  EXPECT_EQ(Reference(QuinticReference{0, 1, -1}).validate(), ReturnCode::ReferenceInvalid);
  EXPECT_EQ(Reference(QuinticReference{0, 0, 0}).validate(), ReturnCode::Ok);
  EXPECT_EQ(Reference(FilteredStepReference{0, 1, 0, 0}).validate(), ReturnCode::ReferenceInvalid);
  EXPECT_EQ(Reference(StepReference{0, NAN}).validate(), ReturnCode::NonFiniteInput);
  EXPECT_EQ(Reference(StepReference{0, 3e4}).validate(), ReturnCode::DepthOutOfRange);
  EXPECT_EQ(fastest_quintic(kRemus, {30, -30}, 0, 1).code, ReturnCode::ThrustBoundsInverted);
  EXPECT_EQ(fastest_filtered_step(kRemus, kRemusThrust, 0, 1, 0.0).code, ReturnCode::ToleranceOutOfRange);
  EXPECT_EQ(fastest_filtered_step(kRemus, kRemusThrust, 0, 1, NAN).code, ReturnCode::NonFiniteInput);
  EXPECT_EQ(fastest_quintic(kRemus, kRemusThrust, 0, 2.1e4).code, ReturnCode::DepthOutOfRange);
  // No depth change: a zero-length reference that hovers.
  const QuinticDesign q = fastest_quintic(kRemus, kRemusThrust, 3, 3);
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(q.reference.duration, 0.0);
  EXPECT_EQ(Reference(q.reference).at(1.0).depth, 3.0);
}

TEST(References, FilteredStepSettlingTimeSolvesTheBandEquation) {
  for (double ratio : {0.5, 1e-2, 1e-6, 1e-12}) {
    const double t = FilteredStepReference::settling_time(1.0, 2.0, ratio);
    const double x = 2.0 * t;
    EXPECT_NEAR((1 + x) * std::exp(-x), ratio, 1e-12 * ratio + 1e-15) << ratio;
  }
  EXPECT_EQ(FilteredStepReference::settling_time(0.005, 2.0, 0.01), 0.0);
}

}  // namespace
}  // namespace heave
