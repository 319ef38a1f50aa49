// The least-energy family against the numerical minimum-energy optimum (docs/collocation.md, "Least
// energy"): the energy objective's exact derivatives pass IPOPT's checker; the NLP warm-started from the
// family converges, is never worse than the family it started from (up to the quadrature's error), and
// the family stays within the gap the documentation states; the NLP's objective at the family's sampled
// plan is the plan's exact energy (the quadrature is exact for piecewise-constant power up to the
// switches' intervals).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "collocation.hpp"
#include "heave/least_energy.hpp"
#include "least_energy_study.hpp"

namespace heave::collocation {
namespace {

// The largest gap of docs/collocation.md's table (the family above the numerical optimum), with a margin.
constexpr double kDocumentedWorstGap = 0.01;  // the bound; measured 0.69 % (generic 0 -> 5 m, 60 W) on the table of heave-model.md section 12

Problem energy_problem(const EnergyCase& c) {
  Problem p{c.name, c.model, Constraints{c.thrust}, c.start, c.target};
  EnergyObjective e;
  e.hotel = c.hotel;
  e.coefficient = 1.0 / (c.efficiency * std::sqrt(2.0 * 1025.0 * c.disk_area));
  e.deadline = c.deadline;
  p.energy = e;
  return p;
}

TEST(LeastEnergyNlp, DerivativesPassIpoptsChecker) {
  const std::vector<EnergyCase> cases = least_energy_cases();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const EnergyCase& c : {cases[0], cases[3], cases[8]}) {
    const Problem p = energy_problem(c);
    const Plan plan = TimeOptimalPlanner(c.model, Constraints{c.thrust}).plan(c.start, c.target).plan;
    for (const Method method : {Method::Trapezoidal, Method::HermiteSimpson}) {
      Trajectory t = sample_plan(plan, method, 8);
      for (int i = 0; i < t.points(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        t.v[k] = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.05 + 0.5 * unit(rng));
        t.u[k] = c.thrust.min + unit(rng) * (c.thrust.max - c.thrust.min);  // both signs, near 0 too
      }
      std::string log;
      EXPECT_EQ(derivative_check(p, t, &log), 0) << c.name << " " << name(method) << "\n" << log;
    }
  }
}

TEST(LeastEnergyNlp, ObjectiveAtASampledPlanIsItsEnergy) {
  // A fine mesh: the quadrature is exact on every interval without a switch, so it tends to the exact
  // energy as the mesh is refined.
  const EnergyCase c = least_energy_cases()[1];
  const Problem p = energy_problem(c);
  const LeastEnergyResult family = plan_least_energy(TimeOptimalPlanner(c.model, Constraints{c.thrust}), c.power(),
                                                     c.start, c.target);
  double previous = kInfinity;
  for (const int n : {100, 1000, 10000}) {
    const double e = objective(p, sample_plan(family.plan, Method::HermiteSimpson, n));
    const double err = std::abs(e - family.energy_wh);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous, 1e-3 * family.energy_wh);
}

TEST(LeastEnergyNlp, TheNumericalOptimumNeverLosesToTheFamilyAndTheGapIsTheDocumentedOne) {
  double worst = 0;
  for (const EnergyCase& c : least_energy_cases()) {
    const EnergyComparison r = compare_least_energy(c, {200}, 30);
    ASSERT_EQ(r.meshes.size(), 1u);
    ASSERT_TRUE(r.meshes[0].converged) << c.name << ": " << r.meshes[0].status;
    // The optimum may undercut the family's exact energy only by the quadrature's error at the family's
    // switches (a fraction of an interval at most at each): 0.2 % at N = 200.
    EXPECT_GT(r.gap, -2e-3) << c.name;
    EXPECT_LE(r.nlp_tf_s, c.deadline * (1 + 1e-9)) << c.name;
    worst = std::max(worst, r.gap);
  }
  EXPECT_LT(worst, kDocumentedWorstGap);
}

}  // namespace
}  // namespace heave::collocation
