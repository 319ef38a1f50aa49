// How the cost of a request grows with its size, end to end through the api handlers (parse,
// validate, compute, write the JSON a client receives): samples of a plan, horizon of a simulation,
// runs of a Monte-Carlo. The figures and the plot in docs/performance.md come from
//   build/bench/heave_bench_cost_scaling --benchmark_format=json > cost.json
//   node tools/plot/cost_scaling.mjs cost.json docs/cost-scaling.svg
#include <benchmark/benchmark.h>

#include <string>

#include "heave/api/handlers.hpp"

namespace {

const std::string kMission = R"("vehicle": {"preset": "remus-like"}, "thrust": {"actuator_min_n": -40, "actuator_max_n": 40, "margin_n": 20})";

void run(benchmark::State& state, heave::api::Response (*handler)(std::string_view), const std::string& body) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const heave::api::Response r = handler(body);
    if (r.status != 200) {
      state.SkipWithError(r.body.c_str());
      return;
    }
    bytes = r.body.size();
    benchmark::DoNotOptimize(r.body.data());
  }
  state.counters["response_bytes"] = static_cast<double>(bytes);
}

// POST /api/v1/plan: a 10 m dive with `samples` samples.
void BM_PlanSamples(benchmark::State& state) {
  run(state, heave::api::handle_plan,
      "{" + kMission + R"(, "target_depth_m": 10, "samples": )" + std::to_string(state.range(0)) + "}");
}
BENCHMARK(BM_PlanSamples)->Arg(0)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMicrosecond);

// POST /api/v1/simulate: sliding mode on a 30 % heavier vehicle with a wave, observer, 1 ms plant step,
// 100 Hz controller, 1000 series points, over a horizon of `range` seconds.
void BM_SimulateHorizon(benchmark::State& state) {
  run(state, heave::api::handle_simulate,
      "{" + kMission + R"(, "target_depth_m": 10, "truth": {"inertia_kg": 85.8},
        "disturbance": {"sine": {"amplitude_n": 2, "frequency_hz": 0.1}},
        "simulation": {"horizon_s": )" + std::to_string(state.range(0)) + "}}");
}
BENCHMARK(BM_SimulateHorizon)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond);

// POST /api/v1/montecarlo: the same run (40 s horizon) `range` times over +-30 % truths, on every core.
void BM_MonteCarloRuns(benchmark::State& state) {
  run(state, heave::api::handle_montecarlo,
      "{" + kMission + R"(, "target_depth_m": 10, "disturbance": {"sine": {"amplitude_n": 2, "frequency_hz": 0.1}},
        "simulation": {"horizon_s": 40}, "monte_carlo": {"runs": )" + std::to_string(state.range(0)) + "}}");
}
BENCHMARK(BM_MonteCarloRuns)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
