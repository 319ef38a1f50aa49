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
  auto u_nlp = [&](double t, double) { return control_at(tr, lim, t); };

  // The speed governor, integrated exactly: in free flight RK4 under the NLP's control until |v|
  // reaches v_m (crossing found by bisection); on the boundary v = +-v_m exactly (cruise thrust
  // N +- b*v_m^2) for as long as the NLP's thrust would push beyond it; then free flight again.
  const double vm = problem.constraints.max_speed;
  const bool limited = std::isfinite(vm);
  int boundary = 0;  // 0: free; +1 / -1: on v = +v_m / -v_m
  auto pushes_beyond = [&](double t, int s) {
    return s * (control_at(tr, lim, t) - (m.net_buoyancy + s * m.drag * vm * vm)) >= 0;
  };
  auto advance = [&](double t, State x, double span) {
    double done = 0;
    for (int guard = 0; span - done > 0 && guard < 64; ++guard) {
      const double rest = span - done, t0 = t + done;
      if (boundary == 0) {
        const State next = rk4(m, t0, x, rest, u_nlp);
        if (!limited || std::abs(next.velocity) <= vm) return next;
        const int s = next.velocity > 0 ? 1 : -1;
        double lo = 0, hi = rest;
        for (int i = 0; i < 80; ++i) {
          const double mid = 0.5 * (lo + hi);
          (s * rk4(m, t0, x, mid, u_nlp).velocity < vm ? lo : hi) = mid;
        }
        x = rk4(m, t0, x, hi, u_nlp);
        x.velocity = s * vm;
        done += hi;
        boundary = s;
      } else {
        const int s = boundary;
        // Leave the boundary at the first sampled instant where the NLP's thrust falls below the
        // cruise thrust (its polynomial pieces are smooth: 8 samples per step, then bisection).
        double leave = rest;
        for (int j = 0; j <= 8; ++j) {
          const double tj = rest * j / 8;
          if (!pushes_beyond(t0 + tj, s)) {
            double lo = j == 0 ? 0 : rest * (j - 1) / 8, hi = tj;
            for (int i = 0; i < 80 && j > 0; ++i) {
              const double mid = 0.5 * (lo + hi);
              (pushes_beyond(t0 + mid, s) ? lo : hi) = mid;
            }
            leave = j == 0 ? 0 : hi;
            break;
          }
        }
        x.depth += s * vm * leave;
        x.velocity = s * vm;
        done += leave;
        if (leave < rest) boundary = 0;
      }
    }
    return x;
  };

  std::vector<Step> steps;
  steps.reserve(static_cast<std::size_t>(tr.intervals) * static_cast<std::size_t>(per_interval) + 1);
  State x = problem.start;
  if (limited && std::abs(x.velocity) >= vm) boundary = x.velocity > 0 ? 1 : -1;
  steps.push_back({0.0, x});
  for (int k = 0; k < tr.intervals; ++k) {
    for (int i = 0; i < per_interval; ++i) {
      const double t = (k + static_cast<double>(i) / per_interval) * interval;
      x = advance(t, x, h);
      steps.push_back({t + h, x});
    }
  }
  steps.back().t = tr.tf;
  out.at_tf = x;

  if (sign * x.velocity > 0) {
    // Still moving towards the target at tf: brake with the full opposing thrust until at rest.
    const double brake = sign > 0 ? lim.min : lim.max;
    auto u_brake = [&](double, double) { return brake; };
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
    // At rest or moving away at tf: the plant stopped at the last crossing of sign*v from > 0 to
    // <= 0 (far below any speed limit, so in free flight).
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
  for (const Step& st : steps) {
    if (st.t <= out.stop_time) out.peak_speed = std::max(out.peak_speed, std::abs(st.x.velocity));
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
