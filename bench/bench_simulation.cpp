// Simulator cost: one simulated second at a 1 ms plant step with the controller at 1 kHz, for each
// controller and for the heavier options (observer, lag, disturbances, a 1000-point series), against a
// plain hand-written RK4 + sliding-mode loop over the same plan as the yardstick; and Monte-Carlo runs per
// second on every core. Items processed = simulated seconds (or runs).
// Run: build/bench/heave_bench_simulation --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "heave/monte_carlo.hpp"
#include "heave/planner.hpp"
#include "heave/simulation.hpp"

namespace {

const heave::HeaveModel kRemus{65.979, 131.0, 7.0};
constexpr double kHorizon = 40.0;  // [s]: the 10 m dive (33.2 s) and 6.8 s of hover

heave::Plan remus_plan() {
  return heave::TimeOptimalPlanner(kRemus, heave::Constraints{{-20, 20}}).plan({0, 0}, 10.0).plan;
}

heave::SimulationConfig lean_config() {
  heave::SimulationConfig c;
  c.plant = {kRemus.inertia * 1.2, kRemus.drag * 0.8, kRemus.net_buoyancy * 1.3};
  c.nominal = kRemus;
  c.horizon = kHorizon;
  c.plant_step = 1e-3;
  c.controller_rate = 1000;
  c.estimator.kind = heave::VelocityEstimator::Kind::TrueVelocity;
  c.sliding_mode.lambda = 2.0;
  c.sliding_mode.boundary_layer = 0.01;
  c.sliding_mode.uncertainty = heave::Uncertainty::relative(kRemus, 0.3, 2.0);
  c.series_points = 0;
  return c;
}

// The yardstick: what a plain C++ loop of RK4 and the sliding-mode law costs over the same plan.
void BM_PlainLoopRk4SlidingMode(benchmark::State& state) {
  const heave::Plan plan = remus_plan();
  const heave::HeaveModel truth{kRemus.inertia * 1.2, kRemus.drag * 0.8, kRemus.net_buoyancy * 1.3};
  const double h = 1e-3, lambda = 2.0, phi = 0.01;
  const auto steps = static_cast<long>(kHorizon / h);
  for (auto _ : state) {
    double z = 0, v = 0, worst = 0;
    for (long k = 0; k < steps; ++k) {
      const heave::Sample r = plan.at(static_cast<double>(k) * h);
      const double e = z - r.depth, ed = v - r.velocity, s = ed + lambda * e;
      const double zr = r.acceleration - lambda * ed;
      const double gain = 0.3 * kRemus.inertia * std::abs(zr) + 0.3 * kRemus.drag * v * v + 2.1 + 2.0 +
                          1.3 * kRemus.inertia * 0.05;
      double u = kRemus.inertia * zr + kRemus.drag * v * std::abs(v) + kRemus.net_buoyancy -
                 gain * std::clamp(s / phi, -1.0, 1.0);
      u = std::clamp(u, -40.0, 40.0);
      const auto acc = [&](double w) { return (u - truth.net_buoyancy - truth.drag * w * std::abs(w)) / truth.inertia; };
      const double k1 = acc(v), v2 = v + 0.5 * h * k1, k2 = acc(v2), v3 = v + 0.5 * h * k2, k3 = acc(v3),
                   v4 = v + h * k3, k4 = acc(v4);
      z += h / 6 * (v + 2 * v2 + 2 * v3 + v4);
      v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      worst = std::max(worst, std::abs(e));
    }
    benchmark::DoNotOptimize(worst);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kHorizon));
}
BENCHMARK(BM_PlainLoopRk4SlidingMode);

void run_simulation(benchmark::State& state, const heave::SimulationConfig& config) {
  const heave::Reference reference(remus_plan());
  for (auto _ : state) {
    heave::SimulationResult r = heave::simulate(reference, config);
    benchmark::DoNotOptimize(r.metrics);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kHorizon));
}

void BM_SlidingModeLean(benchmark::State& state) { run_simulation(state, lean_config()); }
BENCHMARK(BM_SlidingModeLean);

void BM_SlidingModeObserverLagDisturbances(benchmark::State& state) {
  heave::SimulationConfig c = lean_config();
  c.estimator.kind = heave::VelocityEstimator::Kind::Observer;
  c.sensor.noise = 0.002;
  c.actuator.time_constant = 0.05;
  c.actuator.rate_limit = 400;
  c.disturbance.constant = 1.0;
  c.disturbance.sine = {1.0, 0.1, 0.0};
  c.disturbance.random.rms = 0.5;  // 16 sinusoids
  run_simulation(state, c);
}
BENCHMARK(BM_SlidingModeObserverLagDisturbances);

void BM_SlidingModeWithSeries1000(benchmark::State& state) {
  heave::SimulationConfig c = lean_config();
  c.series_points = 1000;
  run_simulation(state, c);
}
BENCHMARK(BM_SlidingModeWithSeries1000);

void BM_PidLean(benchmark::State& state) {
  heave::SimulationConfig c = lean_config();
  c.controller = heave::ControllerKind::Pid;
  c.pid = heave::PidController::Config::tuned(kRemus, 1.0);
  run_simulation(state, c);
}
BENCHMARK(BM_PidLean);

void BM_FeedforwardLean(benchmark::State& state) {
  heave::SimulationConfig c = lean_config();
  c.controller = heave::ControllerKind::Feedforward;
  run_simulation(state, c);
}
BENCHMARK(BM_FeedforwardLean);

// Monte-Carlo runs per second; the argument is the thread count (0: every core).
void BM_MonteCarlo(benchmark::State& state) {
  const heave::Reference reference(remus_plan());
  heave::MonteCarloConfig mc;
  mc.base = lean_config();
  mc.base.controller_rate = 100;  // a typical vehicle controller
  mc.base.estimator.kind = heave::VelocityEstimator::Kind::Observer;
  mc.base.sensor.noise = 0.002;
  mc.base.disturbance.sine = {2.0, 0.1, 0.0};
  mc.runs = 64;
  mc.spread = heave::ParameterSpread::relative(kRemus, 0.3);
  mc.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    heave::MonteCarloResult r = heave::run_monte_carlo(reference, mc);
    benchmark::DoNotOptimize(r.summary);
  }
  state.SetItemsProcessed(state.iterations() * mc.runs);
}
BENCHMARK(BM_MonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
