#pragma once
// Helpers of the simulator tests: the scenarios of section6.hpp, an independent RK4 of a forced plant,
// and bit-for-bit comparison of metrics.
#include <gtest/gtest.h>

#include <cmath>

#include "heave/simulation.hpp"
#include "section6.hpp"

namespace heave::test {

// RK4 of a z'' + b z'|z'| + N = F(t) with F evaluated at the stage times, written independently of the
// simulator's loop.
template <class Force>
State rk4_forced(const HeaveModel& m, State x, double t0, double t1, int steps, Force&& force) {
  const double h = (t1 - t0) / steps;
  const auto acc = [&](double t, double v) { return (force(t) - m.net_buoyancy - m.drag * v * std::abs(v)) / m.inertia; };
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * h;
    const double k1z = x.velocity, k1v = acc(t, x.velocity);
    const double k2z = x.velocity + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, k2z);
    const double k3z = x.velocity + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, k3z);
    const double k4z = x.velocity + h * k3v, k4v = acc(t + h, k4z);
    x.depth += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
    x.velocity += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return x;
}

// Bit-for-bit equality of every metric (no tolerance: determinism and replay).
inline void expect_same_metrics(const Metrics& a, const Metrics& b) {
  EXPECT_EQ(a.arrived, b.arrived);
  EXPECT_EQ(a.arrival_time, b.arrival_time);
  EXPECT_EQ(a.reference_duration, b.reference_duration);
  EXPECT_EQ(a.overshoot, b.overshoot);
  EXPECT_EQ(a.max_error, b.max_error);
  EXPECT_EQ(a.rms_error, b.rms_error);
  EXPECT_EQ(a.steady_state_error, b.steady_state_error);
  EXPECT_EQ(a.max_sliding, b.max_sliding);
  EXPECT_EQ(a.time_saturated, b.time_saturated);
  EXPECT_EQ(a.chattering, b.chattering);
  EXPECT_EQ(a.thrust_impulse, b.thrust_impulse);
  EXPECT_EQ(a.thrust_squared, b.thrust_squared);
  EXPECT_EQ(a.max_velocity_estimate_error, b.max_velocity_estimate_error);
}

}  // namespace heave::test
