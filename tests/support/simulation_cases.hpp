#pragma once
// The simulation scenarios of heave-model.md section 6, shared by the simulator tests: the REMUS-like
// vehicle, its plans designed inside a +-40 N actuator, and a +-30 % corner of its parameters.
#include <gtest/gtest.h>

#include "heave/planner.hpp"
#include "heave/simulation.hpp"

namespace heave::test {

inline const HeaveModel kRemusModel{65.979, 131.0, 7.0};

inline Plan remus_plan(double target, double design_thrust, double max_speed = kInfinity) {
  return TimeOptimalPlanner(kRemusModel, Constraints{{-design_thrust, design_thrust}, max_speed}).plan({0, 0}, target).plan;
}

// Corner c of the +-fraction box: bit 0 a, bit 1 b, bit 2 N (set: +fraction).
inline HeaveModel corner(const HeaveModel& m, int c, double fraction) {
  return {m.inertia * (c & 1 ? 1 + fraction : 1 - fraction), m.drag * (c & 2 ? 1 + fraction : 1 - fraction),
          m.net_buoyancy * (c & 4 ? 1 + fraction : 1 - fraction)};
}

// Section 6's setting: +-40 N actuator, ideal; exact sensing at 1 kHz; a 2 N, 0.1 Hz wave force;
// sliding mode with bounds for +-30 % and D = 2 N (eta = 0.05 m/s^2).
inline SimulationConfig section6_config(const HeaveModel& truth, double lambda, double phi) {
  SimulationConfig c;
  c.plant = truth;
  c.nominal = kRemusModel;
  c.actuator = {-40, 40, 0, 0};
  c.controller_rate = 1000;
  c.plant_step = 1e-3;
  c.estimator.kind = VelocityEstimator::Kind::TrueVelocity;
  c.disturbance.sine = {2.0, 0.1, 0.0};
  c.sliding_mode.lambda = lambda;
  c.sliding_mode.boundary_layer = phi;
  c.sliding_mode.uncertainty = Uncertainty::relative(kRemusModel, 0.3, 2.0, 0.05);
  c.series_points = 0;
  return c;
}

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
