#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heave::collocation {
namespace {

struct Step {
  double t;
  State x;
};

double acceleration(const HeaveModel& m, double v, double u) {
  return (u - m.net_buoyancy - m.drag * v * std::abs(v)) / m.inertia;
}

// One classical RK4 step of length h from (t, x) under the control u(t, v).
template <class Control>
State rk4(const HeaveModel& m, double t, const State& x, double h, const Control& u) {
  const double k1z = x.velocity, k1v = acceleration(m, x.velocity, u(t, x.velocity));
  const double v2 = x.velocity + 0.5 * h * k1v;
  const double k2z = v2, k2v = acceleration(m, v2, u(t + 0.5 * h, v2));
  const double v3 = x.velocity + 0.5 * h * k2v;
  const double k3z = v3, k3v = acceleration(m, v3, u(t + 0.5 * h, v3));
  const double v4 = x.velocity + h * k3v;
  const double k4z = v4, k4v = acceleration(m, v4, u(t + h, v4));
  return {x.depth + h / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z),
          x.velocity + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)};
}

// The step length in (0, h] at which sign*v reaches 0, by bisection on RK4 steps from (t, x).
template <class Control>
double crossing(const HeaveModel& m, double t, const State& x, double h, double sign, const Control& u) {
  double lo = 0, hi = h;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sign * rk4(m, t, x, mid, u).velocity > 0 ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

double control_at(const Trajectory& tr, const ThrustLimits& limits, double t) {
  const double tau = std::clamp(t / tr.tf, 0.0, 1.0);
  const int n = tr.intervals;
  const int k = std::min(static_cast<int>(tau * n), n - 1);
  const double s = tau * n - k;  // in [0, 1] over interval k
  double u;
  if (tr.method == Method::Trapezoidal) {
    const auto a = static_cast<std::size_t>(k);
    u = (1 - s) * tr.u[a] + s * tr.u[a + 1];
  } else {
    const auto a = static_cast<std::size_t>(2 * k);
    u = 2 * (s - 0.5) * (s - 1) * tr.u[a] - 4 * s * (s - 1) * tr.u[a + 1] + 2 * s * (s - 0.5) * tr.u[a + 2];
  }
  return std::clamp(u, limits.min, limits.max);
}

double approach_sign(const Plan& plan) {
  return plan.phases().empty() ? 1.0 : plan.phases().back().arc.direction;
}

Replay replay(const Problem& problem, const Trajectory& tr, double sign) {
  const HeaveModel& m = problem.model;
  const ThrustLimits& lim = problem.constraints.thrust;
  Replay out;
  // Steps small against the fastest time constant a/sqrt(b*F) of the thrust range, and a whole
  // number per mesh interval (the control is smooth within an interval).
  const double force = std::max({lim.max - m.net_buoyancy, m.net_buoyancy - lim.min,
                                 m.drag * problem.start.velocity * problem.start.velocity});
  const double time_constant = m.inertia / std::sqrt(m.drag * force);
  const double interval = tr.tf / tr.intervals;
  const int per_interval = std::max(8, static_cast<int>(std::ceil(interval / (1e-3 * time_constant))));
  const double h = interval / per_interval;
  const double vm = problem.constraints.max_speed;
  const double cruise_down = m.net_buoyancy + m.drag * vm * vm, cruise_up = m.net_buoyancy - m.drag * vm * vm;
  auto govern = [&](double u, double v) {
    if (!std::isfinite(vm)) return u;
    if (v >= vm) return std::min(u, cruise_down);
    if (v <= -vm) return std::max(u, cruise_up);
    return u;
  };
  auto u_nlp = [&](double t, double v) { return govern(control_at(tr, lim, t), v); };

  std::vector<Step> steps;
  steps.reserve(static_cast<std::size_t>(tr.intervals) * static_cast<std::size_t>(per_interval) + 1);
  State x = problem.start;
  steps.push_back({0.0, x});
  for (int k = 0; k < tr.intervals; ++k) {
    for (int i = 0; i < per_interval; ++i) {
      const double t = (k + static_cast<double>(i) / per_interval) * interval;
      x = rk4(m, t, x, h, u_nlp);
      steps.push_back({t + h, x});
    }
  }
  steps.back().t = tr.tf;
  out.at_tf = x;

  if (sign * x.velocity > 0) {
    // Still moving towards the target at tf: brake with the full opposing thrust until at rest.
    const double brake = sign > 0 ? lim.min : lim.max;
    auto u_brake = [&](double, double v) { return govern(brake, v); };
    double t = tr.tf;
    for (int i = 0; i < 10000000; ++i) {
      const State next = rk4(m, t, x, h, u_brake);
      if (sign * next.velocity <= 0) {
        const double s = crossing(m, t, x, h, sign, u_brake);
        const State rest = rk4(m, t, x, s, u_brake);
        out.came_to_rest = true;
        out.stop_time = t + s;
        out.stop_depth = rest.depth;
        break;
      }
      x = next;
      t += h;
      steps.push_back({t, x});
    }
  } else {
    // At rest or moving away at tf: the plant stopped at the last crossing of sign*v from > 0 to <= 0.
    for (std::size_t i = steps.size() - 1; i-- > 0;) {
      if (sign * steps[i].x.velocity > 0 && sign * steps[i + 1].x.velocity <= 0) {
        const double span = steps[i + 1].t - steps[i].t;
        const double s = crossing(m, steps[i].t, steps[i].x, span, sign, u_nlp);
        out.came_to_rest = true;
        out.stop_time = steps[i].t + s;
        out.stop_depth = rk4(m, steps[i].t, steps[i].x, s, u_nlp).depth;
        break;
      }
    }
  }
  for (const Step& s : steps) {
    if (s.t <= out.stop_time) out.peak_speed = std::max(out.peak_speed, std::abs(s.x.velocity));
  }
  return out;
}

Verdict verify_against_closed_form(const Problem& problem, const Trajectory& tr, const Constraints* reference) {
  const Constraints& ref = reference ? *reference : problem.constraints;
  const PlanResult closed = TimeOptimalPlanner(problem.model, ref).plan(problem.start, problem.target);
  Verdict v;
  if (!closed.ok()) return v;
  v.closed = closed.plan.duration();
  v.replay = replay(problem, tr, approach_sign(closed.plan));
  if (!v.replay.came_to_rest) return v;
  Constraints relaxed = ref;
  if (std::isfinite(relaxed.max_speed)) relaxed.max_speed = std::max(relaxed.max_speed, v.replay.peak_speed);
  const PlanResult bound = TimeOptimalPlanner(problem.model, relaxed).plan(problem.start, v.replay.stop_depth);
  if (!bound.ok()) {
    v.replay.came_to_rest = false;
    return v;
  }
  v.bound = bound.plan.duration();
  v.margin = v.replay.stop_time - v.bound;
  v.discretisation_error = std::abs(tr.tf - v.replay.stop_time) + std::abs(v.bound - v.closed);
  return v;
}

}  // namespace heave::collocation
