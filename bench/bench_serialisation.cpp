// What a trajectory's JSON costs: the /plan handler on the load script's body, and the number
// formatting inside it (docs/performance.md, "HTTP service"). Per number, items_per_second.
//   build/bench/heave_bench_serialisation
#include <benchmark/benchmark.h>
#include <fmt/compile.h>
#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "heave/api/handlers.hpp"
#include "heave/api/json_writer.hpp"

namespace {

// Doubles like a trajectory's: depths, speeds, thrusts, times, all with 17 significant digits.
const std::vector<double>& numbers() {
  static const std::vector<double> v = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> d(0.0, 100.0);
    std::vector<double> out(1000);
    for (double& x : out) x = d(rng);
    return out;
  }();
  return v;
}

// POST /api/v1/plan with bench/load/plan_200.json: parse, plan, 200 samples, write.
void BM_HandlePlanLoadBody(benchmark::State& state) {
  std::ifstream in(HEAVE_SOURCE_DIR "/bench/load/plan_200.json");
  std::stringstream body;
  body << in.rdbuf();
  const std::string request = body.str();
  for (auto _ : state) {
    const heave::api::Response r = heave::api::handle_plan(request);
    if (r.status != 200) {
      state.SkipWithError(r.body.c_str());
      return;
    }
    benchmark::DoNotOptimize(r.body.data());
  }
}
BENCHMARK(BM_HandlePlanLoadBody)->Unit(benchmark::kMicrosecond);

// The JsonWriter's numeric column: 1000 doubles as one array.
void BM_JsonWriterColumn(benchmark::State& state) {
  for (auto _ : state) {
    heave::api::JsonWriter w;
    w.numbers(numbers());
    benchmark::DoNotOptimize(w.str().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(numbers().size()));
}
BENCHMARK(BM_JsonWriterColumn);

// The shortest form that reads back exactly, two well-kept implementations of it.
void BM_ToCharsShortest(benchmark::State& state) {
  char buf[32];
  for (auto _ : state) {
    for (const double x : numbers()) benchmark::DoNotOptimize(std::to_chars(buf, buf + sizeof buf, x).ptr);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(numbers().size()));
}
BENCHMARK(BM_ToCharsShortest);

void BM_FmtShortest(benchmark::State& state) {
  char buf[32];
  for (auto _ : state) {
    for (const double x : numbers()) benchmark::DoNotOptimize(fmt::format_to(buf, FMT_COMPILE("{}"), x));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(numbers().size()));
}
BENCHMARK(BM_FmtShortest);

}  // namespace
