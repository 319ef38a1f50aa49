// The closed-form arcs against RK4 integration of the plant, and the inverse functions against the
// forward ones, over speeds below, at and above the terminal speed and distances up to ocean depth.
#include <gtest/gtest.h>

#include <cmath>

#include "heave/arc.hpp"
#include "plant.hpp"

namespace heave {
namespace {

// a = 1, b = 1 and net force g = 1 make V = k = a/b = 1: the dimensionless variables themselves.
const HeaveModel kUnit{1.0, 1.0, 0.0};

TEST(PushArc, MatchesIntegratedPlantBelowAtAndAboveTerminalSpeed) {
  for (double r0 : {0.0, 1e-6, 0.3, 0.999, 1.0, 1.001, 2.5, 40.0}) {
    State x{0.0, r0};
    double t = 0;
    for (double target : {1e-3, 0.1, 0.7, 2.0, 8.0}) {
      x = test::integrate(kUnit, x, 1.0, target - t, 1e-4);
      t = target;
      EXPECT_NEAR(arc::push_ratio(r0, t), x.velocity, 1e-12 * std::max(1.0, r0)) << "r0=" << r0 << " x=" << t;
      EXPECT_NEAR(arc::push_distance(r0, t), x.depth, 1e-11 * std::max(1.0, x.depth)) << "r0=" << r0;
    }
  }
}

TEST(PushArc, TimeInvertsDistanceFromMicrometresToOceanDepth) {
  for (double r0 : {0.0, 1e-9, 0.5, 0.99999, 1.0, 1.5, 100.0}) {
    for (double delta : {1e-12, 1e-8, 1e-4, 0.1, 1.0, 19.9, 20.1, 50.0, 700.0, 1e4, 1e5}) {
      const double x = arc::push_time(r0, delta);
      ASSERT_TRUE(std::isfinite(x));
      EXPECT_NEAR(arc::push_distance(r0, x), delta, 1e-14 * delta + 1e-300) << "r0=" << r0 << " delta=" << delta;
    }
  }
}

TEST(PushArc, PhasePlaneAgreesWithDistanceBetweenSpeeds) {
  for (double r0 : {0.0, 0.2, 0.9}) {
    for (double x : {0.01, 0.5, 3.0}) {
      const double r1 = arc::push_ratio(r0, x);
      EXPECT_NEAR(arc::push_distance_between(r0, r1), arc::push_distance(r0, x), 1e-12);
    }
  }
  for (double r0 : {1.1, 3.0, 30.0}) {
    for (double x : {0.01, 0.5, 3.0}) {
      const double r1 = arc::push_ratio(r0, x);
      EXPECT_NEAR(arc::push_distance_between(r0, r1), arc::push_distance(r0, x), 1e-10);
    }
  }
}

TEST(OpposeArc, MatchesIntegratedPlantWhileBrakingToRest) {
  for (double r0 : {1e-5, 0.4, 1.0, 7.0, 300.0}) {
    const double total = arc::oppose_time(r0, 0.0);
    EXPECT_NEAR(total, std::atan(r0), 1e-15);
    State x{0.0, r0};
    double t = 0;
    for (double f : {0.1, 0.5, 0.9, 1.0}) {
      x = test::integrate(kUnit, x, -1.0, f * total - t, 1e-5);
      t = f * total;
      const double left = total - t;
      EXPECT_NEAR(arc::oppose_ratio_left(0.0, left), x.velocity, 1e-10 * std::max(1.0, r0)) << "r0=" << r0;
      EXPECT_NEAR(arc::oppose_distance(r0, 0.0) - arc::oppose_distance_left(0.0, left), x.depth,
                  1e-10 * std::max(1.0, x.depth))
          << "r0=" << r0 << " f=" << f;
    }
  }
}

TEST(OpposeArc, SlowingToAPositiveSpeedMatchesPlant) {
  const double r0 = 3.0, r1 = 0.5;
  const double total = arc::oppose_time(r0, r1);
  const State x = test::integrate(kUnit, {0.0, r0}, -1.0, total, 1e-5);
  EXPECT_NEAR(x.velocity, r1, 1e-10);
  EXPECT_NEAR(x.depth, arc::oppose_distance(r0, r1), 1e-10);
  EXPECT_NEAR(arc::oppose_ratio_left(r1, 0.3 * total), test::integrate(kUnit, {0.0, r0}, -1.0, 0.7 * total, 1e-5).velocity,
              1e-10);
}

TEST(Arc, EvaluateIsFiniteAtTheEndsOfLongArcs) {
  Arc arc;
  arc.type = Arc::Type::Push;
  arc.speed_scale = 0.4;
  arc.rate = 2.0;
  arc.length = 0.5;
  arc.accel_scale = 0.45;
  arc.duration = 3e4;
  double z, v, a;
  arc.evaluate(arc.duration, z, v, a);
  EXPECT_TRUE(std::isfinite(z) && std::isfinite(v) && std::isfinite(a));
  EXPECT_NEAR(v, 0.4, 1e-15);
  EXPECT_NEAR(z, 0.5 * (6e4 - std::log(2.0)), 1e-9);
}

}  // namespace
}  // namespace heave
