// Planner cost: one plan (rest to rest, moving start, speed-limited, arrive-by), one evaluation,
// 1000 samples. Run: build/bench/heave_bench_planner --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <vector>

#include "heave/planner.hpp"
#include "heave/schedule.hpp"

namespace {

const heave::HeaveModel kRemus{65.979, 131.0, 7.0};

void BM_PlanRestToRest(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}});
  double target = 10.0;
  for (auto _ : state) {
    heave::PlanResult r = planner.plan({0, 0}, target);
    benchmark::DoNotOptimize(r);
    target = target == 10.0 ? 10.5 : 10.0;  // defeat caching
  }
}
BENCHMARK(BM_PlanRestToRest);

void BM_PlanMovingStartOvershoot(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}});
  for (auto _ : state) {
    heave::PlanResult r = planner.plan({1.9, 1.2}, 2.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanMovingStartOvershoot);

void BM_PlanSpeedLimited(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}, 0.3});
  for (auto _ : state) {
    heave::PlanResult r = planner.plan({0, 0.1}, 100.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanSpeedLimited);

void BM_PlanArriveBy(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}});
  for (auto _ : state) {
    heave::PlanResult r = planner.plan_arrive_by({0, 0}, 20.0, 80.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanArriveBy);

void BM_EvaluateOneState(benchmark::State& state) {
  const heave::Plan plan = heave::TimeOptimalPlanner(kRemus, heave::Constraints{{-30, 30}}).plan({0, 0}, 10.0).plan;
  double t = 0;
  const double dt = plan.duration() / 997;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.at(t));
    t += dt;
    if (t > plan.duration()) t -= plan.duration();
  }
}
BENCHMARK(BM_EvaluateOneState);

void BM_Sample1000(benchmark::State& state) {
  const heave::Plan plan = heave::TimeOptimalPlanner(kRemus, heave::Constraints{{-30, 30}}).plan({0, 0}, 10.0).plan;
  std::vector<heave::Sample> out(1000);
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) out[i] = plan.at(plan.duration() * i / 999);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Sample1000);

void BM_Schedule10Legs(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}, 0.35});
  std::vector<heave::Leg> legs;
  for (int i = 0; i < 10; ++i) legs.push_back({(i % 2 ? 5.0 : 50.0) + i, 10.0});
  for (auto _ : state) {
    heave::ScheduleResult r = heave::plan_schedule(planner, {0, 0}, legs);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Schedule10Legs);

}  // namespace
