// Monte-Carlo: reproducible from its seed whatever the thread count, each run replayable exactly, the
// sampling inside the stated box, the statistics equal to order statistics computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "heave/monte_carlo.hpp"
#include "heave/random.hpp"
#include "heave/schedule.hpp"
#include "simulation_cases.hpp"

namespace heave {
namespace {

using test::kRemusModel;

// Small and quick: a 2 m dive at 100 Hz with every source of randomness on.
MonteCarloConfig small_config(std::int64_t runs) {
  MonteCarloConfig mc;
  mc.base = test::section6_config(kRemusModel, 2.0, 0.01);
  mc.base.controller_rate = 100;
  mc.base.plant_step = 2e-3;
  mc.base.horizon = 10.0;
  mc.base.sensor.noise = 0.001;
  mc.base.estimator = {VelocityEstimator::Kind::Observer, 8.0};
  mc.base.disturbance.random.rms = 0.3;
  mc.base.series_points = 200;
  mc.runs = runs;
  mc.seed = 2024;
  mc.spread = ParameterSpread::relative(kRemusModel, 0.3);
  return mc;
}

void expect_same(const MonteCarloResult& a, const MonteCarloResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    test::expect_same_metrics(a.runs[i].metrics, b.runs[i].metrics);
    EXPECT_EQ(a.runs[i].inputs.plant.inertia, b.runs[i].inputs.plant.inertia);
    EXPECT_EQ(a.runs[i].inputs.noise_seed, b.runs[i].inputs.noise_seed);
  }
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    EXPECT_EQ(a.summary[m].min, b.summary[m].min);
    EXPECT_EQ(a.summary[m].mean, b.summary[m].mean);
    EXPECT_EQ(a.summary[m].p50, b.summary[m].p50);
    EXPECT_EQ(a.summary[m].p95, b.summary[m].p95);
    EXPECT_EQ(a.summary[m].max, b.summary[m].max);
  }
  EXPECT_EQ(a.worst.index, b.worst.index);
  EXPECT_EQ(a.arrived, b.arrived);
}

TEST(MonteCarlo, TheSameSeedGivesTheSameNumbersOnAnyThreadCountAndLaneWidth) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc = small_config(24);
  mc.threads = 1;
  mc.lanes = 1;
  const MonteCarloResult one = run_monte_carlo(ref, mc);
  ASSERT_TRUE(one.ok()) << message(one.code) << " " << one.field;
  EXPECT_EQ(one.threads, 1);
  for (const int lanes : {1, 2, 4, 8, 16}) {
    for (const int threads : {1, 2, 4}) {
      mc.lanes = lanes;
      mc.threads = threads;
      const MonteCarloResult other = run_monte_carlo(ref, mc);
      ASSERT_TRUE(other.ok());
      // A thread takes a batch of `lanes` runs at a time: no more threads than batches.
      EXPECT_EQ(other.threads, std::min(threads, (24 + lanes - 1) / lanes)) << lanes << " lanes";
      SCOPED_TRACE(std::to_string(lanes) + " lanes, " + std::to_string(threads) + " threads");
      expect_same(one, other);
    }
  }
  mc.lanes = 0;
  mc.threads = 1;
  // Another seed, other numbers.
  mc.seed = 2025;
  const MonteCarloResult other = run_monte_carlo(ref, mc);
  EXPECT_NE(other.summary[static_cast<std::size_t>(Metric::MaxError)].max,
            one.summary[static_cast<std::size_t>(Metric::MaxError)].max);
}

TEST(MonteCarlo, TheWorstRunAndAnyOtherReplayExactlyFromTheirInputs) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  const MonteCarloConfig mc = small_config(16);
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  const SimulationResult replay = simulate(ref, r.worst.config);
  ASSERT_TRUE(replay.ok());
  test::expect_same_metrics(replay.metrics, r.worst.metrics);
  EXPECT_EQ(replay.series.size(), 200u);  // the replay keeps the base's series
  EXPECT_EQ(r.worst.config.plant.inertia, r.worst.inputs.plant.inertia);
  EXPECT_EQ(r.worst.config.disturbance.random.seed, r.worst.inputs.disturbance_seed);
  EXPECT_EQ(r.worst.config.sensor.seed, r.worst.inputs.noise_seed);
  // The worst by max error is the largest max error.
  for (const MonteCarloRun& run : r.runs) EXPECT_LE(run.metrics.max_error, r.worst.metrics.max_error);
  for (std::int64_t i : {0, 5, 15}) {
    test::expect_same_metrics(simulate(ref, run_config(mc, i)).metrics, r.runs[static_cast<std::size_t>(i)].metrics);
  }
}

// The lanes of a batch (closed_loop.hpp) fly every run exactly as simulate() does, whatever else the
// configuration holds: a lagged and rate-limited thruster, a buoyancy ramp, sampling every other tick,
// ticks synchronised with the plan's switches (split holds), a PID, open-loop feedforward, a schedule.
TEST(MonteCarlo, EveryRunOfABatchIsItsOwnSimulationBitForBit) {
  struct Case {
    const char* name;
    std::function<void(MonteCarloConfig&)> change;
    bool schedule = false;
  };
  const std::vector<Case> cases = {
      {"default", [](MonteCarloConfig&) {}},
      {"lagged_rate_limited_thruster_and_ramp",
       [](MonteCarloConfig& mc) {
         mc.base.actuator.time_constant = 0.05;
         mc.base.actuator.rate_limit = 300;
         mc.base.disturbance.buoyancy_loss = 1.5;
         mc.base.disturbance.ramp_start = 1;
         mc.base.disturbance.ramp_end = 4;
       }},
      {"sensor_every_other_tick",
       [](MonteCarloConfig& mc) {
         mc.base.sensor.rate = 50;
         mc.base.estimator.kind = VelocityEstimator::Kind::DifferenceFilter;
       }},
      {"synchronised_ticks", [](MonteCarloConfig& mc) { mc.base.sync_to_reference = true; }},
      {"constant_force_fast_path",
       [](MonteCarloConfig& mc) {
         mc.base.disturbance = {};
         mc.base.disturbance.constant = 0.7;
       }},
      {"pid", [](MonteCarloConfig& mc) { mc.base.controller = ControllerKind::Pid; }},
      {"feedforward", [](MonteCarloConfig& mc) { mc.base.controller = ControllerKind::Feedforward; }},
      {"schedule", [](MonteCarloConfig&) {}, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    MonteCarloConfig mc = small_config(11);  // one full batch of 8 and one of 3
    mc.band_points = 7;
    c.change(mc);
    mc.base.pid = PidController::Config::tuned(kRemusModel, 1.0);
    const Leg legs[] = {{1.5, 1.0}, {0.5, 0.0}};
    const Reference ref = c.schedule ? Reference(plan_schedule(TimeOptimalPlanner(kRemusModel, Constraints{{-20, 20}}),
                                                               {0, 0}, legs).schedule)
                                     : Reference(test::remus_plan(2.0, 20.0));
    const MonteCarloResult r = run_monte_carlo(ref, mc);
    ASSERT_TRUE(r.ok()) << message(r.code) << " " << r.field;
    for (std::int64_t i = 0; i < mc.runs; ++i) {
      SimulationConfig one = run_config(mc, i);
      one.series_points = mc.band_points;
      const SimulationResult s = simulate(ref, one);
      ASSERT_TRUE(s.ok());
      test::expect_same_metrics(s.metrics, r.runs[static_cast<std::size_t>(i)].metrics);
      EXPECT_EQ(s.sliding_mode.guarantee_applies, r.runs[static_cast<std::size_t>(i)].guarantee_applies);
      EXPECT_EQ(s.sliding_mode.bound_held, r.runs[static_cast<std::size_t>(i)].bound_held);
    }
  }
}

TEST(MonteCarlo, SamplingStaysInTheBoxAndCornersAreTheCorners) {
  MonteCarloConfig mc = small_config(200);
  std::set<std::uint64_t> seeds;
  for (std::int64_t i = 0; i < mc.runs; ++i) {
    const RunInputs in = run_inputs(mc, i);
    EXPECT_EQ(in.seed, derive_seed(mc.seed, static_cast<std::uint64_t>(i)) >> 11);
    seeds.insert(in.seed);
    EXPECT_LE(std::abs(in.plant.inertia / kRemusModel.inertia - 1), 0.3 + 1e-15);
    EXPECT_LE(std::abs(in.plant.drag / kRemusModel.drag - 1), 0.3 + 1e-15);
    EXPECT_LE(std::abs(in.plant.net_buoyancy - kRemusModel.net_buoyancy), 2.1 + 1e-15);
    EXPECT_GE(in.sine_phase, 0.0);
    EXPECT_LT(in.sine_phase, 2 * 3.141592653589794);
  }
  EXPECT_EQ(seeds.size(), 200u);
  mc.sampling = Sampling::Corners;
  for (int i = 0; i < 16; ++i) {
    const HeaveModel m = run_inputs(mc, i).plant;
    const HeaveModel c = test::corner(kRemusModel, i % 8, 0.3);
    EXPECT_NEAR(m.inertia, c.inertia, 1e-12);
    EXPECT_NEAR(m.drag, c.drag, 1e-12);
    EXPECT_NEAR(m.net_buoyancy, c.net_buoyancy, 1e-12);
  }
  // Switching the noise variation off keeps the parameter draws.
  MonteCarloConfig fixed = small_config(4);
  fixed.vary_noise = false;
  EXPECT_EQ(run_inputs(fixed, 3).plant.drag, run_inputs(small_config(4), 3).plant.drag);
  EXPECT_EQ(run_inputs(fixed, 3).noise_seed, fixed.base.sensor.seed);
}

TEST(MonteCarlo, EverySeedFitsInTheFiftyThreeBitsOfAJsonNumber) {
  const MonteCarloConfig c = small_config(50);
  for (std::int64_t i = 0; i < 50; ++i) {
    const RunInputs in = run_inputs(c, i);
    for (const std::uint64_t s : {in.seed, in.disturbance_seed, in.noise_seed}) EXPECT_LT(s, std::uint64_t{1} << 53);
  }
}

TEST(MonteCarlo, PercentilesAreTheOrderStatistics) {
  // 21 runs: P50 is the 11th smallest and P95 the 20th (ranks 10 and 19 are whole numbers).
  const Reference ref(test::remus_plan(2.0, 20.0));
  const MonteCarloResult r = run_monte_carlo(ref, small_config(21));
  ASSERT_TRUE(r.ok());
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    std::vector<double> v;
    double sum = 0;
    for (const MonteCarloRun& run : r.runs) {
      v.push_back(value(run.metrics, static_cast<Metric>(m)));
      sum += v.back();
    }
    std::vector<double> copy = v;
    std::nth_element(copy.begin(), copy.begin() + 10, copy.end());
    EXPECT_EQ(r.summary[m].p50, copy[10]) << name(static_cast<Metric>(m));
    copy = v;
    std::nth_element(copy.begin(), copy.begin() + 19, copy.end());
    EXPECT_EQ(r.summary[m].p95, copy[19]) << name(static_cast<Metric>(m));
    EXPECT_EQ(r.summary[m].max, *std::max_element(v.begin(), v.end()));
    EXPECT_EQ(r.summary[m].min, *std::min_element(v.begin(), v.end()));
    if (std::isfinite(sum)) {
      EXPECT_NEAR(r.summary[m].mean, sum / 21.0, 1e-12 * std::abs(sum));
    } else {
      EXPECT_EQ(r.summary[m].mean, sum);  // a run that never arrived: +infinity
    }
    EXPECT_EQ(r.summary[m].metric, static_cast<Metric>(m));
  }
}

TEST(MonteCarlo, CornersOfTheSectionSixBoxAllKeepTheGuarantee) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc;
  mc.base = test::section6_config(kRemusModel, 2.0, 0.01);
  mc.runs = 8;
  mc.sampling = Sampling::Corners;
  mc.spread = ParameterSpread::relative(kRemusModel, 0.3);
  mc.vary_disturbance = false;
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.bound_held, 8);
  EXPECT_EQ(r.guarantee_applies, 8);
  EXPECT_EQ(r.saturated, 0);
  EXPECT_LE(r.summary[static_cast<std::size_t>(Metric::MaxError)].max, 0.005);
  EXPECT_TRUE(r.worst.sliding_mode.valid);
  EXPECT_TRUE(r.worst.sliding_mode.guarantee_applies);
}

TEST(MonteCarlo, NeverArrivingIsTheSlowest) {
  // Open loop on a spread of buoyancies: most runs drift out of the band and never arrive.
  const Reference ref(test::remus_plan(2.0, 20.0));
  MonteCarloConfig mc = small_config(20);
  mc.base.controller = ControllerKind::Feedforward;
  mc.worst_by = Metric::ArrivalTime;
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.arrived, 20);
  EXPECT_EQ(r.summary[static_cast<std::size_t>(Metric::ArrivalTime)].max, kInfinity);
  EXPECT_FALSE(r.worst.metrics.arrived);
}

TEST(MonteCarlo, RequestsAreBounded) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  struct Case {
    void (*mutate)(MonteCarloConfig&);
    ReturnCode code;
    const char* field;
  };
  const Case cases[] = {
      {[](MonteCarloConfig& c) { c.runs = 0; }, ReturnCode::RunsOutOfRange, "runs"},
      {[](MonteCarloConfig& c) { c.runs = 10001; }, ReturnCode::RunsOutOfRange, "runs"},
      {[](MonteCarloConfig& c) { c.threads = 65; }, ReturnCode::ThreadsOutOfRange, "threads"},
      {[](MonteCarloConfig& c) { c.spread.inertia = 1.0; }, ReturnCode::SpreadOutOfRange, "spread.inertia"},
      {[](MonteCarloConfig& c) { c.spread.net_buoyancy = -1.0; }, ReturnCode::SpreadOutOfRange, "spread.net_buoyancy"},
      {[](MonteCarloConfig& c) { c.spread.drag = NAN; }, ReturnCode::NonFiniteInput, "spread.drag"},
      // The drawn drag would leave the model's valid range at its lower corner.
      {[](MonteCarloConfig& c) { c.base.nominal.drag = 0.011; c.spread.drag = 0.5; }, ReturnCode::SpreadOutOfRange, "spread"},
      // 10000 runs of 5e3 steps: 5e7, fine; of 2e5 steps: 2e9, refused.
      {[](MonteCarloConfig& c) { c.runs = 10000; c.base.horizon = 400; }, ReturnCode::MonteCarloTooExpensive, "runs"},
      {[](MonteCarloConfig& c) { c.base.controller_rate = -1; }, ReturnCode::ControllerRateOutOfRange, "controller_rate"},
  };
  for (const Case& k : cases) {
    MonteCarloConfig mc = small_config(4);
    k.mutate(mc);
    const MonteCarloResult r = run_monte_carlo(ref, mc);
    EXPECT_EQ(r.code, k.code) << k.field << ": " << name(r.code);
    EXPECT_EQ(r.field, k.field);
    EXPECT_TRUE(r.runs.empty());
  }
}

TEST(Random, SplitmixIsTheReferenceSequence) {
  // The first outputs of splitmix64 seeded with 0 (Vigna's reference implementation, prng.di.unimi.it).
  Random r(0);
  EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.next(), 0x06C45D188009454Full);
  double sum = 0, sum2 = 0;
  Random g(99);
  for (int i = 0; i < 100000; ++i) {
    const double x = g.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / 1e5, 0.0, 0.02);
  EXPECT_NEAR(sum2 / 1e5, 1.0, 0.02);
}

}  // namespace
}  // namespace heave
