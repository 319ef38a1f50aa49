// Optimality, checked without the closed forms: a brute-force search over one-switch controls on
// the RK4 plant, Bellman's principle along plans, and the dynamic-programming inequality that no
// admissible thrust shortens the time to go faster than time passes.
#include <gtest/gtest.h>

#include <cmath>

#include "checks.hpp"
#include "families.hpp"
#include "heave/planner.hpp"
#include "plant.hpp"

namespace heave {
namespace {

// Depth at which the vehicle comes to rest when it accelerates from rest at z0 with u_push for ts
// seconds and then brakes with u_brake (RK4, last step cut where the velocity crosses zero).
double stopping_depth(const HeaveModel& m, double z0, double u_push, double u_brake, double ts, double h,
                      double* stop_time) {
  State x = test::integrate(m, {z0, 0.0}, u_push, ts, h);
  const double sign = x.velocity >= 0 ? 1.0 : -1.0;
  double t = ts;
  for (;;) {
    const State next = test::rk4_step(m, x, u_brake, h);
    if (sign * next.velocity <= 0) break;
    x = next;
    t += h;
  }
  double lo = 0, hi = h;  // cut the last step where the velocity reaches zero
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sign * test::rk4_step(m, x, u_brake, mid).velocity > 0 ? lo : hi) = mid;
  }
  *stop_time = t + lo;
  return test::rk4_step(m, x, u_brake, lo).depth;
}

struct Shot {
  double switch_time, duration;
};

// Bisection over the switch time of rest-to-rest one-switch controls.
Shot shoot(const HeaveModel& m, const ThrustLimits& u, double target, double h) {
  const bool down = target > 0;
  const double up = down ? u.max : u.min, br = down ? u.min : u.max;
  double lo = 0, hi = 1, t_stop = 0;
  while ((down ? 1 : -1) * (stopping_depth(m, 0, up, br, hi, h, &t_stop) - target) < 0) hi *= 2;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double z = stopping_depth(m, 0, up, br, mid, h, &t_stop);
    ((down ? 1 : -1) * (z - target) < 0 ? lo : hi) = mid;
  }
  stopping_depth(m, 0, up, br, lo, h, &t_stop);
  return {lo, t_stop};
}

TEST(Optimality, BruteForceSwitchSearchFindsThePlannedSwitchAndDuration) {
  test::Family family(7);
  for (int i = 0; i < 12; ++i) {
    test::Case c = family.rest_to_rest();
    c.start = {0, 0};
    c.target = (family.coin() ? 1 : -1) * family.log_uniform(0.05, 20.0) * c.model.length_scale();
    const Plan plan = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target).plan;
    double k = 0;
    for (const Phase& p : plan.phases()) k = std::max(k, p.arc.rate);
    const Shot shot = shoot(c.model, c.constraints.thrust, c.target, 2e-3 / k);
    ASSERT_EQ(plan.switch_times().size(), 1u);
    EXPECT_NEAR(shot.switch_time, plan.switch_times()[0], 1e-8 * plan.duration()) << i;
    EXPECT_NEAR(shot.duration, plan.duration(), 1e-8 * plan.duration()) << i;
  }
}

TEST(Optimality, BellmanRemainingDurationOfAReplanEqualsWhatIsLeft) {
  test::Family family(11);
  for (int i = 0; i < 400; ++i) {
    const test::Case c = family.any();
    const TimeOptimalPlanner planner(c.model, c.constraints);
    const Plan plan = planner.plan(c.start, c.target).plan;
    for (double f : {0.0, 0.013, 0.25, 0.5, 0.77, 0.95, 0.999}) {
      const double t = f * plan.duration();
      const Sample s = plan.at(t);
      const PlanResult again = planner.plan({s.depth, s.velocity}, c.target);
      ASSERT_TRUE(again.ok());
      EXPECT_NEAR(again.plan.duration(), plan.duration() - t,
                  1e-9 * plan.duration() + test::depth_rounding_in_time(s.depth, c.target, plan.duration() - t))
          << "case " << i << " f=" << f << " a=" << c.model.inertia << " b=" << c.model.drag << " z0="
          << c.start.depth << " v0=" << c.start.velocity << " ze=" << c.target << " vm=" << c.constraints.max_speed;
    }
  }
}

TEST(Optimality, NoAdmissibleThrustShortensTheTimeToGoFasterThanTimePasses) {
  test::Family family(13);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const test::Case c = family.any();
    const TimeOptimalPlanner planner(c.model, c.constraints);
    // A start above the speed limit is outside the admissible set: there the plan's rule (brake
    // at once) is a policy, not an optimum.
    if (std::abs(c.start.velocity) > c.constraints.max_speed) continue;
    const PlanResult r = planner.plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    const double t_go = r.plan.duration();
    if (t_go < 1e-3) continue;  // near the target the time to go is not Lipschitz
    double k = 0;
    for (const Phase& p : r.plan.phases()) k = std::max(k, p.arc.rate);
    const double dt = std::min(1e-3 / k, 1e-3 * t_go);
    const ThrustLimits& u = c.constraints.thrust;
    for (double w : {0.0, 0.1, 0.5, 0.9, 1.0}) {
      const State next = test::rk4_step(c.model, c.start, u.min + w * (u.max - u.min), dt);
      if (std::abs(next.velocity) > c.constraints.max_speed && std::abs(next.velocity) > std::abs(c.start.velocity)) {
        continue;  // leaves the speed limit: not admissible
      }
      const double t_next = planner.plan(next, c.target).plan.duration();
      EXPECT_GE(t_next + dt, t_go - 1e-7 * dt - 1e-11 * t_go - test::depth_rounding_in_time(c.start.depth, c.target, t_go))
          << "case " << i << " w=" << w << " v0=" << c.start.velocity << " vm=" << c.constraints.max_speed
          << " z0=" << c.start.depth << " ze=" << c.target;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace heave
