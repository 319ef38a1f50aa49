// The online planner's cost per update() (docs/performance.md, "Online planner"):
//   - Follow: the target never changes (one closed-form evaluation per call);
//   - Replan: the target changes at every call (a full closed-form plan per call);
//   - MillionRandomUpdates: 1'000'000 calls, each timed on its own with steady_clock, of a REMUS-like
//     vehicle under -30..30 N whose target jumps at a random 50 % of the calls (uniform in 0..2000 m,
//     speed limit on or off per jump) and whose measured state is the last set-point plus seeded noise;
//     reports the median, P99, P99.99 and maximum in ns (the clock's own cost, the median of an
//     empty timed call, is reported as clock_ns and not subtracted).
//   build/bench/heave_bench_online_planner --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <vector>

#include "heave/online_planner.hpp"
#include "heave/presets.hpp"

namespace {

using heave::OnlinePlanner;

heave::Constraints constraints(double max_speed) {
  heave::Constraints c;
  c.thrust = {-30.0, 30.0};
  c.max_speed = max_speed;
  return c;
}

void BM_OnlineFollow(benchmark::State& state) {
  OnlinePlanner planner(heave::find_preset("remus-like")->model(), constraints(0.35));
  heave::State x{0, 0};
  for (auto _ : state) {
    const OnlinePlanner::Output out = planner.update(x, 500.0);
    x = {out.setpoint.depth, out.setpoint.velocity};
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_OnlineFollow);

void BM_OnlineReplan(benchmark::State& state) {
  OnlinePlanner planner(heave::find_preset("remus-like")->model(), constraints(0.35));
  heave::State x{0, 0};
  double target = 500.0;
  for (auto _ : state) {
    target = target == 500.0 ? 480.0 : 500.0;
    const OnlinePlanner::Output out = planner.update(x, target);
    x = {out.setpoint.depth, out.setpoint.velocity};
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_OnlineReplan);

void BM_OnlineMillionRandomUpdates(benchmark::State& state) {
  constexpr std::size_t kUpdates = 1'000'000;
  std::vector<std::int64_t> ns(kUpdates), clock_ns(10'000);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Inputs drawn before timing, so the timed calls are update() alone.
  std::vector<double> targets(kUpdates), noise(kUpdates);
  std::vector<unsigned char> limit(kUpdates);
  double target = 100.0;
  for (std::size_t i = 0; i < kUpdates; ++i) {
    if (unit(rng) < 0.5) target = 2000.0 * unit(rng);
    targets[i] = target;
    noise[i] = 1e-3 * (unit(rng) - 0.5);
    limit[i] = unit(rng) < 0.5 ? 1 : 0;
  }
  std::int64_t replans = 0;
  for (auto _ : state) {
    using Clock = std::chrono::steady_clock;
    for (auto& c : clock_ns) {
      const auto t0 = Clock::now();
      const auto t1 = Clock::now();
      c = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    }
    OnlinePlanner planner(heave::find_preset("remus-like")->model(), constraints(0.35));
    heave::State x{0, 0};
    replans = 0;
    for (std::size_t i = 0; i < kUpdates; ++i) {
      if (i > 0 && targets[i] != targets[i - 1] && (i % 7 == 0)) {
        planner.set_constraints(constraints(limit[i] ? 0.35 : heave::kInfinity));
      }
      const auto t0 = Clock::now();
      const OnlinePlanner::Output out = planner.update(x, targets[i]);
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(out);
      ns[i] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
      replans += out.replanned ? 1 : 0;
      x = {out.setpoint.depth + noise[i], out.setpoint.velocity};
    }
  }
  const auto quantile = [](std::vector<std::int64_t> v, double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return static_cast<double>(v[k]);
  };
  state.counters["median_ns"] = quantile(ns, 0.5);
  state.counters["p99_ns"] = quantile(ns, 0.99);
  state.counters["p9999_ns"] = quantile(ns, 0.9999);
  state.counters["max_ns"] = static_cast<double>(*std::max_element(ns.begin(), ns.end()));
  state.counters["clock_ns"] = quantile(clock_ns, 0.5);
  state.counters["replans"] = static_cast<double>(replans);
  state.counters["updates"] = static_cast<double>(kUpdates);
}
BENCHMARK(BM_OnlineMillionRandomUpdates)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
