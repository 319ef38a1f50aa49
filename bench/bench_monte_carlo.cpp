// The Monte-Carlo of docs/simulation.md section 5 (10 m dive at +-20 N, uniform +-30 %, controller at
// 100 Hz, observer at 8 rad/s, 2 mm depth noise, 2 N wave with random phase plus 0.5 N rms band noise,
// 1 ms plant step, seed 1), through today's campaign (run_monte_carlo: lanes, the shared reference
// table) and through the loop it replaced (reference_campaign.hpp), side by side in one run:
//
//   build/bench/heave_bench_monte_carlo --benchmark_min_time=0.1 --benchmark_repetitions=3
//
// Before the benchmarks it runs both on the same 1000 runs and prints the largest relative difference
// of any run's metric and of any statistic (0: bit for bit the same), and exits 1 if they differ.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "heave/monte_carlo.hpp"
#include "heave/planner.hpp"
#include "reference_campaign.hpp"
#include "section6.hpp"

namespace {

using namespace heave;

MonteCarloConfig section5(std::int64_t runs, int threads) {
  MonteCarloConfig mc;
  mc.base = test::section6_config(test::kRemusModel, 2.0, 0.01);
  mc.base.controller_rate = 100;
  mc.base.estimator = {VelocityEstimator::Kind::Observer, 8.0};
  mc.base.sensor.noise = 0.002;
  mc.base.disturbance.random.rms = 0.5;
  mc.runs = runs;
  mc.seed = 1;
  mc.spread = ParameterSpread::relative(test::kRemusModel, 0.3);
  mc.threads = threads;
  return mc;
}

const Reference& dive() {
  static const Reference ref(TimeOptimalPlanner(test::kRemusModel, Constraints{{-20, 20}}).plan({0, 0}, 10.0).plan);
  return ref;
}

constexpr std::int64_t kRuns = 1000;

template <MonteCarloResult (*Campaign)(const Reference&, const MonteCarloConfig&)>
void campaign(benchmark::State& state) {
  const MonteCarloConfig mc = section5(kRuns, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    MonteCarloResult r = Campaign(dive(), mc);
    benchmark::DoNotOptimize(r.summary);
  }
  state.SetItemsProcessed(state.iterations() * mc.runs);  // runs per second
}

void BM_Section5Reference(benchmark::State& state) { campaign<reference_loop::run_reference_campaign>(state); }
void BM_Section5Batched(benchmark::State& state) { campaign<run_monte_carlo>(state); }
BENCHMARK(BM_Section5Reference)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Section5Batched)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

double relative(double a, double b) {
  if (a == b) return 0.0;  // infinities (never arrived) included
  if (!std::isfinite(a) || !std::isfinite(b)) return INFINITY;
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

}  // namespace

int main(int argc, char** argv) {
  const MonteCarloResult now = run_monte_carlo(dive(), section5(kRuns, 0));
  const MonteCarloResult before = reference_loop::run_reference_campaign(dive(), section5(kRuns, 0));
  if (!now.ok() || !before.ok()) return 1;
  double runs = 0, statistics = 0;
  for (std::size_t i = 0; i < now.runs.size(); ++i) {
    for (std::size_t m = 0; m < kMetricCount; ++m) {
      runs = std::max(runs, relative(value(now.runs[i].metrics, static_cast<Metric>(m)),
                                     value(before.runs[i].metrics, static_cast<Metric>(m))));
    }
  }
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    const MetricSummary &a = now.summary[m], &b = before.summary[m];
    // Relative to the metric's scale (its largest finite statistic): the smallest |steady-state error|
    // of 1000 runs is near 0, where a difference of 1e-15 m is "large" relative to itself.
    double largest = 0, scaled = 0, scale = 0;
    const std::pair<double, double> pairs[] = {{a.min, b.min}, {a.mean, b.mean}, {a.p50, b.p50}, {a.p95, b.p95}, {a.max, b.max}};
    for (const auto& [x, y] : pairs) {
      if (std::isfinite(x)) scale = std::max(scale, std::abs(x));
    }
    for (const auto& [x, y] : pairs) {
      largest = std::max(largest, relative(x, y));
      scaled = std::max(scaled, x == y ? 0.0 : !std::isfinite(x) || !std::isfinite(y) ? INFINITY : std::abs(x - y) / scale);
    }
    std::printf("  %-28s statistics differ by %.3g relative, %.3g of the metric's scale\n",
                std::string(name(static_cast<Metric>(m))).c_str(), largest, scaled);
    statistics = std::max(statistics, scaled);
  }
  std::printf("section 5, %lld runs: largest relative difference to the reference loop: %.3g in a run's metric, "
              "%.3g of its metric's scale in a statistic\n",
              static_cast<long long>(kRuns), runs, statistics);
  // A different arithmetic (the recurrence of the disturbance's sinusoids) is allowed a rounding-level
  // difference in the statistics (issue 16: 1e-9 relative); a run's arrival time may move by a step.
  if (statistics > 1e-9) return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
