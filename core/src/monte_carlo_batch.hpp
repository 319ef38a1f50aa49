#pragma once
// A batch of a Monte-Carlo's runs flown in lock-step by one loop (closed_loop.hpp, W lanes).
#include <cstdint>
#include <functional>

#include "heave/monte_carlo.hpp"

namespace heave {

struct ReferenceTable;

// The widest batch, and the longest grid whose reference a campaign tabulates (24 bytes a step).
inline constexpr int kDefaultLanes = 8;
inline constexpr std::int64_t kReferenceTableSteps = 1'000'000;

// Runs first .. first + count - 1 (count <= lanes) of `config`, on `lanes` lanes (1, 2, 4, 8 or 16), each
// result handed to `done` with its run index: exactly what simulate(reference, run_config(config, i))
// with series_points = band_points gives. `table` is empty or the reference on `grid`.
void fly_batch(const Reference& reference, const MonteCarloConfig& config, const SimulationGrid& grid,
               const ReferenceTable& table, int lanes, std::int64_t first, std::int64_t count,
               const std::function<void(std::int64_t, const SimulationResult&)>& done);

}  // namespace heave
