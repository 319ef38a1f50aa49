#pragma once
// Assertions shared by the planner tests.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "heave/plan.hpp"
#include "plant.hpp"

namespace heave::test {

// The time-to-go error that the rounding of absolute depths alone causes: depths are doubles of
// magnitude |z|, so a remaining distance D is only known to ~eps*|z|, and a time to go T over it
// moves by about T/D per metre.
inline double depth_rounding_in_time(double depth, double target, double time_to_go) {
  const double distance = std::abs(target - depth);
  const double ulps = 16.0 * std::numeric_limits<double>::epsilon() * (std::abs(depth) + std::abs(target));
  return distance > 0 ? ulps * time_to_go / distance + 1e-15 * time_to_go : 1e-15 * time_to_go;
}

// Samples the plan densely and asserts, at every sample: finite values; the thrust the model needs
// for the sampled motion, a*z'' + b*z'|z'| + N, equals the phase thrust and lies within the designed
// bounds; depth and velocity continuous across phase boundaries.
inline void expect_plan_within_bounds(const Plan& plan, const ThrustLimits& limits, int samples = 400) {
  const HeaveModel& m = plan.model();
  const double scale = std::max({std::abs(limits.min), std::abs(limits.max), std::abs(m.net_buoyancy)});
  const double tolerance = 1e-9 * scale;
  for (int i = 0; i <= samples; ++i) {
    const double t = plan.duration() * i / samples;
    const Sample s = plan.at(t);
    ASSERT_TRUE(std::isfinite(s.depth) && std::isfinite(s.velocity) && std::isfinite(s.acceleration) &&
                std::isfinite(s.thrust))
        << "t=" << t;
    const double needed = m.inertia * s.acceleration + m.drag * s.velocity * std::abs(s.velocity) + m.net_buoyancy;
    EXPECT_NEAR(needed, s.thrust, tolerance) << "t=" << t;
    EXPECT_GE(s.thrust, limits.min - tolerance) << "t=" << t;
    EXPECT_LE(s.thrust, limits.max + tolerance) << "t=" << t;
  }
  const auto phases = plan.phases();
  const double zscale = std::max({1.0, std::abs(plan.start().depth), std::abs(plan.target_depth())});
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const Phase& p = phases[i];
    double z, v, a;
    p.arc.evaluate(0, z, v, a);
    EXPECT_NEAR(z, p.start.depth, 1e-11 * zscale + 1e-12) << "phase " << i << " start";
    EXPECT_NEAR(v, p.start.velocity, 1e-9 * std::max(1.0, std::abs(p.start.velocity))) << "phase " << i;
    p.arc.evaluate(p.arc.duration, z, v, a);
    EXPECT_NEAR(z, p.end.depth, 1e-11 * zscale + 1e-12) << "phase " << i << " end";
    EXPECT_NEAR(v, p.end.velocity, 1e-9 * std::max(1.0, std::abs(p.end.velocity))) << "phase " << i;
    if (i > 0) {
      EXPECT_EQ(phases[i - 1].end_time, p.start_time);
      EXPECT_EQ(phases[i - 1].end.depth, p.start.depth);
      EXPECT_EQ(phases[i - 1].end.velocity, p.start.velocity);
    }
  }
}

}  // namespace heave::test
