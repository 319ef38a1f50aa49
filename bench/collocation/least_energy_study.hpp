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
  std::vector<MeshSolve> meshes;  // Hermite-Simpson, in the order asked
  double nlp_tf_s = 0;            // of the finest converged mesh
  double gap = 0;                 // family_wh / (finest converged NLP energy) - 1; NaN when none converged
};

EnergyComparison compare_least_energy(const EnergyCase& c, const std::vector<int>& meshes, double max_cpu_s = 20);

}  // namespace heave::collocation
