// Replays plans on the plant with RK4 under their own piecewise-constant thrust: the vehicle must
// land at the target at rest and follow the closed-form trajectory on the way.
#include <gtest/gtest.h>

#include <cmath>

#include "checks.hpp"
#include "families.hpp"
#include "heave/planner.hpp"
#include "plant.hpp"

namespace heave {
namespace {

struct ReplayError {
  double landing_depth = 0, landing_velocity = 0, path_depth = 0, path_velocity = 0;
};

ReplayError replay_error(const Plan& plan, double step) {
  ReplayError e;
  const State end = test::replay(plan, step, [&](double t, const State& x) {
    const Sample s = plan.at(t);
    e.path_depth = std::max(e.path_depth, std::abs(s.depth - x.depth));
    e.path_velocity = std::max(e.path_velocity, std::abs(s.velocity - x.velocity));
  });
  e.landing_depth = std::abs(end.depth - plan.target_depth());
  e.landing_velocity = std::abs(end.velocity);
  return e;
}

// Scales of a plan: its depth change and the largest speed it reaches.
double depth_scale(const Plan& p) {
  double lo = std::min(p.start().depth, p.target_depth()), hi = std::max(p.start().depth, p.target_depth());
  for (const Phase& ph : p.phases()) {
    lo = std::min(lo, ph.end.depth);
    hi = std::max(hi, ph.end.depth);
  }
  return std::max(hi - lo, 1e-300);
}

void expect_lands(const Plan& plan, double relative = 1e-8) {
  const ReplayError e = replay_error(plan, test::replay_step(plan));
  const double dz = depth_scale(plan), v = std::max(plan.peak_speed(), 1e-300);
  EXPECT_LE(e.landing_depth, relative * dz) << "target " << plan.target_depth();
  EXPECT_LE(e.landing_velocity, relative * v);
  EXPECT_LE(e.path_depth, relative * dz);
  EXPECT_LE(e.path_velocity, relative * v);
}

const HeaveModel kRemus{65.979, 131.0, 7.0};

TEST(Replay, RemusRestToRestLandsAtTargetAtRest) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  for (double target : {1e-4, 0.5, 2.0, 10.0, 100.0, -0.5, -2.0, -10.0}) {
    const PlanResult r = planner.plan({0, 0}, target);
    ASSERT_TRUE(r.ok());
    expect_lands(r.plan);
  }
}

TEST(Replay, SpeedLimitedCruiseLandsAtTargetAtRest) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}, 0.25});
  for (double target : {0.05, 5.0, 50.0, -5.0}) {
    const PlanResult r = planner.plan({0, 0}, target);
    ASSERT_TRUE(r.ok());
    if (std::abs(target) > 1) {
      EXPECT_EQ(r.plan.kind(), PlanKind::AccelerateCruiseBrake);
    }
    expect_lands(r.plan);
    EXPECT_LE(r.plan.peak_speed(), 0.25 * (1 + 1e-12));
  }
}

TEST(Replay, MovingStartsLandAtTargetAtRest) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const State starts[] = {{0, 0.3}, {0, -0.3}, {0, 1.5}, {0, -1.5}, {9.9, 0.42}, {10, 0.2}, {10.2, -0.1}};
  for (const State& s : starts) {
    const PlanResult r = planner.plan(s, 10.0);
    ASSERT_TRUE(r.ok());
    expect_lands(r.plan);
  }
}

TEST(Replay, RandomFamilyLandsAtTargetAtRestWithinBounds) {
  test::Family family(20261214);
  for (int i = 0; i < 300; ++i) {
    test::Case c = family.any();
    // Replays of long dives cost millions of RK4 steps; the precision tests cover those.
    c.target = c.start.depth + std::clamp(c.target - c.start.depth, -300.0, 300.0);
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok()) << i;
    SCOPED_TRACE(::testing::Message() << "case " << i << " a=" << c.model.inertia << " b=" << c.model.drag
                                      << " N=" << c.model.net_buoyancy << " z0=" << c.start.depth
                                      << " v0=" << c.start.velocity << " ze=" << c.target);
    expect_lands(r.plan, 2e-7);
    test::expect_plan_within_bounds(r.plan, c.constraints.thrust);
  }
}

}  // namespace
}  // namespace heave
