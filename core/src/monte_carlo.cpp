// Monte-Carlo runs over the truth; the sampling, seeding and statistics are in heave/monte_carlo.hpp.
#include "heave/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <span>
#include <thread>

#include "heave/limits.hpp"
#include "heave/random.hpp"
#include "monte_carlo_batch.hpp"
#include "reference_table.hpp"

namespace heave {
namespace {

ConfigCheck fail(ReturnCode code, std::string_view field) { return {code, field}; }

HeaveModel truth(const MonteCarloConfig& c, double xa, double xb, double xn) {
  const HeaveModel& m = c.base.nominal;
  const ParameterSpread& s = c.spread;
  return {m.inertia * (1.0 + s.inertia * xa), m.drag * (1.0 + s.drag * xb), m.net_buoyancy + s.net_buoyancy * xn};
}

// A strict weak order with NaN above everything (+infinity included): std::sort needs one, and a NaN
// compared with < is not.
bool nan_last_less(double a, double b) { return a < b || (!std::isnan(a) && std::isnan(b)); }

void sort_values(std::span<double> values) { std::sort(values.begin(), values.end(), nan_last_less); }

// Linear interpolation between order statistics at rank p (n - 1); infinities stay infinite.
double percentile(std::span<const double> sorted, double p) {
  const double rank = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  if (frac == 0 || sorted[lo] == sorted[hi]) return sorted[lo];
  if (std::isinf(sorted[hi])) return sorted[hi];
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}


// The statistics, counts, bands and worst run of out.runs (run first_run + k at k), in index order:
// independent of the thread count, the lane width and the sharding. Returns the worst's position k.
std::size_t summarise(const MonteCarloConfig& config, MonteCarloResult& out) {
  const std::size_t n = out.runs.size();
  std::vector<double> values(n);
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    const auto metric = static_cast<Metric>(m);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      values[i] = value(out.runs[i].metrics, metric);
      sum += values[i];
    }
    sort_values(values);
    out.summary[m] = {metric, values.front(), sum / static_cast<double>(n), percentile(values, 0.5),
                      percentile(values, 0.95), values.back()};
  }
  std::size_t worst = 0;
  out.arrived = out.saturated = out.bound_held = out.guarantee_applies = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const MonteCarloRun& r = out.runs[i];
    out.arrived += r.metrics.arrived ? 1 : 0;
    out.saturated += r.metrics.time_saturated > 0 ? 1 : 0;
    out.bound_held += r.bound_held ? 1 : 0;
    out.guarantee_applies += r.guarantee_applies ? 1 : 0;
    if (value(r.metrics, config.worst_by) > value(out.runs[worst].metrics, config.worst_by)) worst = i;
  }
  const std::size_t band_count = out.bands.time.size();
  std::vector<double> at(n);
  PercentileBand* bands[3] = {&out.bands.depth, &out.bands.error, &out.bands.thrust_applied};
  for (std::size_t q = 0; q < 3; ++q) {
    for (std::vector<double>* p : {&bands[q]->p5, &bands[q]->p50, &bands[q]->p95}) p->resize(band_count);
    for (std::size_t j = 0; j < band_count; ++j) {
      const auto row = out.band_samples.begin() + static_cast<std::ptrdiff_t>((q * band_count + j) * n);
      std::copy(row, row + static_cast<std::ptrdiff_t>(n), at.begin());  // the samples stay unsorted
      sort_values(at);
      bands[q]->p5[j] = percentile(at, 0.05);
      bands[q]->p50[j] = percentile(at, 0.5);
      bands[q]->p95[j] = percentile(at, 0.95);
    }
  }
  out.worst.index = out.runs[worst].inputs.index;
  out.worst.inputs = out.runs[worst].inputs;
  out.worst.config = run_config(config, out.worst.index);
  out.worst.metrics = out.runs[worst].metrics;
  return worst;
}
}  // namespace

std::string_view name(Sampling s) {
  switch (s) {
    case Sampling::Uniform: return "uniform";
    case Sampling::Corners: return "corners";
  }
  return "unknown";
}

ConfigCheck validate(const Reference& reference, const MonteCarloConfig& c) {
  const SimulationLimits& lim = kSimulationLimits;
  if (!(c.runs >= 1 && c.runs <= lim.max_monte_carlo_runs)) return fail(ReturnCode::RunsOutOfRange, "runs");
  if (!(c.threads >= 0 && c.threads <= lim.max_threads)) return fail(ReturnCode::ThreadsOutOfRange, "threads");
  if (!(c.shard.count >= 1 && c.shard.count <= c.runs && c.shard.index >= 0 && c.shard.index < c.shard.count)) {
    return fail(ReturnCode::RunsOutOfRange, "shard");
  }
  if (!(c.lanes == 0 || c.lanes == 1 || c.lanes == 2 || c.lanes == 4 || c.lanes == 8 || c.lanes == 16)) {
    return fail(ReturnCode::ThreadsOutOfRange, "lanes");
  }
  if (!(c.band_points >= 0 && c.band_points <= lim.max_band_points &&
        static_cast<double>(c.band_points) * static_cast<double>(c.runs) <= static_cast<double>(lim.max_band_samples))) {
    return fail(ReturnCode::BandsOutOfRange, "band_points");
  }
  if (c.sampling != Sampling::Uniform && c.sampling != Sampling::Corners) {
    return fail(ReturnCode::SpreadOutOfRange, "sampling");
  }
  if (static_cast<std::size_t>(c.worst_by) >= kMetricCount) return fail(ReturnCode::SpreadOutOfRange, "worst_by");
  const ParameterSpread& s = c.spread;
  if (!std::isfinite(s.inertia)) return fail(ReturnCode::NonFiniteInput, "spread.inertia");
  if (!std::isfinite(s.drag)) return fail(ReturnCode::NonFiniteInput, "spread.drag");
  if (!std::isfinite(s.net_buoyancy)) return fail(ReturnCode::NonFiniteInput, "spread.net_buoyancy");
  if (!(s.inertia >= 0 && s.inertia < 1)) return fail(ReturnCode::SpreadOutOfRange, "spread.inertia");
  if (!(s.drag >= 0 && s.drag < 1)) return fail(ReturnCode::SpreadOutOfRange, "spread.drag");
  if (!(s.net_buoyancy >= 0 && s.net_buoyancy <= kValidRange.force)) {
    return fail(ReturnCode::SpreadOutOfRange, "spread.net_buoyancy");
  }
  // The base as a simulation (its plant is replaced, so check it with the nominal model in its place).
  SimulationConfig base = c.base;
  base.plant = c.base.nominal;
  if (ConfigCheck k = validate(reference, base); !k.ok()) return k;
  // Every drawn truth lies in the box whose corners are these: the ranges are intervals, so the corners
  // suffice.
  for (int corner = 0; corner < 8; ++corner) {
    const HeaveModel m = truth(c, corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 1.0 : -1.0);
    if (m.validate() != ReturnCode::Ok) return fail(ReturnCode::SpreadOutOfRange, "spread");
  }
  const SimulationGrid g = grid(reference, base);
  const auto shard_runs = static_cast<double>(c.shard.end_run(c.runs) - c.shard.first_run(c.runs));
  if (!(static_cast<double>(g.plant_steps) * shard_runs <=
        static_cast<double>(lim.max_monte_carlo_steps))) {
    return fail(ReturnCode::MonteCarloTooExpensive, "runs");
  }
  return {};
}

RunInputs run_inputs(const MonteCarloConfig& c, std::int64_t index) {
  RunInputs in;
  in.index = index;
  // Every seed keeps 53 bits, so that it is exact as a JSON number in every client (JavaScript's
  // numbers are doubles): a replay document must reproduce the run.
  in.seed = derive_seed(c.seed, static_cast<std::uint64_t>(index)) >> 11;
  Random rng(in.seed);
  // Always draw everything in the same order, so switching one kind of variation off leaves the others'
  // values unchanged.
  const double ua = rng.uniform(-1.0, 1.0), ub = rng.uniform(-1.0, 1.0), un = rng.uniform(-1.0, 1.0);
  const double phase = 2.0 * std::numbers::pi * rng.uniform();
  const std::uint64_t disturbance_seed = rng.next() >> 11;
  const std::uint64_t noise_seed = rng.next() >> 11;
  if (c.sampling == Sampling::Corners) {
    const auto corner = static_cast<unsigned>(index % 8);
    in.plant = truth(c, corner & 1u ? 1.0 : -1.0, corner & 2u ? 1.0 : -1.0, corner & 4u ? 1.0 : -1.0);
  } else {
    in.plant = truth(c, ua, ub, un);
  }
  in.sine_phase = c.vary_disturbance ? phase : c.base.disturbance.sine.phase;
  in.disturbance_seed = c.vary_disturbance ? disturbance_seed : c.base.disturbance.random.seed;
  in.noise_seed = c.vary_noise ? noise_seed : c.base.sensor.seed;
  return in;
}

SimulationConfig run_config(const MonteCarloConfig& c, std::int64_t index) {
  const RunInputs in = run_inputs(c, index);
  SimulationConfig s = c.base;
  s.plant = in.plant;
  s.disturbance.sine.phase = in.sine_phase;
  s.disturbance.random.seed = in.disturbance_seed;
  s.sensor.seed = in.noise_seed;
  return s;
}

MonteCarloResult run_monte_carlo(const Reference& reference, const MonteCarloConfig& config) {
  MonteCarloResult out;
  if (const ConfigCheck k = validate(reference, config); !k.ok()) {
    out.code = k.code;
    out.field = k.field;
    return out;
  }
  out.shard = config.shard;
  out.total_runs = config.runs;
  out.first_run = config.shard.first_run(config.runs);
  const auto first = static_cast<std::size_t>(out.first_run);
  const auto n = static_cast<std::size_t>(config.shard.end_run(config.runs)) - first;
  out.runs.resize(n);
  std::vector<SlidingModeReport> reports(n);
  std::vector<ReturnCode> codes(n, ReturnCode::Ok);
  const SimulationGrid g = grid(reference, config.base);
  const auto band_count = static_cast<std::size_t>(series_size(g, config.band_points));
  out.band_samples.resize(3 * band_count * n);
  out.bands.time.resize(band_count);
  // The reference on the plant-step grid, shared by every run (closed_loop.hpp), when it fits.
  const ReferenceTable table = config.base.sync_to_reference || g.plant_steps > kReferenceTableSteps
                                   ? ReferenceTable()
                                   : ReferenceTable(reference, config.base, g);
  const int lanes = config.lanes > 0 ? config.lanes : kDefaultLanes;
  const auto batch = static_cast<std::size_t>(lanes);
  // Run first + k's results, from its lane's.
  const auto store = [&](std::size_t k, const SimulationResult& r) {
    if (r.ok() && r.series.size() == band_count) {
      const std::vector<double>* columns[3] = {&r.series.depth, &r.series.error, &r.series.thrust_applied};
      for (std::size_t q = 0; q < 3; ++q) {
        for (std::size_t j = 0; j < band_count; ++j) out.band_samples[(q * band_count + j) * n + k] = (*columns[q])[j];
      }
      if (k == 0) std::copy(r.series.time.begin(), r.series.time.end(), out.bands.time.begin());
    } else if (r.ok()) {
      codes[k] = ReturnCode::BandsOutOfRange;  // not reached: series_size() is the series' length
    }
    MonteCarloRun& run = out.runs[k];
    run.inputs = run_inputs(config, static_cast<std::int64_t>(first + k));
    run.metrics = r.metrics;
    run.bound_held = r.sliding_mode.valid && r.sliding_mode.bound_held;
    run.guarantee_applies = r.sliding_mode.valid && r.sliding_mode.guarantee_applies;
    reports[k] = r.sliding_mode;
    if (codes[k] == ReturnCode::Ok) codes[k] = r.code;
  };
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next.fetch_add(batch); k < n; k = next.fetch_add(batch)) {
      fly_batch(reference, config, g, table, lanes, static_cast<std::int64_t>(first + k),
                static_cast<std::int64_t>(std::min(batch, n - k)),
                [&](std::int64_t index, const SimulationResult& r) { store(static_cast<std::size_t>(index) - first, r); });
    }
  };
  unsigned wanted = config.threads > 0 ? static_cast<unsigned>(config.threads) : std::thread::hardware_concurrency();
  const std::size_t batches = (n + batch - 1) / batch;
  wanted = std::clamp<unsigned>(wanted, 1u, static_cast<unsigned>(std::min<std::size_t>(batches, 1u << 16)));
  std::vector<std::thread> workers;
  workers.reserve(wanted - 1);
  for (unsigned t = 1; t < wanted; ++t) {
    try {
      workers.emplace_back(work);
    } catch (...) {
      break;  // the system refused a thread: fewer workers, same results
    }
  }
  work();
  for (std::thread& w : workers) w.join();
  out.threads = static_cast<int>(workers.size() + 1);

  for (std::size_t k = 0; k < n; ++k) {
    if (codes[k] != ReturnCode::Ok) {
      out.code = codes[k];
      out.field = codes[k] == ReturnCode::BandsOutOfRange ? "band_points"
                  : codes[k] == ReturnCode::SimulationDiverged ? "plant_step"
                                                                : "spread";
      return out;
    }
  }
  const std::size_t worst = summarise(config, out);
  out.worst.sliding_mode = reports[worst];
  return out;
}

MonteCarloResult merge_monte_carlo(const MonteCarloConfig& config, std::span<const MonteCarloResult> parts) {
  MonteCarloResult out;
  const auto refuse = [&] {
    out = {};
    out.code = ReturnCode::RunsOutOfRange;
    out.field = "shard";
    return out;
  };
  const auto count = static_cast<std::int64_t>(parts.size());
  std::vector<const MonteCarloResult*> order(parts.size(), nullptr);
  for (const MonteCarloResult& p : parts) {
    if (!p.ok()) {
      out.code = p.code;
      out.field = p.field;
      return out;
    }
    const MonteCarloShard& s = p.shard;
    if (s.count != count || s.index < 0 || s.index >= count || p.total_runs != config.runs ||
        p.first_run != s.first_run(config.runs) ||
        static_cast<std::int64_t>(p.runs.size()) != s.end_run(config.runs) - p.first_run ||
        order[static_cast<std::size_t>(s.index)] != nullptr || p.bands.time != parts.front().bands.time ||
        p.band_samples.size() != 3 * p.bands.size() * p.runs.size()) {
      return refuse();
    }
    order[static_cast<std::size_t>(s.index)] = &p;
  }
  if (parts.empty()) return refuse();
  const auto n = static_cast<std::size_t>(config.runs);
  const std::size_t band_count = parts.front().bands.size();
  out.total_runs = config.runs;
  out.bands.time = parts.front().bands.time;
  out.band_samples.resize(3 * band_count * n);
  for (const MonteCarloResult* p : order) {
    const std::size_t m = p->runs.size(), first = static_cast<std::size_t>(p->first_run);
    out.runs.insert(out.runs.end(), p->runs.begin(), p->runs.end());
    for (std::size_t row = 0; row < 3 * band_count; ++row) {
      std::copy_n(p->band_samples.begin() + static_cast<std::ptrdiff_t>(row * m), m,
                  out.band_samples.begin() + static_cast<std::ptrdiff_t>(row * n + first));
    }
    out.threads += p->threads;
  }
  const std::size_t worst = summarise(config, out);
  // The first run of the largest value lies in the first part that holds that value: its own worst.
  for (const MonteCarloResult* p : order) {
    if (p->worst.index == out.worst.index) out.worst.sliding_mode = p->worst.sliding_mode;
  }
  (void)worst;
  return out;
}

}  // namespace heave
