#pragma once
// An independent replay of plans: the plant a*z'' + b*z'|z'| + N = u integrated with classical RK4
// under a piecewise-constant thrust. Shares nothing with the closed forms of core/ but the model.
#include <cmath>
#include <functional>

#include "heave/model.hpp"
#include "heave/limits.hpp"
#include "heave/plan.hpp"
#include "heave/state.hpp"

namespace heave::test {

inline double plant_acceleration(const HeaveModel& m, double v, double u) {
  return (u - m.net_buoyancy - m.drag * v * std::abs(v)) / m.inertia;
}

// One RK4 step of length h under constant thrust u.
inline State rk4_step(const HeaveModel& m, const State& x, double u, double h) {
  const double k1z = x.velocity, k1v = plant_acceleration(m, x.velocity, u);
  const double v2 = x.velocity + 0.5 * h * k1v;
  const double k2z = v2, k2v = plant_acceleration(m, v2, u);
  const double v3 = x.velocity + 0.5 * h * k2v;
  const double k3z = v3, k3v = plant_acceleration(m, v3, u);
  const double v4 = x.velocity + h * k3v;
  const double k4z = v4, k4v = plant_acceleration(m, v4, u);
  return {x.depth + h / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z),
          x.velocity + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)};
}

// Integrates over `duration` with constant thrust in steps no longer than max_step (a whole number
// of equal steps). `each` (optional) sees every intermediate state and its time offset.
inline State integrate(const HeaveModel& m, State x, double u, double duration, double max_step,
                       const std::function<void(double, const State&)>& each = {}) {
  if (duration <= 0) return x;
  const auto n = static_cast<long>(std::ceil(duration / max_step));
  const double h = duration / static_cast<double>(n);
  for (long i = 0; i < n; ++i) {
    x = rk4_step(m, x, u, h);
    if (each) each(static_cast<double>(i + 1) * h, x);
  }
  return x;
}

// A step small against every time constant of the plan: 1/k of each phase's net force, and the
// phase itself.
inline double replay_step(const Plan& plan, double fraction = 2e-3) {
  double step = kInfinity;
  for (const Phase& p : plan.phases()) {
    if (p.arc.rate > 0) step = std::min(step, fraction / p.arc.rate);
    if (p.end_time > p.start_time) step = std::min(step, (p.end_time - p.start_time) * 0.05);
  }
  return std::isfinite(step) ? step : 1e-3;
}

// Replays the plan's thrust schedule (phase times and thrusts only) on the plant from its start.
inline State replay(const Plan& plan, double step,
                    const std::function<void(double, const State&)>& each = {}) {
  State x = plan.start();
  for (const Phase& p : plan.phases()) {
    const double t0 = p.start_time;
    x = integrate(plan.model(), x, p.thrust, p.end_time - p.start_time, step,
                  each ? std::function<void(double, const State&)>(
                             [&](double tau, const State& s) { each(t0 + tau, s); })
                       : std::function<void(double, const State&)>());
  }
  return x;
}

}  // namespace heave::test
