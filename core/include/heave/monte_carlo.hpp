#pragma once
// Monte-Carlo over the unknowns of a simulation: N runs of one reference on vehicles whose true
// parameters are drawn around the nominal model, with per-run disturbance phases and sensor noise.
//
// Sampling. Run i draws from its own stream seeded with derive_seed(seed, i) >> 11 (splitmix64,
// random.hpp; every seed is kept to 53 bits, exact as a JSON number in any client), in
// this order: the parameter errors xi_a, xi_b, xi_N in [-1, 1] (Uniform: uniform; Corners: the signs of
// corner i mod 8, bit 0 for a, bit 1 for b, bit 2 for N, and nothing drawn), then the sine's phase
// (uniform on [0, 2 pi)), the random disturbance's seed and the sensor noise seed. The truth is
//     a = a_h (1 + spread.inertia xi_a),  b = b_h (1 + spread.drag xi_b),  N = N_h + spread.net_buoyancy xi_N.
// A run is therefore a function of (config, i) alone: the same seed gives the same numbers whatever the
// thread count and the order the threads take the runs in, and run_config(config, i) replays run i
// exactly through simulate().
//
// Threads. std::thread workers take run indices from an atomic counter and write each run's result to
// its own slot; the statistics are computed afterwards in index order, so they are bit-identical for
// every thread count.
//
// Statistics. For every Metric: min, mean, P50, P95 and max over the runs, the percentiles by linear
// interpolation between order statistics (rank p (n - 1), as numpy's default); a run that never arrived
// has arrival time +infinity and counts as the slowest. (A NaN, which only a diverging integration can
// produce, sorts above +infinity instead of breaking the sort.)
//
// Bands. With band_points P > 0 every run also records the true depth, the tracking error z - z_d and
// the applied thrust at the times its time series would have for series_points = P (the controller
// ticks floor(j N / (P - 1)) and the end: the same times in every run, since the grid does not depend on
// the truth), and the result gets their P5, P50 and P95 over the runs at each of those times, with the
// interpolation of the summary. The recording is the series' own (one integer compare per tick); the
// memory is 3 doubles per run and band time, bounded by max_band_samples.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "heave/metrics.hpp"
#include "heave/simulation.hpp"

namespace heave {

struct ParameterSpread {
  double inertia = 0;       // relative: a in a_h (1 +- inertia), below 1
  double drag = 0;          // relative: b in b_h (1 +- drag), below 1
  double net_buoyancy = 0;  // absolute: N in N_h +- net_buoyancy [N]

  // The same fraction on all three (N relative to |N_h|).
  static ParameterSpread relative(const HeaveModel& nominal, double fraction) {
    return {fraction, fraction, fraction * std::abs(nominal.net_buoyancy)};
  }
};

enum class Sampling : unsigned char { Uniform, Corners };

// Shard `index` of `count` (0 <= index < count <= runs) computes the contiguous runs
// floor(index N / count) .. floor((index + 1) N / count) - 1 of a campaign of N runs; merge_monte_carlo()
// combines the count partial results into the whole campaign's, bit for bit.
struct MonteCarloShard {
  std::int64_t index = 0;
  std::int64_t count = 1;
  std::int64_t first_run(std::int64_t runs) const { return index * runs / count; }
  std::int64_t end_run(std::int64_t runs) const { return (index + 1) * runs / count; }
};
std::string_view name(Sampling s);  // "uniform", "corners"

struct MonteCarloConfig {
  SimulationConfig base;     // every run starts from it; `plant` is replaced by the drawn truth and the
                             // time series is not kept (series_points is used by the worst run's replay)
  std::int64_t runs = 100;   // 1..max_monte_carlo_runs
  std::uint64_t seed = 1;
  Sampling sampling = Sampling::Uniform;
  ParameterSpread spread;    // around base.nominal
  bool vary_disturbance = true;  // a new sine phase and random-disturbance seed per run
  bool vary_noise = true;        // a new sensor noise seed per run
  Metric worst_by = Metric::MaxError;  // which run is reported as the worst (largest value; first on ties)
  int threads = 0;           // 0: std::thread::hardware_concurrency()
  int lanes = 0;             // runs flown in lock-step by one thread: 1, 2, 4, 8 or 16; 0: 8 (no number depends on it)
  std::int64_t band_points = 0;  // times of the percentile bands (see above); 0: no bands
  MonteCarloShard shard;         // the share of the runs to compute (default: all)
};

// Everything that differs between run i and the base configuration.
struct RunInputs {
  std::int64_t index = 0;
  std::uint64_t seed = 0;            // derive_seed(config.seed, index) >> 11
  HeaveModel plant;                  // the drawn truth
  double sine_phase = 0;             // [rad]
  std::uint64_t disturbance_seed = 0;
  std::uint64_t noise_seed = 0;
};

struct MonteCarloRun {
  RunInputs inputs;
  Metrics metrics;
  bool bound_held = false;         // sliding mode only
  bool guarantee_applies = false;  // sliding mode only
};

struct MetricSummary {
  Metric metric = Metric::MaxError;
  double min = 0, mean = 0, p50 = 0, p95 = 0, max = 0;
};

// P5, P50 and P95 over the runs of one quantity at each band time.
struct PercentileBand {
  std::vector<double> p5, p50, p95;
};

struct MonteCarloBands {
  std::vector<double> time;       // [s] the band times, ascending, from 0 to the horizon
  PercentileBand depth;           // true z [m]
  PercentileBand error;           // z - z_d [m]
  PercentileBand thrust_applied;  // the thruster's force [N]
  std::size_t size() const { return time.size(); }
};

// field: as in ConfigCheck, with "runs", "seed", "spread.inertia", ... for the own fields.
struct MonteCarloResult : Status {
  std::vector<MonteCarloRun> runs;                     // in index order
  std::array<MetricSummary, kMetricCount> summary{};   // in Metric order
  std::int64_t arrived = 0;            // runs that arrived within the tolerance
  std::int64_t saturated = 0;          // runs whose command was clipped at least once
  std::int64_t bound_held = 0;         // sliding mode: runs with max |e| <= the guaranteed bound
  std::int64_t guarantee_applies = 0;  // sliding mode: runs for which the guarantee's conditions held
  struct Worst {
    std::int64_t index = 0;
    RunInputs inputs;
    SimulationConfig config;   // replay: simulate(reference, config) reproduces metrics exactly
    Metrics metrics;
    SlidingModeReport sliding_mode;
  } worst;
  MonteCarloBands bands;  // empty unless config.band_points > 0
  int threads = 0;  // used
  // The shard computed: runs[k] is run first_run + k of the campaign's total_runs, and every statistic
  // above is over these runs. band_samples keeps each run's band values (run k, quantity q = depth,
  // error, thrust, band time j at (q * bands.size() + j) * runs.size() + k), which merging needs.
  MonteCarloShard shard;
  std::int64_t first_run = 0, total_runs = 0;
  std::vector<double> band_samples;
};

ConfigCheck validate(const Reference& reference, const MonteCarloConfig& config);

RunInputs run_inputs(const MonteCarloConfig& config, std::int64_t index);
// The exact configuration of run `index`.
SimulationConfig run_config(const MonteCarloConfig& config, std::int64_t index);

MonteCarloResult run_monte_carlo(const Reference& reference, const MonteCarloConfig& config);

// The whole campaign from the partial results of its config.shard.count shards (any order, each once,
// each from run_monte_carlo with that shard): what run_monte_carlo() gives without a shard, bit for bit
// (the statistics and bands are recomputed from every run's values; threads is the parts' sum).
// RunsOutOfRange with field "shard" when the parts are not the shards of one campaign.
MonteCarloResult merge_monte_carlo(const MonteCarloConfig& config, std::span<const MonteCarloResult> parts);

}  // namespace heave
