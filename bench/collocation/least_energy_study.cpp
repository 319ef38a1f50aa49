#include "least_energy_study.hpp"

#include <cmath>
#include <limits>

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

EnergyComparison compare_least_energy(const EnergyCase& c, const std::vector<int>& meshes, double max_cpu_s) {
  EnergyComparison out;
  const PowerModel power = c.power();
  const TimeOptimalPlanner planner(c.model, Constraints{c.thrust});
  const std::optional<double> deadline = c.deadline < 1e5 ? std::optional<double>(c.deadline) : std::nullopt;
  const LeastEnergyResult family = plan_least_energy(planner, power, c.start, c.target, deadline);
  out.family_wh = family.energy_wh;
  out.family_cruise_m_s = family.plan.speed_limit();
  out.family_tf_s = family.plan.duration();
  out.time_optimal_wh = family.time_optimal_energy_wh;
  out.gap = std::numeric_limits<double>::quiet_NaN();

  Problem problem{c.name, c.model, Constraints{c.thrust}, c.start, c.target};
  EnergyObjective e;
  e.hotel = c.hotel;
  e.coefficient = 1.0 / (c.efficiency * std::sqrt(2.0 * power.water_density * c.disk_area));
  e.deadline = c.deadline;
  problem.energy = e;
  SolveOptions options;
  options.max_cpu_time = max_cpu_s;
  options.max_iter = 3000;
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
