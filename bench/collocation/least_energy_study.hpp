#pragma once
// The least-energy comparison (docs/collocation.md, "Least energy"): for a set of vehicles, moves and
// momentum-theory power models, the energy of heave's least-energy family (plan_least_energy) against
// the minimum-energy trajectory that direct collocation with IPOPT finds for the same power model,
// warm-started from the family's plan. Shared by heave_bench_least_energy and the tests.
#include <string>
#include <vector>

#include "collocation.hpp"
#include "heave/power.hpp"

namespace heave::collocation {

struct EnergyCase {
  std::string name;
  HeaveModel model;
  ThrustLimits thrust;
  State start;
  double target = 0;         // [m]
  double hotel = 0;          // [W]
  double disk_area = 0;      // [m^2]
  double efficiency = 0;     // (0, 1]
  double deadline = 1e5;     // arrive by [s] (1e5: none)
  PowerModel power() const;  // momentum theory, rho = 1025
};

std::vector<EnergyCase> least_energy_cases();

// The wider check, "where users go" (heave-model.md section 12, "Against the numerical optimum"):
// `count` seeded random vehicles, power models and moves. std::mt19937_64(seed) drawn in this order per
// case with std::uniform_real_distribution<double> (log-uniform: exp of a uniform in the logs):
//   a = log-uniform(30, 3000) kg;  b = a * log-uniform(0.5, 2) kg/m;  N = 9.81 a * uniform(-0.012, 0.012) N;
//   u2 = N + a * uniform(0.3, 0.8) N;  u1 = N - a * uniform(0.3, 0.8) N;
//   disk area = (a / 1000)^(2/3) * uniform(0.05, 0.2) m^2;  efficiency = uniform(0.3, 0.7);
//   hotel = 40 (a / 66)^(2/3) * log-uniform(0.25, 4) W;
//   distance = log-uniform(1, 100) m, down when uniform(0, 1) < 0.5, else up;
//   start at rest when uniform(0, 1) < 0.75, else moving towards the target at uniform(0.2, 0.8) of the
//   designed push's terminal speed.
std::vector<EnergyCase> random_energy_cases(unsigned long long seed, int count);

struct MeshSolve {
  int intervals = 0;
  bool converged = false;
  std::string status;
  double energy_wh = 0;  // the NLP's objective at its solution
  double tf = 0;         // [s]
  double max_defect = 0;
};

struct EnergyComparison {
  double family_wh = 0, family_cruise_m_s = 0, family_tf_s = 0;  // cruise: NaN when no limit binds
  double time_optimal_wh = 0;
  double family_ms = 0;            // wall time of plan_least_energy [ms], the least of 3 calls
  bool family_coasts = false;      // whether the answer has a coast phase
  std::vector<MeshSolve> meshes;  // Hermite-Simpson, in the order asked
  double nlp_tf_s = 0;            // of the finest converged mesh
  double gap = 0;                 // family_wh / (finest converged NLP energy) - 1; NaN when none converged
};

// The family's plan of a case (plan_least_energy) and the NLP's solution on one Hermite-Simpson mesh,
// warm-started from it (for the bench's --dump).
Plan least_energy_family_plan(const EnergyCase& c);
Trajectory least_energy_solution(const EnergyCase& c, int intervals, double max_cpu_s = 20);

EnergyComparison compare_least_energy(const EnergyCase& c, const std::vector<int>& meshes, double max_cpu_s = 20);

}  // namespace heave::collocation
