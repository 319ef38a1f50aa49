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
  int random = 0;
  unsigned long long seed = 15;
  app.add_option("--random", random, "Instead of the table, this many seeded random cases (least_energy_study.hpp)");
  app.add_option("--seed", seed, "Seed of the random cases");
  bool dump = false;
  app.add_flag("--dump", dump,
               "For each case, print t, z, v, u of the finest mesh's NLP solution beside the family's plan at the "
               "same times (columns t_s nlp_z_m nlp_v_m_s nlp_u_n plan_z_m plan_v_m_s plan_u_n)");
  CLI11_PARSE(app, argc, argv);
  const std::vector<EnergyCase> cases = random > 0 ? random_energy_cases(seed, random) : least_energy_cases();
  if (dump) {
    for (const EnergyCase& c : cases) {
      if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
      const Trajectory t = least_energy_solution(c, meshes.back(), max_cpu);
      const Plan plan = least_energy_family_plan(c);
      std::printf("# %s: NLP tf %.4f s, family tf %.4f s\n# t_s nlp_z_m nlp_v_m_s nlp_u_n plan_z_m plan_v_m_s plan_u_n\n",
                  c.name.c_str(), t.tf, plan.duration());
      for (int p = 0; p < t.points(); ++p) {
        const auto k = static_cast<std::size_t>(p);
        const double time = t.tau(p) * t.tf;
        const Sample s = plan.at(time);
        std::printf("%.5f %.6f %.6f %.5f %.6f %.6f %.5f\n", time, t.z[k], t.v[k], t.u[k], s.depth, s.velocity,
                    s.thrust);
      }
      std::printf("\n");
    }
    return 0;
  }

  std::printf("| case | family Wh | cruise m/s | time-optimal Wh |");
  for (const int n : meshes) std::printf(" NLP N=%d Wh |", n);
  std::printf(" gap %% (finest) | NLP tf s | family tf s | coast | family ms |\n|---|---|---|---|");
  for (std::size_t i = 0; i < meshes.size(); ++i) std::printf("---|");
  std::printf("---|---|---|---|---|\n");
  double worst = 0;
  int unconverged = 0;
  for (const EnergyCase& c : cases) {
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
    std::printf(" %.3f | %.3f | %.3f | %s | %.1f |\n", 100 * r.gap, r.nlp_tf_s, r.family_tf_s, r.family_coasts ? "yes" : "no",
                r.family_ms);
    if (std::isfinite(r.gap)) {
      worst = std::max(worst, r.gap);
    } else {
      ++unconverged;
    }
  }
  std::printf("\nLargest gap (family above the finest numerical optimum): %.3f %%; %d cases without a converged NLP\n",
              100 * worst, unconverged);
  return 0;
}
