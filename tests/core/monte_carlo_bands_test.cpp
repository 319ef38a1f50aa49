// Monte-Carlo percentile bands over time: the same numbers on any thread count, at the times of the
// series, bracketing every run's own series, equal to order statistics computed here; and bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "heave/monte_carlo.hpp"
#include "simulation_cases.hpp"

namespace heave {
namespace {

using test::kRemusModel;

// A 2 m dive at 100 Hz with every source of randomness on, 8 s: 800 ticks.
MonteCarloConfig band_config(std::int64_t runs, std::int64_t band_points) {
  MonteCarloConfig mc;
  mc.base = test::section6_config(kRemusModel, 2.0, 0.01);
  mc.base.controller_rate = 100;
  mc.base.plant_step = 2e-3;
  mc.base.horizon = 8.0;
  mc.base.sensor.noise = 0.001;
  mc.base.estimator = {VelocityEstimator::Kind::Observer, 8.0};
  mc.base.disturbance.random.rms = 0.3;
  mc.runs = runs;
  mc.seed = 77;
  mc.spread = ParameterSpread::relative(kRemusModel, 0.3);
  mc.band_points = band_points;
  return mc;
}

const PercentileBand& band(const MonteCarloBands& b, int q) {
  return q == 0 ? b.depth : q == 1 ? b.error : b.thrust_applied;
}

const std::vector<double>& column(const TimeSeries& s, int q) {
  return q == 0 ? s.depth : q == 1 ? s.error : s.thrust_applied;
}

TEST(MonteCarloBands, BitIdenticalOnOneTwoAndThreeThreadsAndAnyLaneWidth) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc = band_config(13, 60);
  mc.threads = 1;
  const MonteCarloResult one = run_monte_carlo(ref, mc);
  ASSERT_TRUE(one.ok()) << message(one.code) << " " << one.field;
  ASSERT_EQ(one.bands.size(), 60u);
  for (const auto& [threads, lanes] : {std::pair{2, 1}, {3, 2}, {1, 4}, {2, 8}}) {
    mc.threads = threads;
    mc.lanes = lanes;
    const MonteCarloResult other = run_monte_carlo(ref, mc);
    ASSERT_TRUE(other.ok());
    EXPECT_EQ(other.threads, std::min(threads, (13 + lanes - 1) / lanes));
    EXPECT_EQ(other.bands.time, one.bands.time);
    for (int q = 0; q < 3; ++q) {
      EXPECT_EQ(band(other.bands, q).p5, band(one.bands, q).p5) << q;
      EXPECT_EQ(band(other.bands, q).p50, band(one.bands, q).p50) << q;
      EXPECT_EQ(band(other.bands, q).p95, band(one.bands, q).p95) << q;
    }
  }
}

// A campaign computed as K shards (contiguous runs floor(i N / K) ..) and merged is the campaign
// computed at once: statistics, bands, counts, the worst run and its report, bit for bit.
TEST(MonteCarloBands, ShardsMergeIntoTheWholeCampaignBitForBit) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc = band_config(13, 9);
  const MonteCarloResult whole = run_monte_carlo(ref, mc);
  ASSERT_TRUE(whole.ok());
  for (const std::int64_t k : {1, 2, 3, 13}) {
    SCOPED_TRACE(std::to_string(k) + " shards");
    std::vector<MonteCarloResult> parts;
    for (std::int64_t i = k - 1; i >= 0; --i) {  // any order
      MonteCarloConfig s = mc;
      s.shard = {i, k};
      parts.push_back(run_monte_carlo(ref, s));
      ASSERT_TRUE(parts.back().ok());
      EXPECT_EQ(parts.back().first_run, i * 13 / k);
      EXPECT_EQ(static_cast<std::int64_t>(parts.back().runs.size()), (i + 1) * 13 / k - i * 13 / k);
    }
    const MonteCarloResult merged = merge_monte_carlo(mc, parts);
    ASSERT_TRUE(merged.ok());
    ASSERT_EQ(merged.runs.size(), whole.runs.size());
    for (std::size_t i = 0; i < whole.runs.size(); ++i) {
      test::expect_same_metrics(merged.runs[i].metrics, whole.runs[i].metrics);
      EXPECT_EQ(merged.runs[i].inputs.index, static_cast<std::int64_t>(i));
    }
    for (std::size_t m = 0; m < kMetricCount; ++m) {
      EXPECT_EQ(merged.summary[m].mean, whole.summary[m].mean);
      EXPECT_EQ(merged.summary[m].p50, whole.summary[m].p50);
      EXPECT_EQ(merged.summary[m].p95, whole.summary[m].p95);
      EXPECT_EQ(merged.summary[m].max, whole.summary[m].max);
    }
    for (int q = 0; q < 3; ++q) {
      EXPECT_EQ(band(merged.bands, q).p5, band(whole.bands, q).p5);
      EXPECT_EQ(band(merged.bands, q).p95, band(whole.bands, q).p95);
    }
    EXPECT_EQ(merged.worst.index, whole.worst.index);
    EXPECT_EQ(merged.worst.sliding_mode.gain_max, whole.worst.sliding_mode.gain_max);
    EXPECT_EQ(merged.arrived, whole.arrived);
    EXPECT_EQ(merged.bound_held, whole.bound_held);
    if (k == 3) {
      parts.pop_back();
      EXPECT_EQ(merge_monte_carlo(mc, parts).code, ReturnCode::RunsOutOfRange);  // a shard missing
      parts.push_back(parts.front());
      EXPECT_EQ(merge_monte_carlo(mc, parts).field, "shard");  // one twice
    }
  }
  mc.shard = {2, 2};
  EXPECT_EQ(run_monte_carlo(ref, mc).field, "shard");
  mc.shard = {0, 14};  // more shards than runs
  EXPECT_EQ(run_monte_carlo(ref, mc).field, "shard");
}

TEST(MonteCarloBands, BracketEveryRunsSeriesAndTheMedianIsTheMiddleRun) {
  // 21 runs: P5, P50 and P95 sit at the whole ranks 1, 10 and 19.
  const Reference ref(test::remus_plan(2.0, 20.0));
  const MonteCarloConfig mc = band_config(21, 41);
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  const std::size_t count = r.bands.size();
  ASSERT_EQ(count, 41u);
  // Every run again through simulate() with the band points as its series.
  std::vector<TimeSeries> series;
  for (std::int64_t i = 0; i < mc.runs; ++i) {
    SimulationConfig c = run_config(mc, i);
    c.series_points = mc.band_points;
    series.push_back(simulate(ref, c).series);
    ASSERT_EQ(series.back().time, r.bands.time) << "run " << i;
  }
  EXPECT_EQ(r.bands.time.front(), 0.0);
  EXPECT_EQ(r.bands.time.back(), mc.base.horizon);
  for (int q = 0; q < 3; ++q) {
    const PercentileBand& b = band(r.bands, q);
    ASSERT_EQ(b.p5.size(), count);
    ASSERT_EQ(b.p50.size(), count);
    ASSERT_EQ(b.p95.size(), count);
    for (std::size_t j = 0; j < count; ++j) {
      std::vector<double> v;
      for (const TimeSeries& s : series) v.push_back(column(s, q)[j]);
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      EXPECT_LE(*lo, b.p5[j]);
      EXPECT_LE(b.p5[j], b.p50[j]);
      EXPECT_LE(b.p50[j], b.p95[j]);
      EXPECT_LE(b.p95[j], *hi);
      std::vector<double> copy = v;
      std::nth_element(copy.begin(), copy.begin() + 10, copy.end());
      EXPECT_EQ(b.p50[j], copy[10]) << "quantity " << q << " time " << j;
      copy = v;
      std::nth_element(copy.begin(), copy.begin() + 1, copy.end());
      EXPECT_EQ(b.p5[j], copy[1]);
      copy = v;
      std::nth_element(copy.begin(), copy.begin() + 19, copy.end());
      EXPECT_EQ(b.p95[j], copy[19]);
    }
  }
  // The runs differ, so the band is not a line.
  double width = 0;
  for (std::size_t j = 0; j < count; ++j) width = std::max(width, r.bands.error.p95[j] - r.bands.error.p5[j]);
  EXPECT_GT(width, 1e-4);
}

TEST(MonteCarloBands, DoNotChangeTheMetricsAndAreAbsentByDefault) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  const MonteCarloResult with = run_monte_carlo(ref, band_config(6, 100));
  MonteCarloConfig plain = band_config(6, 100);
  plain.band_points = MonteCarloConfig{}.band_points;  // the default, whatever band_config sets
  const MonteCarloResult without = run_monte_carlo(ref, plain);
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_EQ(without.bands.size(), 0u);
  EXPECT_TRUE(without.bands.depth.p50.empty());
  for (std::size_t i = 0; i < 6; ++i) test::expect_same_metrics(with.runs[i].metrics, without.runs[i].metrics);
}

TEST(MonteCarloBands, MorePointsThanTicksGiveEveryTickAndTheEnd) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc = band_config(3, 5000);
  mc.base.horizon = 1.0;  // 100 ticks
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.bands.size(), 101u);
  EXPECT_EQ(r.bands.time[1], 0.01);
  EXPECT_EQ(r.bands.time.back(), 1.0);
}

TEST(SeriesSize, IsTheLengthOfTheSeriesSimulateRecords) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = band_config(1, 0).base;
  c.horizon = 0.5;  // 50 ticks
  for (const std::int64_t p : {0, 1, 2, 3, 7, 50, 51, 52, 1000}) {
    c.series_points = p;
    const SimulationResult r = simulate(ref, c);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(static_cast<std::int64_t>(r.series.size()), series_size(r.grid, p)) << p;
  }
}

TEST(MonteCarloBands, AreBoundedInPointsAndInRunsTimesPoints) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  const SimulationLimits& lim = kSimulationLimits;
  for (const auto& [runs, points] : {std::pair<std::int64_t, std::int64_t>{2, -1},
                                     {2, lim.max_band_points + 1},
                                     {lim.max_band_samples / lim.max_band_points + 1, lim.max_band_points}}) {
    MonteCarloConfig mc = band_config(runs, points);
    mc.base.horizon = 0.05;
    const MonteCarloResult r = run_monte_carlo(ref, mc);
    EXPECT_EQ(r.code, ReturnCode::BandsOutOfRange) << runs << " x " << points;
    EXPECT_EQ(r.field, "band_points");
  }
  EXPECT_NE(message(ReturnCode::BandsOutOfRange).find(std::to_string(lim.max_band_samples)), std::string::npos);
}

TEST(MonteCarlo, ADivergingIntegrationIsFoundByTheLoopNotSortedAsNaN) {
  // A stiff vehicle (b/a = 2.5e4 per metre) at a 1 ms plant step: RK4 is unstable and the state
  // overflows. The loop finds it (every lane, with bands on) and the campaign answers its code.
  const HeaveModel stiff{2.0, 5e4, 0.0};
  const Reference ref(TimeOptimalPlanner(stiff, Constraints{{-1e6, 1e6}}).plan({0, 0}, 10).plan);
  MonteCarloConfig mc;
  mc.base.nominal = stiff;
  mc.base.plant = stiff;
  mc.base.actuator = {-1e6, 1e6, 0, 0};
  mc.base.horizon = 2.0;
  mc.base.series_points = 0;
  mc.base.sliding_mode.uncertainty = Uncertainty::relative(stiff, 0.3, 0.0);
  mc.runs = 40;
  mc.band_points = 20;
  mc.spread = {0.3, 0.3, 0.0};
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  EXPECT_EQ(r.code, ReturnCode::SimulationDiverged);
  EXPECT_EQ(r.field, "plant_step");
}

}  // namespace
}  // namespace heave
