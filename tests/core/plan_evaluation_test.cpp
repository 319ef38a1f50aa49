// The planned state at any time against the textbook arcs of heave-model.md section 3 evaluated in
// long double (tanh, ln cosh, tan, ln cos: none of the formulas Plan::at uses), from micrometre moves
// to ocean depth, and Plan::sample against Plan::at. The planner's own phase times are used, so these
// tests check the evaluation; the durations are checked by planner_precision_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "families.hpp"
#include "heave/planner.hpp"

namespace heave {
namespace {

using ld = long double;

struct Expected {
  ld depth, velocity, acceleration;
};

// Rest to rest in direction s: accelerate with net force g+ over [0, ts], brake with g- over [ts, te].
Expected textbook(const HeaveModel& m, const Plan& plan, ld t) {
  const auto phases = plan.phases();
  const Phase& accelerate = phases[0];
  const Phase& brake = phases[1];
  const ld s = accelerate.arc.direction, a = m.inertia, b = m.drag;
  const ld gp = std::abs(static_cast<ld>(accelerate.thrust) - m.net_buoyancy);
  const ld gm = std::abs(static_cast<ld>(brake.thrust) - m.net_buoyancy);
  const ld vp = std::sqrt(gp / b), kp = std::sqrt(b * gp) / a, vm = std::sqrt(gm / b), km = std::sqrt(b * gm) / a;
  if (t < brake.start_time) {
    const ld x = kp * t;
    // ln cosh x = x - ln 2 + log1p(e^-2x): cosh overflows even a long double beyond x = 11356.
    const ld log_cosh = x < 20 ? std::log(std::cosh(x)) : x - std::log(2.0L) + std::log1p(std::exp(-2 * x));
    const ld sech = x < 20 ? 1 / std::cosh(x) : 2 * std::exp(-x) / (1 + std::exp(-2 * x));
    return {plan.start().depth + s * (a / b) * log_cosh, s * vp * std::tanh(x), s * (gp / a) * sech * sech};
  }
  const ld x = km * (static_cast<ld>(brake.end_time) - t);
  const ld v = vm * std::tan(x);
  return {plan.target_depth() + s * (a / b) * std::log(std::cos(x)), s * v, -s * (gm + b * v * v) / a};
}

TEST(PlanEvaluation, RestToRestMatchesLongDoubleArcsFromMicrometresToOceanDepth) {
  test::Family family(23);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    test::Case c = family.rest_to_rest();
    c.start = {family.uniform(-100, 100), 0};
    const double distance = family.log_uniform(1e-6, 11000);
    c.target = c.start.depth + (family.coin() ? 1 : -1) * distance;
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.plan.phases().size(), 2u);
    // Depths are coordinates: their rounding is an ulp of the largest depth involved, on top of the
    // 1e-12 relative of the distance covered.
    const double zscale = std::max(std::abs(c.start.depth), std::abs(c.target));
    for (int j = 0; j <= 16; ++j) {
      const double t = r.plan.duration() * family.uniform(0, 1);
      const Sample got = r.plan.at(t);
      const Expected want = textbook(c.model, r.plan, t);
      const double vscale = r.plan.peak_speed();
      const double ascale = std::max(std::abs(static_cast<double>(want.acceleration)), 1e-300);
      EXPECT_NEAR(got.depth, static_cast<double>(want.depth), 1e-12 * distance + 4e-16 * zscale)
          << "distance " << distance << " t " << t << " of " << r.plan.duration();
      EXPECT_NEAR(got.velocity, static_cast<double>(want.velocity), 1e-12 * vscale) << "t " << t;
      // Relative to itself: the acceleration fades as sech^2 on a long accelerating arc, and the
      // evaluation keeps its digits there.
      EXPECT_NEAR(got.acceleration, static_cast<double>(want.acceleration), 1e-12 * ascale) << "t " << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30000);
}

TEST(PlanEvaluation, SampleGivesWhatAtGivesInAnyOrder) {
  test::Family family(29);
  for (int i = 0; i < 300; ++i) {
    const test::Case c = family.any();
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    if (!r.ok()) continue;
    const double d = r.plan.duration();
    std::vector<double> times;
    times.reserve(50 + Plan::kMaxPhases + 20);
    for (int j = 0; j < 50; ++j) times.push_back(d * (-0.1 + 1.2 * j / 49.0));  // before, through, after
    for (const Phase& p : r.plan.phases()) times.push_back(p.end_time);         // the phase ends exactly
    std::sort(times.begin(), times.end());
    for (int j = 0; j < 20; ++j) times.push_back(d * family.uniform(-0.1, 1.1));  // then out of order
    std::vector<Sample> out(times.size());
    r.plan.sample(times, out);
    for (std::size_t j = 0; j < times.size(); ++j) {
      const Sample want = r.plan.at(times[j]);
      EXPECT_EQ(out[j].time, want.time);
      EXPECT_EQ(out[j].depth, want.depth) << "j " << j;
      EXPECT_EQ(out[j].velocity, want.velocity) << "j " << j;
      EXPECT_EQ(out[j].acceleration, want.acceleration) << "j " << j;
      EXPECT_EQ(out[j].thrust, want.thrust) << "j " << j;
    }
  }
  // Only min(times, out) samples are written.
  const Plan plan = TimeOptimalPlanner({65.979, 131.0, 7.0}, {{-30, 30}}).plan({0, 0}, 10).plan;
  std::vector<Sample> two(2, Sample{-1, -1, -1, -1, -1});
  const std::vector<double> one{1.0};
  plan.sample(one, two);
  EXPECT_EQ(two[0].depth, plan.at(1.0).depth);
  EXPECT_EQ(two[1].depth, -1);
}

}  // namespace
}  // namespace heave
