// Monte-Carlo batches: W runs through one lane-wise loop (closed_loop.hpp).
#include "monte_carlo_batch.hpp"

#include <array>
#include <vector>

#include "closed_loop.hpp"
#include "guarantee_report.hpp"

namespace heave {
namespace {

SlidingModeController make(const SimulationConfig& c, const SlidingModeController*) {
  return SlidingModeController(c.sliding_mode, c.nominal);
}
PidController make(const SimulationConfig& c, const PidController*) {
  return PidController(c.pid, c.nominal, c.actuator.min, c.actuator.max);
}
FeedforwardController make(const SimulationConfig& c, const FeedforwardController*) {
  return FeedforwardController(c.nominal);
}

struct Batch {
  const Reference& reference;
  const MonteCarloConfig& config;
  const SimulationGrid& grid;
  const ReferenceTable& table;
  std::int64_t first, count;
  const std::function<void(std::int64_t, const SimulationResult&)>& done;
};

template <class Controller, int W>
void fly(const Batch& b) {
  // Lanes past the batch's runs repeat its last run; their results are dropped.
  std::array<SimulationConfig, W> configs;
  std::array<const SimulationConfig*, W> config_of;
  std::vector<Controller> controllers;
  controllers.reserve(W);
  std::array<Controller*, W> controller_of;
  std::array<SimulationResult, W> results;
  std::array<SimulationResult*, W> result_of;
  for (int l = 0; l < W; ++l) {
    const std::int64_t index = b.first + std::min<std::int64_t>(l, b.count - 1);
    configs[l] = run_config(b.config, index);
    configs[l].series_points = b.config.band_points;  // metrics do not depend on it
    config_of[l] = &configs[l];
    controllers.push_back(make(configs[l], static_cast<const Controller*>(nullptr)));
    results[l].grid = b.grid;
    result_of[l] = &results[l];
  }
  for (int l = 0; l < W; ++l) controller_of[l] = &controllers[static_cast<std::size_t>(l)];
  Loop<Controller, W> loop(b.reference, config_of, b.grid, controller_of, result_of, b.table);
  loop.run();
  for (int l = 0; l < b.count; ++l) {
    if constexpr (std::is_same_v<Controller, SlidingModeController>) {
      report_guarantee(b.reference, configs[l], controllers[static_cast<std::size_t>(l)], loop.facts(l), results[l]);
    }
    b.done(b.first + l, results[l]);
  }
}

// The default batch of 8 lanes (one AVX-512 register; 16 measured slower), built for the widest vectors the CPU has, chosen when the program
// loads (GCC's target_clones): AVX-512, AVX2 or the baseline SSE2, with everything it calls inlined
// into it (flatten). The numbers are the same on all three: element-wise IEEE operations without
// contraction. The other widths (for tests) are built for the baseline only.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HEAVE_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), flatten))
#else
#define HEAVE_SIMD_CLONES
#endif

HEAVE_SIMD_CLONES void fly_sliding_mode_8(const Batch& b) { fly<SlidingModeController, 8>(b); }
HEAVE_SIMD_CLONES void fly_pid_8(const Batch& b) { fly<PidController, 8>(b); }
HEAVE_SIMD_CLONES void fly_feedforward_8(const Batch& b) { fly<FeedforwardController, 8>(b); }

template <class Controller>
void fly_lanes(const Batch& b, int lanes, void (*widest)(const Batch&)) {
  switch (lanes) {
    case 1: return fly<Controller, 1>(b);
    case 2: return fly<Controller, 2>(b);
    case 4: return fly<Controller, 4>(b);
    case 16: return fly<Controller, 16>(b);
    default: return widest(b);
  }
}

}  // namespace

void fly_batch(const Reference& reference, const MonteCarloConfig& config, const SimulationGrid& grid,
               const ReferenceTable& table, int lanes, std::int64_t first, std::int64_t count,
               const std::function<void(std::int64_t, const SimulationResult&)>& done) {
  const Batch b{reference, config, grid, table, first, count, done};
  switch (config.base.controller) {
    case ControllerKind::SlidingMode: return fly_lanes<SlidingModeController>(b, lanes, fly_sliding_mode_8);
    case ControllerKind::Pid: return fly_lanes<PidController>(b, lanes, fly_pid_8);
    case ControllerKind::Feedforward: return fly_lanes<FeedforwardController>(b, lanes, fly_feedforward_8);
  }
}

}  // namespace heave
