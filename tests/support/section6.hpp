#pragma once
// The simulation scenarios of heave-model.md section 6, shared by the simulator tests and by
// bench/simulation_figures.cpp (which prints the tables of docs/simulation.md from them): the REMUS-like
// vehicle, its plans designed inside a +-40 N actuator, a +-30 % corner of its parameters and the
// closed loop of section 6. No test framework here.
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

}  // namespace heave::test
