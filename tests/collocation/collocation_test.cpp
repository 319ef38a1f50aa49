// Direct collocation with IPOPT against the closed form (docs/collocation.md):
//   - the NLP's exact first and second derivatives pass IPOPT's derivative checker, which does see a
//     deliberately wrong Hessian entry;
//   - the closed-form trajectory satisfies the NLP's constraints up to the collocation's own
//     quadrature error, bounded a priori from the plan's derivatives;
//   - no converged NLP solution beats the closed form: its control, replayed on the plant, comes to
//     rest no sooner than the closed-form minimum time to that depth (exact up to RK4 error), and its
//     tf is below the closed-form time by no more than its own integration error;
//   - the replay check exposes a closed form that is not optimal (a planner with a narrower thrust
//     range);
//   - at a fine mesh the NLP's tf matches the closed form and its control is the closed form's
//     bang-bang with the switch in the right interval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "collocation.hpp"
#include "replay.hpp"

namespace heave::collocation {
namespace {

Plan closed_form(const Problem& p) {
  const PlanResult r = TimeOptimalPlanner(p.model, p.constraints).plan(p.start, p.target);
  EXPECT_TRUE(r.ok()) << p.name;
  return r.plan;
}

const Method kMethods[] = {Method::Trapezoidal, Method::HermiteSimpson};

// ---------------------------------------------------------------------------------------------
// Derivatives

// A point away from v = 0 (where v|v| has no second derivative), with both signs of v.
Trajectory random_point(const Problem& p, Method method, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Trajectory t = initial_guess(p, method, n, {GuessKind::Linear, 1.0}, closed_form(p));
  t.tf = 1.0 + 5.0 * unit(rng);
  for (int i = 0; i < t.points(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    t.z[k] += unit(rng) - 0.5;
    t.v[k] = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.05 + 0.5 * unit(rng));
    t.u[k] = p.constraints.thrust.min + unit(rng) * (p.constraints.thrust.max - p.constraints.thrust.min);
  }
  return t;
}

TEST(Derivatives, PassIpoptsFirstAndSecondOrderChecker) {
  const std::vector<Problem> problems = problem_set();
  for (const Problem& p : {problems[1], problems[4], problems[5], problems[7]}) {
    for (Method method : kMethods) {
      for (double eps : {0.0, 0.05}) {
        std::string log;
        const int errors = derivative_check(p, random_point(p, method, 8, 42), &log, 0.0, eps);
        EXPECT_EQ(errors, 0) << p.name << ", " << name(method) << ", smoothing " << eps << "\n" << log;
      }
    }
  }
}

TEST(Derivatives, CheckerSeesAWrongHessianEntry) {
  const Problem p = problem_set()[1];
  for (Method method : kMethods) {
    std::string log;
    const int errors = derivative_check(p, random_point(p, method, 8, 7), &log, 1e-2);
    EXPECT_GT(errors, 0) << name(method) << "\n" << log;
  }
}

// ---------------------------------------------------------------------------------------------
// The closed form is feasible for the NLP up to the quadrature error

// Time derivatives of v along a constant-thrust arc with the velocity's sign s: v' = g(v) =
// (u - N)/a - s*(b/a)*v^2, so d^k v/dt^k = P_k(v) with P_0 = v, P_{k+1} = P_k' * g.
std::vector<std::vector<double>> velocity_derivative_polynomials(const HeaveModel& m, double u, double s, int kmax) {
  const std::vector<double> g{(u - m.net_buoyancy) / m.inertia, 0.0, -s * m.drag / m.inertia};
  std::vector<std::vector<double>> p{{0.0, 1.0}};
  for (int k = 0; k < kmax; ++k) {
    const std::vector<double>& q = p.back();
    std::vector<double> next(q.size() + 1, 0.0);
    for (std::size_t j = 1; j < q.size(); ++j) {
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (j - 1 + i < next.size()) next[j - 1 + i] += static_cast<double>(j) * q[j] * g[i];
      }
    }
    p.push_back(next);
  }
  return p;
}

double max_abs_polynomial(const std::vector<double>& c, double lo, double hi) {
  double best = 0;
  for (int i = 0; i <= 256; ++i) {
    const double v = lo + (hi - lo) * i / 256.0;
    double y = 0;
    for (std::size_t j = c.size(); j-- > 0;) y = y * v + c[j];
    best = std::max(best, std::abs(y));
  }
  return 1.05 * best;  // the range is sampled densely; a margin for the sampling
}

// The phase whose thrust the sampled trajectory uses at time t (right-hand limit; the last point
// uses the last phase).
std::size_t phase_at(const Plan& plan, double t, bool last) {
  const auto phases = plan.phases();
  if (last) return phases.size() - 1;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (t < phases[i].end_time) return i;
  }
  return phases.size() - 1;
}

TEST(ClosedForm, SatisfiesTheCollocationConstraintsUpToTheQuadratureError) {
  for (const Problem& p : problem_set()) {
    const Plan plan = closed_form(p);
    const HeaveModel& m = p.model;
    const ThrustLimits& lim = p.constraints.thrust;
    const double peak = std::max(plan.peak_speed(), std::abs(p.start.velocity));
    const double max_f_z = peak;  // max |v|
    const double max_f_v = (std::max(lim.max - m.net_buoyancy, m.net_buoyancy - lim.min) + m.drag * peak * peak) / m.inertia;
    for (Method method : kMethods) {
      for (int n : {25, 100, 400}) {
        const Trajectory t = sample_plan(plan, method, n);
        const std::vector<double> g = defects(p, t);
        const double h = t.tf / n;
        const int per = method == Method::Trapezoidal ? 1 : 2;  // point stride of one interval
        // Bounds, boundary conditions.
        for (int i = 0; i < t.points(); ++i) {
          const auto k = static_cast<std::size_t>(i);
          EXPECT_GE(t.u[k], lim.min);
          EXPECT_LE(t.u[k], lim.max);
          if (std::isfinite(p.constraints.max_speed)) {
            EXPECT_LE(std::abs(t.v[k]), p.constraints.max_speed * (1 + 1e-12));
          }
        }
        EXPECT_NEAR(t.z.front(), p.start.depth, 1e-12);
        EXPECT_NEAR(t.v.front(), p.start.velocity, 1e-12);
        EXPECT_EQ(t.z.back(), p.target);
        EXPECT_EQ(t.v.back(), 0.0);
        double worst_smooth = 0, worst_switch = 0, tightness = 0;
        for (int k = 0; k < n; ++k) {
          const int a = per * k, b = per * (k + 1);
          const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
          const std::size_t pa = phase_at(plan, t.tau(a) * t.tf, false);
          const std::size_t pb = phase_at(plan, t.tau(b) * t.tf, b == t.points() - 1);
          const double rounding = 64 * std::numeric_limits<double>::epsilon() *
                                  (std::abs(t.z[ia]) + std::abs(t.z[ib]) + h * (max_f_z + max_f_v) + 1.0);
          std::vector<double> bound;  // per row of this interval
          if (pa == pb) {
            // Smooth: the classical quadrature remainders with the arc's derivatives.
            const Phase& ph = plan.phases()[pa];
            const auto d = velocity_derivative_polynomials(m, ph.thrust, ph.arc.direction, 5);
            const double lo = std::min(t.v[ia], t.v[ib]), hi = std::max(t.v[ia], t.v[ib]);
            auto dv = [&](int order) { return max_abs_polynomial(d[static_cast<std::size_t>(order)], lo, hi); };
            if (method == Method::Trapezoidal) {
              bound = {h * h * h / 12 * dv(2), h * h * h / 12 * dv(3)};
            } else {
              const double h4 = h * h * h * h;
              bound = {h4 / 384 * dv(3), h4 / 384 * dv(4), h4 * h / 2880 * dv(4), h4 * h / 2880 * dv(5)};
            }
          } else {
            // A switch (or a reversal) in the interval: the quadrature of a discontinuous f, O(h).
            if (method == Method::Trapezoidal) {
              bound = {2 * h * max_f_z, 2 * h * max_f_v};
            } else {
              bound = {0.75 * h * max_f_z, 0.75 * h * max_f_v, 2 * h * max_f_z, 2 * h * max_f_v};
            }
          }
          for (std::size_t r = 0; r < bound.size(); ++r) {
            const double defect = std::abs(g[static_cast<std::size_t>(k) * bound.size() + r]);
            EXPECT_LE(defect, bound[r] + rounding) << p.name << ", " << name(method) << ", N=" << n
                                                   << ", interval " << k << ", row " << r
                                                   << (pa == pb ? " (smooth)" : " (switch)");
            (pa == pb ? worst_smooth : worst_switch) = std::max(pa == pb ? worst_smooth : worst_switch, defect);
            if (pa == pb) tightness = std::max(tightness, defect / (bound[r] + rounding));
          }
        }
        std::printf("[ info ] %-40s %-15s N=%-3d worst defect: smooth %.1e (<= %.0f%% of its bound), switch %.1e\n",
                    p.name.c_str(), std::string(name(method)).c_str(), n, worst_smooth, 100 * tightness, worst_switch);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// No numerical optimum beats the closed form

// [s] RK4 error of the replay: halving its step moves the margins by at most 1.3e-8 s (speed-limited,
// Hermite-Simpson), 1e-9 s elsewhere; the smallest margin measured is 4.4e-6 s.
constexpr double kReplayTolerance = 1e-7;

TEST(NoNumericalOptimum, BeatsTheClosedForm) {
  const std::vector<Guess> guesses{{GuessKind::Linear, 0.5}, {GuessKind::Linear, 1.0}, {GuessKind::Linear, 3.0},
                                   {GuessKind::Naive, 1.0}};
  int converged = 0, below = 0;
  double worst_below = 0;
  for (const Problem& p : problem_set()) {
    const Plan plan = closed_form(p);
    for (Method method : kMethods) {
      int converged_here = 0;
      for (int n : {25, 50, 100, 200}) {
        for (const Guess& g : guesses) {
          const SolveResult r = solve(p, initial_guess(p, method, n, g, plan));
          const std::string what = p.name + ", " + std::string(name(method)) + ", N=" + std::to_string(n) +
                                   ", " + g.label();
          if (!r.converged) continue;
          ++converged;
          ++converged_here;
          EXPECT_LT(r.max_defect, 1e-7) << what;
          const Verdict v = verify_against_closed_form(p, r.solution);
          ASSERT_TRUE(v.ok()) << what << ": the replay never came to rest";
          // The exact statement: an admissible control (the NLP's, replayed) took at least the
          // closed-form minimum time to bring the plant to rest at the depth where it stopped.
          EXPECT_GE(v.margin, -kReplayTolerance) << what << ": t_stop " << v.replay.stop_time << ", closed form "
                                                 << v.bound << " to z = " << v.replay.stop_depth;
          // Its corollary for the NLP's own tf: below the closed form by at most its integration error.
          EXPECT_GE(r.solution.tf, plan.duration() - v.discretisation_error - kReplayTolerance) << what;
          if (r.solution.tf < plan.duration()) {
            ++below;
            worst_below = std::min(worst_below, (r.solution.tf - plan.duration()) / plan.duration());
          }
        }
      }
      EXPECT_GT(converged_here, 0) << p.name << ", " << name(method) << ": no solve converged";
    }
  }
  std::printf("[ info ] %d converged solves, %d with tf below the closed form (worst relative %.2e)\n", converged,
              below, worst_below);
}

TEST(NoNumericalOptimum, ReplayCheckExposesASlowerThanOptimalClosedForm) {
  // Compared with the closed form for a narrower thrust range (1 N less each way), which is not the
  // minimum time of the NLP's problem, the NLP's replayed control must come out ahead.
  for (const Problem& p : {problem_set()[1], problem_set()[3]}) {
    for (Method method : kMethods) {
      const SolveResult r = solve(p, initial_guess(p, method, 100, {GuessKind::Linear, 1.0}, closed_form(p)));
      ASSERT_TRUE(r.converged) << p.name;
      EXPECT_GE(verify_against_closed_form(p, r.solution).margin, -kReplayTolerance);
      const Constraints narrower{{p.constraints.thrust.min + 1.0, p.constraints.thrust.max - 1.0}};
      EXPECT_LT(verify_against_closed_form(p, r.solution, &narrower).margin, -kReplayTolerance) << p.name;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Fine mesh

// Tolerances at N = 200 from the measured convergence (docs/collocation.md): the trapezoidal error is
// about 2e-2 * (25/N)^2 at worst (3e-4 at N = 200), Hermite-Simpson's at most 2.5e-5 there.
double fine_mesh_tolerance(Method method) { return method == Method::Trapezoidal ? 1e-3 : 1e-4; }

TEST(FineMesh, MatchesTheClosedFormTimeAndItsBangBangControl) {
  constexpr int kN = 200;
  for (const Problem& p : problem_set()) {
    const Plan plan = closed_form(p);
    for (Method method : kMethods) {
      // From the linear guess; the overshoot problem needs the naive one (docs/collocation.md).
      SolveResult r = solve(p, initial_guess(p, method, kN, {GuessKind::Linear, 1.0}, plan));
      if (!r.converged) r = solve(p, initial_guess(p, method, kN, {GuessKind::Naive, 1.0}, plan));
      ASSERT_TRUE(r.converged) << p.name << ", " << name(method);
      const double rel = (r.solution.tf - plan.duration()) / plan.duration();
      EXPECT_LE(std::abs(rel), fine_mesh_tolerance(method)) << p.name << ", " << name(method);

      if (std::isfinite(p.constraints.max_speed)) continue;  // the cruise thrust is interior
      // Bang-bang: every point more than one interval away from the closed form's switch uses the
      // closed form's thrust there, to 0.1 % of the range.
      ASSERT_EQ(plan.switch_times().size(), 1u) << p.name;
      const double ts = plan.switch_times()[0], h = r.solution.tf / kN;
      const double range = p.constraints.thrust.max - p.constraints.thrust.min;
      int interior = 0;
      for (int i = 0; i < r.solution.points(); ++i) {
        const double t = r.solution.tau(i) * r.solution.tf;
        const double u = r.solution.u[static_cast<std::size_t>(i)];
        const bool at_bound = std::min(u - p.constraints.thrust.min, p.constraints.thrust.max - u) < 1e-3 * range;
        if (!at_bound) ++interior;
        if (std::abs(t - ts) > h) {
          const double expected = i + 1 == r.solution.points() ? plan.phases().back().thrust : plan.at(t).thrust;
          EXPECT_NEAR(u, expected, 1e-3 * range) << p.name << ", " << name(method) << ", t = " << t;
        }
      }
      EXPECT_LE(interior, 2) << p.name << ", " << name(method);
    }
  }
}

}  // namespace
}  // namespace heave::collocation
