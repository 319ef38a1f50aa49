// The envelope (heave/envelope.hpp, envelope_statistics.hpp) against independent computations: plan
// extremes against an RK4 replay of the plant, the unavoidable overshoot against every weaker braking
// thrust, the Wilson interval against its defining inequality solved by bisection, and the Monte-Carlo
// breach count against replays of every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "families.hpp"
#include "heave/envelope.hpp"
#include "heave/envelope_statistics.hpp"
#include "heave/monte_carlo.hpp"
#include "heave/schedule.hpp"
#include "plant.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};

TEST(Envelope, PlanExtremesMatchAnRk4ReplayOfThePlant) {
  test::Family f(1501);
  int checked = 0;
  for (int i = 0; i < 400 && checked < 60; ++i) {
    test::Case c = f.any();
    if (std::abs(c.target - c.start.depth) > 20) continue;  // keep the replay short
    const PlanResult r = TimeOptimalPlanner(c.model, c.constraints).plan(c.start, c.target);
    ASSERT_TRUE(r.ok());
    double lo = c.start.depth, hi = c.start.depth;
    test::replay(r.plan, test::replay_step(r.plan), [&](double, const State& x) {
      lo = std::min(lo, x.depth);
      hi = std::max(hi, x.depth);
    });
    const DepthExtremes e = depth_extremes(r.plan);
    const double scale = 1e-6 * (std::abs(hi - lo) + 1e-9) + 1e-9;
    EXPECT_NEAR(e.shallowest, lo, scale) << i;
    EXPECT_NEAR(e.deepest, hi, scale) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}

TEST(Envelope, TheOvershootOfAMovingStartIsTheLeastAnyBrakingThrustReaches) {
  // Descending at 0.8 m/s towards 1 m from 0 m: braking at u1 = -30 N still passes the target.
  const Constraints c{{-30, 30}};
  const PlanResult r = TimeOptimalPlanner(kRemus, c).plan({0, 0.8}, 0.2);
  ASSERT_TRUE(r.ok());
  const double deepest = depth_extremes(r.plan).deepest;
  EXPECT_GT(deepest, 0.2);
  // Constant braking thrusts from u1 up to just below N, integrated until rest: u1 stops shortest.
  for (const double u : {-30.0, -20.0, -5.0, 0.0, 5.0}) {
    State x{0, 0.8};
    double lo = 0;
    while (x.velocity > 0) {
      x = test::rk4_step(kRemus, x, u, 1e-4);
      lo = std::max(lo, x.depth);
    }
    if (u == -30.0) {
      EXPECT_NEAR(lo, deepest, 1e-6);
    } else {
      EXPECT_GT(lo, deepest + 1e-4) << u;
    }
  }
  // An envelope just below that depth refuses it; one just beyond it admits it.
  EXPECT_TRUE(breach(Envelope{0, deepest - 1e-3}, depth_extremes(r.plan)).has_value());
  EXPECT_FALSE(breach(Envelope{-1, deepest + 1e-9}, depth_extremes(r.plan)).has_value());
}

TEST(Envelope, DeepestAllowedIsTheTighterOfRatingAndSeabedLessAltitude) {
  Envelope e{0.5, 100, 80, 5};
  EXPECT_EQ(e.deepest(), 75.0);
  EXPECT_TRUE(e.seabed_binds());
  e.seabed_depth = 200;
  EXPECT_EQ(e.deepest(), 100.0);
  EXPECT_FALSE(e.seabed_binds());
  EXPECT_EQ(e.validate(), ReturnCode::Ok);
  EXPECT_EQ((Envelope{10, 5}).validate(), ReturnCode::EnvelopeInvalid);
  EXPECT_EQ((Envelope{0, 100, 10, 10}).validate(), ReturnCode::EnvelopeInvalid);
  EXPECT_EQ((Envelope{0, 100, 50, -1}).validate(), ReturnCode::EnvelopeInvalid);
  EXPECT_EQ((Envelope{std::nan(""), 100}).validate(), ReturnCode::NonFiniteInput);
}

TEST(Envelope, ScheduleBreachNamesTheFirstLegThatLeaves) {
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const Leg legs[] = {{10, 1}, {40, 0}, {120, 0}, {5, 0}};
  const ScheduleResult r = plan_schedule(planner, {0, 0}, legs);
  ASSERT_TRUE(r.ok());
  const auto b = first_breach(Envelope{-1, 100}, r.schedule);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->leg, 2u);
  EXPECT_TRUE(b->breach.deep);
  EXPECT_EQ(b->breach.depth, 120.0);
  EXPECT_EQ(b->breach.limit, 100.0);
  const auto s = first_breach(Envelope{2, 200}, r.schedule);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->leg, 0u);  // starts at 0 m, above the 2 m surface band
  EXPECT_FALSE(s->breach.deep);
}

// The Wilson interval is {p : |k/n - p| <= z sqrt(p (1 - p) / n)}; its ends by bisection.
double wilson_end(std::int64_t k, std::int64_t n, bool upper) {
  const double phat = static_cast<double>(k) / static_cast<double>(n);
  const auto inside = [&](double p) {
    return std::abs(phat - p) <= kWilsonZ95 * std::sqrt(p * (1 - p) / static_cast<double>(n));
  };
  double in = phat, out = upper ? 1.0 : 0.0;
  if (inside(out)) return out;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (in + out);
    (inside(mid) ? in : out) = mid;
  }
  return in;
}

TEST(EnvelopeStatistics, WilsonIntervalSolvesItsDefiningInequality) {
  const std::pair<std::int64_t, std::int64_t> cases[] = {{0, 10}, {5, 10},   {10, 10},   {1, 1000},
                                                         {3, 37}, {0, 3838}, {999, 1000}};
  for (const auto& [k, n] : cases) {
    const BinomialInterval w = wilson_interval(k, n);
    EXPECT_NEAR(w.lower, wilson_end(k, n, false), 1e-12) << k << "/" << n;
    EXPECT_NEAR(w.upper, wilson_end(k, n, true), 1e-12) << k << "/" << n;
    EXPECT_DOUBLE_EQ(w.estimate, static_cast<double>(k) / static_cast<double>(n));
  }
  // Published values: 0 of 10 gives [0, 0.2775], 5 of 10 [0.2366, 0.7634].
  EXPECT_NEAR(wilson_interval(0, 10).upper, 0.2775, 1e-4);
  EXPECT_NEAR(wilson_interval(5, 10).lower, 0.2366, 1e-4);
}

TEST(EnvelopeStatistics, RiskAnswerIsYesNoOrNotEnoughRuns) {
  EXPECT_EQ(below(wilson_interval(0, 100), 1e-3), RiskAnswer::NotEnoughRuns);
  EXPECT_EQ(below(wilson_interval(0, 5000), 1e-3), RiskAnswer::Yes);
  EXPECT_EQ(below(wilson_interval(30, 1000), 1e-3), RiskAnswer::No);
  const std::int64_t n = runs_for_yes_without_breach(1e-3);
  EXPECT_EQ(n, 3838);
  EXPECT_LT(wilson_end(0, n, true), 1e-3);
  EXPECT_GE(wilson_end(0, n - 1, true), 1e-3);
}

TEST(EnvelopeStatistics, PercentilesInterpolateOrderStatistics) {
  const double v[] = {5, 1, 4, 2, 3};
  const DepthPercentiles p = percentiles(v);
  EXPECT_EQ(p.min, 1.0);
  EXPECT_EQ(p.max, 5.0);
  EXPECT_EQ(p.p50, 3.0);
  EXPECT_DOUBLE_EQ(p.p5, 1.2);   // rank 0.2
  EXPECT_DOUBLE_EQ(p.p95, 4.8);  // rank 3.8
}

TEST(EnvelopeStatistics, MonteCarloBreachCountMatchesReplaysOfEveryRun) {
  const PlanResult plan = TimeOptimalPlanner(kRemus, Constraints{{-20, 20}}).plan({0, 0}, 3.0);
  ASSERT_TRUE(plan.ok());
  const Reference ref(plan.plan);
  MonteCarloConfig mc;
  mc.base.plant = kRemus;
  mc.base.nominal = kRemus;
  mc.base.actuator = {-40, 40, 0, 0};
  mc.base.controller = ControllerKind::Pid;  // a PID overshoots; the sliding mode would hardly breach
  mc.base.pid = PidController::Config::tuned(kRemus, 1.0);
  mc.base.series_points = 0;
  mc.runs = 60;
  mc.seed = 7;
  mc.spread = ParameterSpread::relative(kRemus, 0.3);
  mc.threads = 2;
  const MonteCarloResult r = run_monte_carlo(ref, mc);
  ASSERT_TRUE(r.ok());
  // A limit between the runs' deepest depths, so that some breach and some do not.
  std::vector<double> deepest;
  for (const MonteCarloRun& run : r.runs) deepest.push_back(run.metrics.deepest_depth);
  std::sort(deepest.begin(), deepest.end());
  const Envelope env{-1.0, 0.5 * (deepest[20] + deepest[21])};
  const EnvelopeStatistics s = envelope_statistics(env, r.runs, 0.01);
  std::int64_t replayed = 0;
  for (std::int64_t i = 0; i < mc.runs; ++i) {
    SimulationConfig c = run_config(mc, i);
    c.series_points = 20000;
    const SimulationResult one = simulate(ref, c);
    ASSERT_TRUE(one.ok());
    // Independently of the metrics: the deepest recorded sample of the run's series.
    const double hi = *std::max_element(one.series.depth.begin(), one.series.depth.end());
    EXPECT_GE(one.metrics.deepest_depth, hi);
    EXPECT_NEAR(one.metrics.deepest_depth, hi, 1e-3);
    if (one.metrics.deepest_depth > env.deepest()) ++replayed;
  }
  EXPECT_EQ(s.breached, replayed);
  EXPECT_EQ(s.breached, 39);  // the limit lies between the 21st and 22nd deepest of 60
  EXPECT_EQ(s.runs, 60);
  EXPECT_EQ(s.below_max, RiskAnswer::No);
  EXPECT_EQ(s.deepest.max, deepest.back());
}

}  // namespace
}  // namespace heave
