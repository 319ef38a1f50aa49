// Planner cost: one plan (rest to rest, moving start, speed-limited, arrive-by), one evaluation,
// 1000 samples, and the worst case over a million random requests. Each benchmark of the first four
// that the issue-17 comparison needs runs twice in the same process: under its own name for today's
// planner, and as "<name>_before" for the planner of commit 22a8129 frozen in bench/reference/v1, so
// that the ratio is measured side by side (docs/performance.md, "The planner"):
//   build/bench/heave_bench_planner --benchmark_min_time=0.2 --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "heave/planner.hpp"
#include "heave/schedule.hpp"
#include "planner.hpp"  // bench/reference/v1: the planner before issue 17

namespace {

const heave::HeaveModel kRemus{65.979, 131.0, 7.0};

// Today's planner and the frozen one, under one interface for the templates below.
struct Current {
  using Planner = heave::TimeOptimalPlanner;
  using Constraints = heave::Constraints;
  using Plan = heave::Plan;
  using PhaseKind = heave::PhaseKind;
  static constexpr const char* kName = "today";
  static void sample(const Plan& plan, std::span<const double> times, std::span<heave::Sample> out) {
    plan.sample(times, out);  // one walk over the phases
  }
};

struct Before {
  using Planner = heave_v1::TimeOptimalPlanner;
  using Constraints = heave_v1::Constraints;
  using Plan = heave_v1::Plan;
  using PhaseKind = heave_v1::PhaseKind;
  static constexpr const char* kName = "before (22a8129)";
  static void sample(const Plan& plan, std::span<const double> times, std::span<heave::Sample> out) {
    for (std::size_t i = 0; i < times.size(); ++i) out[i] = plan.at(times[i]);  // no other way then
  }
};

template <class Impl>
void BM_PlanRestToRest(benchmark::State& state) {
  const typename Impl::Planner planner(kRemus, typename Impl::Constraints{{-30, 30}});
  double target = 10.0;
  for (auto _ : state) {
    auto r = planner.plan({0, 0}, target);
    benchmark::DoNotOptimize(r);
    target = target == 10.0 ? 10.5 : 10.0;  // defeat caching
  }
}
BENCHMARK(BM_PlanRestToRest<Current>)->Name("BM_PlanRestToRest");
BENCHMARK(BM_PlanRestToRest<Before>)->Name("BM_PlanRestToRest_before");

template <class Impl>
void BM_PlanMovingStartOvershoot(benchmark::State& state) {
  const typename Impl::Planner planner(kRemus, typename Impl::Constraints{{-30, 30}});
  for (auto _ : state) {
    auto r = planner.plan({1.9, 1.2}, 2.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanMovingStartOvershoot<Current>)->Name("BM_PlanMovingStartOvershoot");
BENCHMARK(BM_PlanMovingStartOvershoot<Before>)->Name("BM_PlanMovingStartOvershoot_before");

template <class Impl>
void BM_PlanSpeedLimited(benchmark::State& state) {
  const typename Impl::Planner planner(kRemus, typename Impl::Constraints{{-30, 30}, 0.3});
  for (auto _ : state) {
    auto r = planner.plan({0, 0.1}, 100.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanSpeedLimited<Current>)->Name("BM_PlanSpeedLimited");
BENCHMARK(BM_PlanSpeedLimited<Before>)->Name("BM_PlanSpeedLimited_before");

void BM_PlanArriveBy(benchmark::State& state) {
  const heave::TimeOptimalPlanner planner(kRemus, heave::Constraints{{-30, 30}});
  for (auto _ : state) {
    heave::PlanResult r = planner.plan_arrive_by({0, 0}, 20.0, 80.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanArriveBy);

template <class Impl>
void BM_EvaluateOneState(benchmark::State& state) {
  const typename Impl::Plan plan = typename Impl::Planner(kRemus, typename Impl::Constraints{{-30, 30}}).plan({0, 0}, 10.0).plan;
  double t = 0;
  const double dt = plan.duration() / 997;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.at(t));
    t += dt;
    if (t > plan.duration()) t -= plan.duration();
  }
}
BENCHMARK(BM_EvaluateOneState<Current>)->Name("BM_EvaluateOneState");
BENCHMARK(BM_EvaluateOneState<Before>)->Name("BM_EvaluateOneState_before");

template <class Impl>
void BM_Sample1000(benchmark::State& state) {
  const typename Impl::Plan plan = typename Impl::Planner(kRemus, typename Impl::Constraints{{-30, 30}}).plan({0, 0}, 10.0).plan;
  std::vector<double> times(1000);
  for (int i = 0; i < 1000; ++i) times[i] = plan.duration() * i / 999;
  std::vector<heave::Sample> out(1000);
  for (auto _ : state) {
    Impl::sample(plan, times, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Sample1000<Current>)->Name("BM_Sample1000");
BENCHMARK(BM_Sample1000<Before>)->Name("BM_Sample1000_before");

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

// ---- The worst case: a million seeded random requests from the whole valid box ----------------------
//
// 4096 vehicles (std::mt19937_64, seed 17), each drawn until the planner accepts it:
//   inertia a log-uniform in [1, 1e5] kg, drag b log-uniform in [1e-2, 1e5] kg/m, a thrust scale F
//   log-uniform in [1e-2, 1e6] N, net buoyancy N = F * uniform(-1, 1), net forces u2 - N and N - u1
//   each F * log-uniform(1e-5, 1) (clamped so that |u| <= 1e6 N); no speed limit for half of them,
//   else one log-uniform in [1e-3, 50] m/s.
// 1 000 000 requests (same generator, drawn before timing), each on a vehicle drawn uniformly:
//   start depth uniform in [-2e4, 2e4] m; start velocity 0 for 30 %, else +-log-uniform(1e-6, 50) m/s;
//   target: 2 % the start depth (at rest there for half of those), 48 % uniform in [-2e4, 2e4] m,
//   50 % the start +- log-uniform(1e-6, 1e4) m clamped to [-2e4, 2e4].
// Each plan() is timed alone with steady_clock. Reported (ns): median, P99.9 and maximum of all
// calls, the clock's own cost (median of an empty timed pair, included in every figure), and per
// input class (the shape of the answer: its phase kinds, "long" when 2 b |target - start| / a > 50,
// or the refusal) the count and median; worst_class_ratio is the largest class median over the median
// of all, both less the clock's cost, among classes of at least 1000 requests. The class table goes to
// stderr.
struct Request {
  std::uint32_t vehicle;
  heave::State start;
  double target;
};

struct Box {
  std::vector<heave::HeaveModel> models;
  std::vector<heave::Constraints> constraints;
  std::vector<Request> requests;
};

const Box& box() {
  static const Box b = [] {
    Box out;
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto log_uniform = [&](double lo, double hi) { return std::exp(std::log(lo) + unit(rng) * std::log(hi / lo)); };
    while (out.models.size() < 4096) {
      const heave::HeaveModel m{log_uniform(1, 1e5), log_uniform(1e-2, 1e5), 0.0};
      const double f = log_uniform(1e-2, 1e6);
      heave::HeaveModel mm = m;
      mm.net_buoyancy = f * (2 * unit(rng) - 1);
      heave::Constraints c;
      c.thrust.max = std::min(1e6, mm.net_buoyancy + f * log_uniform(1e-5, 1));
      c.thrust.min = std::max(-1e6, mm.net_buoyancy - f * log_uniform(1e-5, 1));
      c.max_speed = unit(rng) < 0.5 ? heave::kInfinity : log_uniform(1e-3, 50);
      if (heave::TimeOptimalPlanner(mm, c).status() != heave::ReturnCode::Ok) continue;
      out.models.push_back(mm);
      out.constraints.push_back(c);
    }
    out.requests.resize(1'000'000);
    for (Request& r : out.requests) {
      r.vehicle = static_cast<std::uint32_t>(rng() % out.models.size());
      r.start.depth = 4e4 * unit(rng) - 2e4;
      r.start.velocity = unit(rng) < 0.3 ? 0.0 : (unit(rng) < 0.5 ? -1 : 1) * log_uniform(1e-6, 50);
      const double kind = unit(rng);
      if (kind < 0.02) {
        r.target = r.start.depth;
        if (kind < 0.01) r.start.velocity = 0;
      } else if (kind < 0.5) {
        r.target = 4e4 * unit(rng) - 2e4;
      } else {
        r.target = std::clamp(r.start.depth + (unit(rng) < 0.5 ? -1 : 1) * log_uniform(1e-6, 1e4), -2e4, 2e4);
      }
    }
    return out;
  }();
  return b;
}

template <class Impl>
std::string shape(const typename Impl::Plan& plan, heave::ReturnCode code) {
  if (code != heave::ReturnCode::Ok) return std::string("refused: ") + std::string(heave::name(code));
  std::string s;
  for (const auto& p : plan.phases()) {
    static constexpr std::array<char, 5> kLetter{'S', 'D', 'A', 'C', 'B'};  // Stop, slowDown, ...
    s += kLetter[static_cast<std::size_t>(p.kind)];
  }
  return s.empty() ? "at target" : s;
}

template <class Impl>
void BM_PlanMillionRandomRequests(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const Box& b = box();
  std::vector<typename Impl::Planner> planners;
  planners.reserve(b.models.size());
  for (std::size_t i = 0; i < b.models.size(); ++i) {
    const heave::Constraints& c = b.constraints[i];
    planners.emplace_back(b.models[i], typename Impl::Constraints{c.thrust, c.max_speed});
  }
  std::vector<std::int64_t> ns(b.requests.size()), clock_ns(10'000);
  std::vector<std::string> classes(b.requests.size());
  for (auto _ : state) {
    for (auto& c : clock_ns) {
      const auto t0 = Clock::now();
      const auto t1 = Clock::now();
      c = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    }
    for (std::size_t i = 0; i < b.requests.size(); ++i) {
      const Request& r = b.requests[i];
      const auto t0 = Clock::now();
      auto out = planners[r.vehicle].plan(r.start, r.target);
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(out);
      ns[i] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
      if (classes[i].empty()) {
        const heave::HeaveModel& m = b.models[r.vehicle];
        const bool far = 2 * m.drag * std::abs(r.target - r.start.depth) / m.inertia > 50;
        classes[i] = shape<Impl>(out.plan, out.code) + (far ? " long" : "");
      }
    }
  }
  const auto quantile = [](std::vector<std::int64_t> v, double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return static_cast<double>(v[k]);
  };
  const double clock = quantile(clock_ns, 0.5), median = quantile(ns, 0.5);
  std::map<std::string, std::vector<std::int64_t>> by_class;
  for (std::size_t i = 0; i < ns.size(); ++i) by_class[classes[i]].push_back(ns[i]);
  double worst = 0;
  std::fprintf(stderr, "%s: median %.0f ns (clock %.0f ns included)\n", Impl::kName, median, clock);
  std::fprintf(stderr, "  %-34s %8s %10s %8s\n", "class", "count", "median_ns", "ratio");
  for (const auto& [name, v] : by_class) {
    const double m = quantile(v, 0.5), ratio = (m - clock) / (median - clock);
    if (v.size() >= 1000) worst = std::max(worst, ratio);
    std::fprintf(stderr, "  %-34s %8zu %10.0f %8.2f\n", name.c_str(), v.size(), m, ratio);
  }
  state.counters["median_ns"] = median;
  state.counters["p999_ns"] = quantile(ns, 0.999);
  state.counters["max_ns"] = static_cast<double>(*std::max_element(ns.begin(), ns.end()));
  state.counters["clock_ns"] = clock;
  state.counters["worst_class_ratio"] = worst;
}
BENCHMARK(BM_PlanMillionRandomRequests<Current>)->Name("BM_PlanMillionRandomRequests")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanMillionRandomRequests<Before>)->Name("BM_PlanMillionRandomRequests_before")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
