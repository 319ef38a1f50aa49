// Seeded random requests over the whole box of kValidRange (not just realistic vehicles): every
// answer is either a finite plan within the thrust bounds that ends at rest at the target, or a
// clean DurationTooLong. Never a NaN, never an infinity.
#include <gtest/gtest.h>

#include <cmath>

#include "checks.hpp"
#include "families.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

TEST(RandomFullRange, EveryPlanIsFiniteWithinBoundsAndEndsAtRestAtTheTarget) {
  test::Family f(99);
  const ValidRange& r = kValidRange;
  int planned = 0, too_long = 0;
  for (int i = 0; i < 20000; ++i) {
    const HeaveModel m{f.log_uniform(r.inertia_min, r.inertia_max), f.log_uniform(r.drag_min, r.drag_max),
                       (f.coin() ? 1 : -1) * f.log_uniform(1e-3, 0.5 * r.force)};
    const double lo = m.net_buoyancy - f.log_uniform(1e-2, r.force - std::abs(m.net_buoyancy));
    const double hi = m.net_buoyancy + f.log_uniform(1e-2, r.force - std::abs(m.net_buoyancy));
    Constraints c{{std::max(lo, -r.force), std::min(hi, r.force)}};
    if (f.coin(0.3)) c.max_speed = f.log_uniform(1e-4, r.velocity);
    const TimeOptimalPlanner planner(m, c);
    if (planner.status() != ReturnCode::Ok) continue;  // e.g. a net force below the allowed ratio
    const State start{f.uniform(-r.depth, r.depth), f.coin(0.3) ? 0.0 : f.uniform(-r.velocity, r.velocity)};
    const double target = f.coin(0.5) ? f.uniform(-r.depth, r.depth) : start.depth + (f.coin() ? 1 : -1) * f.log_uniform(1e-6, 10.0);
    const PlanResult res = planner.plan(start, std::clamp(target, -r.depth, r.depth));
    if (res.code == ReturnCode::DurationTooLong) {
      ++too_long;
      continue;
    }
    ASSERT_TRUE(res.ok()) << message(res.code);
    ++planned;
    const Plan& p = res.plan;
    ASSERT_TRUE(std::isfinite(p.duration()) && p.duration() >= 0);
    SCOPED_TRACE(::testing::Message() << "a=" << m.inertia << " b=" << m.drag << " N=" << m.net_buoyancy << " u="
                                      << c.thrust.min << ".." << c.thrust.max << " vm=" << c.max_speed << " z0="
                                      << start.depth << " v0=" << start.velocity << " ze=" << p.target_depth());
    for (const double e : p.switch_times()) ASSERT_TRUE(std::isfinite(e));
    ASSERT_TRUE(std::isfinite(p.energy().thrust_impulse) && std::isfinite(p.energy().thrust_squared));
    if (!p.phases().empty()) {
      const Phase& last = p.phases().back();
      ASSERT_EQ(last.end.depth, p.target_depth());
      ASSERT_EQ(last.end.velocity, 0.0);
    }
    for (int k = 0; k <= 16; ++k) {
      const Sample s = p.at(p.duration() * k / 16);
      ASSERT_TRUE(std::isfinite(s.depth) && std::isfinite(s.velocity) && std::isfinite(s.acceleration));
      ASSERT_GE(s.thrust, c.thrust.min);
      ASSERT_LE(s.thrust, c.thrust.max);
    }
  }
  EXPECT_GT(planned, 10000);
  RecordProperty("too_long", too_long);
}

TEST(RandomRealistic, PlansStayWithinBoundsAndTheSpeedLimit) {
  test::Family f(5);
  for (int i = 0; i < 2000; ++i) {
    const test::Case c = f.any();
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    test::expect_plan_within_bounds(r.plan, c.constraints.thrust, 64);
    // Above the limit only while slowing down to it from a faster start.
    for (const Phase& ph : r.plan.phases()) {
      if (ph.kind == PhaseKind::SlowDown || ph.kind == PhaseKind::Stop) continue;
      EXPECT_LE(std::abs(ph.end.velocity), c.constraints.max_speed * (1 + 1e-12));
      if (ph.kind != PhaseKind::Accelerate || std::abs(ph.start.velocity) <= c.constraints.max_speed) {
        EXPECT_LE(std::abs(ph.start.velocity), std::max(c.constraints.max_speed * (1 + 1e-12), std::abs(c.start.velocity)));
      }
    }
  }
}

}  // namespace
}  // namespace heave
