// The energy objective's family (heave/least_energy.hpp: accelerate and brake at the designed thrusts,
// cruise at the best speed) against the true minimum-energy trajectory, solved as a numerical optimal
// control problem with the same power model (direct collocation, IPOPT; collocation.hpp EnergyObjective).
// Prints a markdown table: the family's energy, the numerical optimum on each mesh and the gap.
// See docs/collocation.md, "Least energy".
//
//   build/bench/collocation/heave_bench_least_energy                 # the study (~10-60 s)
//   build/bench/collocation/heave_bench_least_energy --mesh 100,400 --filter remus
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "collocation.hpp"
#include "least_energy_study.hpp"

int main(int argc, char** argv) {
  using namespace heave;
  using namespace heave::collocation;
  CLI::App app{"The least-energy family against a numerical minimum-energy optimum (IPOPT)"};
  std::vector<int> meshes{100, 200, 400};
  std::string filter;
  double max_cpu = 20;
  app.add_option("--mesh", meshes, "Hermite-Simpson mesh sizes")->delimiter(',');
  app.add_option("--filter", filter, "Only the cases whose name contains this text");
  app.add_option("--max-cpu", max_cpu, "IPOPT max_cpu_time per solve [s]");
  CLI11_PARSE(app, argc, argv);

  std::printf("| case | family Wh | cruise m/s | time-optimal Wh |");
  for (const int n : meshes) std::printf(" NLP N=%d Wh |", n);
  std::printf(" gap %% (finest) | NLP tf s | family tf s |\n|---|---|---|---|");
  for (std::size_t i = 0; i < meshes.size(); ++i) std::printf("---|");
  std::printf("---|---|---|\n");
  double worst = 0;
  for (const EnergyCase& c : least_energy_cases()) {
    if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    const EnergyComparison r = compare_least_energy(c, meshes, max_cpu);
    std::printf("| %s | %.6f | %.4f | %.6f |", c.name.c_str(), r.family_wh, r.family_cruise_m_s, r.time_optimal_wh);
    for (const MeshSolve& m : r.meshes) {
      if (m.converged) {
        std::printf(" %.6f |", m.energy_wh);
      } else {
        std::printf(" %s |", m.status.c_str());
      }
    }
    std::printf(" %.3f | %.3f | %.3f |\n", 100 * r.gap, r.nlp_tf_s, r.family_tf_s);
    if (std::isfinite(r.gap)) worst = std::max(worst, r.gap);
  }
  std::printf("\nLargest gap (family above the finest numerical optimum): %.3f %%\n", 100 * worst);
  return 0;
}
