#include "least_energy_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "heave/least_energy.hpp"

namespace heave::collocation {

PowerModel EnergyCase::power() const {
  PowerModel p;
  p.hotel = hotel;
  p.kind = PowerModel::Thrusters::MomentumTheory;
  p.disk_area = disk_area;
  p.efficiency = efficiency;
  return p;
}

std::vector<EnergyCase> least_energy_cases() {
  const HeaveModel remus{30.479 + 35.5, 131.0, 7.0};  // heave-model.md section 8
  const HeaveModel generic{150.0, 120.0, 10.0};
  const HeaveModel rov{1500.0, 900.0, -40.0};        // a heavy work-class ROV, slightly negative
  const ThrustLimits remus_thrust{-30.0, 30.0}, generic_thrust{-70.0, 110.0}, rov_thrust{-800.0, 800.0};
  return {
      {"remus 0 -> 2 m, 40 W", remus, remus_thrust, {0, 0}, 2.0, 40, 0.01, 0.5},
      {"remus 0 -> 10 m, 40 W", remus, remus_thrust, {0, 0}, 10.0, 40, 0.01, 0.5},
      {"remus 0 -> 50 m, 40 W", remus, remus_thrust, {0, 0}, 50.0, 40, 0.01, 0.5},
      {"remus 0 -> -10 m (ascent), 40 W", remus, remus_thrust, {0, 0}, -10.0, 40, 0.01, 0.5},
      {"remus 0 -> 10 m, 5 W", remus, remus_thrust, {0, 0}, 10.0, 5, 0.01, 0.5},
      {"remus 0 -> 10 m, 200 W", remus, remus_thrust, {0, 0}, 10.0, 200, 0.01, 0.5},
      {"remus 0 -> 10 m, 40 W, by 60 s", remus, remus_thrust, {0, 0}, 10.0, 40, 0.01, 0.5, 60.0},
      {"remus 0 @0.4 m/s -> 5 m, 40 W", remus, remus_thrust, {0, 0.4}, 5.0, 40, 0.01, 0.5},
      {"generic 0 -> 5 m, 60 W", generic, generic_thrust, {0, 0}, 5.0, 60, 0.03, 0.6},
      {"generic 0 -> 30 m, 60 W", generic, generic_thrust, {0, 0}, 30.0, 60, 0.03, 0.6},
      {"generic 0 -> -20 m (ascent), 60 W", generic, generic_thrust, {0, 0}, -20.0, 60, 0.03, 0.6},
      {"rov 0 -> 20 m, 500 W", rov, rov_thrust, {0, 0}, 20.0, 500, 0.2, 0.4},
      {"rov 0 -> -50 m (ascent), 500 W", rov, rov_thrust, {0, 0}, -50.0, 500, 0.2, 0.4},
  };
}

std::vector<EnergyCase> random_energy_cases(unsigned long long seed, int count) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto log_uniform = [&](double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); };
  std::vector<EnergyCase> out;
  for (int i = 0; i < count; ++i) {
    EnergyCase c;
    const double a = log_uniform(30, 3000);
    const double b = a * log_uniform(0.5, 2.0);
    const double n = 9.81 * a * uniform(-0.012, 0.012);
    c.model = HeaveModel{a, b, n};
    const double up = a * uniform(0.3, 0.8);
    const double down = a * uniform(0.3, 0.8);
    c.thrust = ThrustLimits{n - down, n + up};
    c.disk_area = std::pow(a / 1000.0, 2.0 / 3.0) * uniform(0.05, 0.2);
    c.efficiency = uniform(0.3, 0.7);
    c.hotel = 40.0 * std::pow(a / 66.0, 2.0 / 3.0) * log_uniform(0.25, 4.0);
    const double distance = log_uniform(1, 100);
    const double sign = uniform(0, 1) < 0.5 ? 1.0 : -1.0;
    c.target = sign * distance;
    c.start = State{0, 0};
    if (!(uniform(0, 1) < 0.75)) {
      const double push = sign > 0 ? c.thrust.max - n : n - c.thrust.min;
      c.start.velocity = sign * uniform(0.2, 0.8) * std::sqrt(push / b);
    }
    char name[160];
    std::snprintf(name, sizeof name, "random %d (%.4g, %.4g, %.4g; %.4g..%.4g N; %.3g m^2, %.2f) %.3g m/s -> %.4g m, %.4g W",
                  i, a, b, n, c.thrust.min, c.thrust.max, c.disk_area, c.efficiency, c.start.velocity, c.target, c.hotel);
    c.name = name;
    out.push_back(c);
  }
  return out;
}

namespace {

LeastEnergyResult family_of(const EnergyCase& c) {
  const TimeOptimalPlanner planner(c.model, Constraints{c.thrust});
  const std::optional<double> deadline = c.deadline < 1e5 ? std::optional<double>(c.deadline) : std::nullopt;
  return plan_least_energy(planner, c.power(), c.start, c.target, deadline);
}

Problem problem_of(const EnergyCase& c) {
  Problem problem{c.name, c.model, Constraints{c.thrust}, c.start, c.target};
  EnergyObjective e;
  e.hotel = c.hotel;
  e.coefficient = 1.0 / (c.efficiency * std::sqrt(2.0 * c.power().water_density * c.disk_area));
  e.deadline = c.deadline;
  problem.energy = e;
  return problem;
}

SolveOptions options_of(double max_cpu_s) {
  SolveOptions options;
  options.max_cpu_time = max_cpu_s;
  options.max_iter = 3000;
  return options;
}

}  // namespace

Plan least_energy_family_plan(const EnergyCase& c) { return family_of(c).plan; }

Trajectory least_energy_solution(const EnergyCase& c, int intervals, double max_cpu_s) {
  const Plan plan = least_energy_family_plan(c);
  return solve(problem_of(c), sample_plan(plan, Method::HermiteSimpson, intervals), options_of(max_cpu_s)).solution;
}

EnergyComparison compare_least_energy(const EnergyCase& c, const std::vector<int>& meshes, double max_cpu_s) {
  EnergyComparison out;
  LeastEnergyResult family;
  out.family_ms = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    family = family_of(c);
    const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - t0;
    out.family_ms = std::min(out.family_ms, ms.count());
  }
  out.family_coasts = family.plan.kind() == PlanKind::AccelerateCruiseCoastBrake;
  out.family_wh = family.energy_wh;
  out.family_cruise_m_s = family.plan.speed_limit();
  out.family_tf_s = family.plan.duration();
  out.time_optimal_wh = family.time_optimal_energy_wh;
  out.gap = std::numeric_limits<double>::quiet_NaN();

  const Problem problem = problem_of(c);
  const SolveOptions options = options_of(max_cpu_s);
  for (const int n : meshes) {
    const Trajectory guess = sample_plan(family.plan, Method::HermiteSimpson, n);
    const SolveResult r = solve(problem, guess, options);
    MeshSolve m;
    m.intervals = n;
    m.converged = r.converged && r.max_defect < 1e-6;
    m.status = r.converged ? "defect" : r.status_name;
    m.energy_wh = objective(problem, r.solution);
    m.tf = r.solution.tf;
    m.max_defect = r.max_defect;
    out.meshes.push_back(m);
    if (m.converged) {
      out.gap = out.family_wh / m.energy_wh - 1.0;
      out.nlp_tf_s = m.tf;
    }
  }
  return out;
}

}  // namespace heave::collocation
