#pragma once
// Direct collocation of heave's minimum-time problem, solved with IPOPT, for comparison against the
// closed-form planner (docs/collocation.md).
//
//     minimise tf  subject to  z' = v,  a*v' = u - N - b*v|v|,  u1 <= u <= u2,  |v| <= v_m (optional)
//                              z(0) = z0, v(0) = v0, z(tf) = ze, v(tf) = 0
//
// on normalised time tau = t/tf in [0, 1], a uniform mesh of N intervals, tf a decision variable.
// Trapezoidal collocation (states and control at the N+1 nodes) or Hermite-Simpson in separated form
// (states and control also at the N interval midpoints). Exact first and second derivatives (see
// collocation.cpp for the formulas).
//
// This header hides IPOPT: the runner and the tests see plain structs.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "heave/planner.hpp"

namespace heave::collocation {

enum class Method { Trapezoidal, HermiteSimpson };
std::string_view name(Method method);  // "trapezoidal", "hermite-simpson"

// The minimum-energy objective (docs/collocation.md, "Least energy"): minimise
//     E = integral over [0, tf] of (hotel + c |u|^1.5) dt / 3600   [Wh]
// (heave-model.md section 12, momentum-theory thrusters, c = 1 / (efficiency sqrt(2 rho A))) by the
// quadrature of the collocation method, with tf free (or at most `deadline`). |u|^1.5 is C^1 with an
// unbounded second derivative at u = 0; the NLP uses (u^2 + eps^2)^0.75 - eps^1.5, which differs from it
// by less than eps^1.5 everywhere (1e-3 N^1.5 at eps = 0.01 N: 4e-4 W at c = 0.44).
struct EnergyObjective {
  double hotel = 0;             // [W]
  double coefficient = 0;       // c [W / N^1.5]
  double smoothing = 1e-2;      // eps [N]
  double deadline = 1e5;        // tf <= deadline [s]
  double thruster_power(double u) const;  // the smoothed c |u|^1.5 [W]
};

// One minimum-time problem: a vehicle, its designed thrust range and optional speed limit, a start
// state and the target depth (arrival at rest); with `energy`, the minimum-energy problem instead.
struct Problem {
  std::string name;
  HeaveModel model;
  Constraints constraints;
  State start;
  double target = 0;  // [m]
  std::optional<EnergyObjective> energy{};
};

// The problems of the comparison: rest-to-rest descents and ascent on the REMUS-like set and the
// generic set of heave-model.md section 8, a speed-limited dive and two moving starts.
std::vector<Problem> problem_set();

// The decision variables of one NLP, point by point. Points are the mesh nodes (trapezoidal:
// tau_p = p/N, p = 0..N) or nodes and midpoints (Hermite-Simpson: tau_p = p/(2N), p = 0..2N, odd p
// are midpoints).
struct Trajectory {
  Method method = Method::Trapezoidal;
  int intervals = 0;      // N
  double tf = 0;          // [s]
  std::vector<double> z;  // [m], one per point
  std::vector<double> v;  // [m/s]
  std::vector<double> u;  // [N]

  int points() const { return static_cast<int>(z.size()); }
  double tau(int p) const;  // normalised time of point p
};

int point_count(Method method, int intervals);

// The objective at a trajectory: tf, or with an energy objective its quadrature [Wh].
double objective(const Problem& problem, const Trajectory& trajectory);

// Initial guesses.
enum class GuessKind {
  Linear,      // tf = factor * closed-form time; z, v linear from the start state to the target at
               // rest; u = N (hover)
  Naive,       // tf = 1 s, z = v = u = 0 (the boundary values are fixed by the bounds anyway)
  ClosedForm,  // the closed-form plan sampled at the points (a warm start at the optimum)
};
struct Guess {
  GuessKind kind = GuessKind::Linear;
  double factor = 1.0;  // Linear only
  std::string label() const;  // "lin 0.5x", "naive", "closed form"
};

Trajectory initial_guess(const Problem& problem, Method method, int intervals, const Guess& guess,
                         const Plan& closed_form);

// The closed-form plan sampled at the points of the mesh, with tf = plan.duration(). The control at a
// point is the plan's thrust there (right-hand limit at a switch); at the final point, the last
// phase's thrust (not the hover thrust that follows the arrival).
Trajectory sample_plan(const Plan& plan, Method method, int intervals);

// The NLP's equality constraints (the collocation defects, in the order of the rows of the NLP:
// per interval trapezoidal {z, v}, Hermite-Simpson {interpolation z, interpolation v, Simpson z,
// Simpson v}) evaluated at a trajectory, by the same code IPOPT calls. The defects have the units of
// the states (m, m/s): state increment minus its quadrature.
std::vector<double> defects(const Problem& problem, const Trajectory& trajectory);

struct SolveOptions {
  double tol = 1e-8;          // IPOPT "tol"
  int max_iter = 500;         // IPOPT "max_iter"
  double max_cpu_time = 5.0;  // IPOPT "max_cpu_time" [s]
  int print_level = 0;        // IPOPT console output
  std::string extra;          // more IPOPT options, in ipopt.opt syntax ("mu_strategy adaptive\n...")
  double drag_smoothing = 0;  // 0: the exact v|v|; eps > 0: v*sqrt(v^2 + eps^2) (an experiment: it
                              // changes the problem, see collocation_nlp.hpp)
};

struct NlpSize {
  int variables = 0;
  int constraints = 0;
  int jacobian_nonzeros = 0;
  int hessian_nonzeros = 0;  // lower triangle
};

struct SolveResult {
  int status = 0;           // Ipopt::ApplicationReturnStatus
  std::string status_name;  // "Solve_Succeeded", ...
  bool converged = false;   // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  double solve_ms = 0;      // wall time of IpoptApplication::OptimizeTNLP
  double solve_cpu_ms = 0;  // process CPU time of the same call (less sensitive to a busy machine)
  long peak_rss_kib = -1;   // rise of the process's peak resident set during the solve (-1: unknown)
  NlpSize size;
  Trajectory solution;      // the last iterate (the optimum when converged)
  double max_defect = 0;    // max |defect| at the solution [m or m/s]
};

SolveResult solve(const Problem& problem, const Trajectory& start, const SolveOptions& options = {});

// IPOPT's derivative checker (first and second order) at `point`. Returns the number of entries the
// checker flagged, or -1 if it did not run; `log` receives its report. `hessian_fault` adds that value
// to one entry of the Hessian of the Lagrangian (a deliberately wrong derivative, to show that the
// checker sees it).
int derivative_check(const Problem& problem, const Trajectory& point, std::string* log = nullptr,
                     double hessian_fault = 0.0, double drag_smoothing = 0.0);

NlpSize nlp_size(Method method, int intervals);

}  // namespace heave::collocation
