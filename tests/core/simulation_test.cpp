// The simulator against independent computations: closed-form references and analytic thruster
// responses, an RK4 written in the test, the plan's own energy, and convergence in the plant step.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <set>
#include <string>

#include "heave/limits.hpp"
#include "heave/monte_carlo.hpp"
#include "heave/simulation.hpp"
#include "disturbance_lanes.hpp"
#include "plant.hpp"
#include "simulation_cases.hpp"

namespace heave {
namespace {

using test::kRemusModel;

// Exact model, no disturbance, ideal thruster, the true state: only the integration can err.
SimulationConfig perfect(ControllerKind kind) {
  SimulationConfig c;
  c.plant = kRemusModel;
  c.nominal = kRemusModel;
  c.actuator = {-40, 40, 0, 0};
  c.controller_rate = 100;
  c.sync_to_reference = true;
  c.estimator.kind = VelocityEstimator::Kind::TrueVelocity;
  c.controller = kind;
  c.pid = PidController::Config::tuned(kRemusModel, 1.0);
  c.pid.trajectory_feedforward = true;
  c.sliding_mode.uncertainty = Uncertainty::relative(kRemusModel, 0.3, 2.0);
  c.series_points = 0;
  return c;
}

Schedule remus_schedule() {
  const Leg legs[] = {{5.0, 2.0}, {-1.0, 0.0}, {8.0, 3.0}};
  return plan_schedule(TimeOptimalPlanner(kRemusModel, Constraints{{-20, 20}, 0.25}), {0, 0}, legs).schedule;
}

TEST(Conservation, ExactModelAndSensingReproduceThePlanAndTheSchedule) {
  const Plan plan = test::remus_plan(10.0, 20.0);
  const Schedule schedule = remus_schedule();
  for (const Reference& ref : {Reference(plan), Reference(schedule)}) {
    for (ControllerKind kind : {ControllerKind::SlidingMode, ControllerKind::Feedforward, ControllerKind::Pid}) {
      for (double rate : {100.0, 1000.0}) {
        SimulationConfig c = perfect(kind);
        c.controller_rate = rate;
        c.series_points = 2;
        const SimulationResult r = simulate(ref, c);
        ASSERT_TRUE(r.ok()) << message(r.code);
        EXPECT_LE(r.metrics.max_error, 1e-9) << name(ref.kind()) << " " << name(kind) << " " << rate;
        EXPECT_LE(r.metrics.overshoot, 1e-9);
        EXPECT_NEAR(r.series.depth.back(), ref.target_depth(), 1e-9);
        EXPECT_NEAR(r.series.velocity.back(), 0.0, 1e-9);
        EXPECT_EQ(r.metrics.time_saturated, 0.0);
      }
    }
  }
}

// The filtered step's acceleration jumps from 0 to D w^2 at t = 0; the reference gives the value just
// after it (as a plan gives its first phase's), so the first command carries the push. Checked against
// the plant integrated in the test (RK4 at 1 ms under the held commands, each computed from the test's
// own closed form of z_d = z0 + D (1 - (1 + w t) e^{-w t})): the loop's depth at every tick agrees, and
// without the push (the first command N alone) the vehicle would lag by millimetres.
TEST(FilteredStep, FirstCommandCarriesTheInitialPushAndTheRunMatchesAnIntegration) {
  const FilteredStepReference f = fastest_filtered_step(kRemusModel, {-20, 20}, 0.0, 2.0, 0.01).reference;
  const double d = f.target_depth - f.start_depth, w = f.natural_frequency;
  const Reference ref(f);
  EXPECT_DOUBLE_EQ(ref.at(0.0).acceleration, d * w * w);
  EXPECT_EQ(ref.at(-1e-9).acceleration, 0.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.sync_to_reference = false;
  c.settle_time = 0.0;
  c.horizon = 8.0;
  const SimulationGrid g = grid(ref, c);
  c.series_points = static_cast<int>(g.controller_ticks) + 1;  // every tick and the end
  const SimulationResult r = simulate(ref, c);
  ASSERT_TRUE(r.ok()) << message(r.code);
  const HeaveModel& m = kRemusModel;
  const auto command = [&](double t) {  // a z_d'' + b z_d'|z_d'| + N, right-hand values
    const double x = w * t, e = std::exp(-x);
    const double v = d * w * x * e, a = d * w * w * (1.0 - x) * e;
    return m.inertia * a + m.drag * v * std::abs(v) + m.net_buoyancy;
  };
  EXPECT_NEAR(r.series.thrust_command.front(), m.inertia * d * w * w + m.net_buoyancy, 1e-9);
  EXPECT_GT(m.inertia * d * w * w, 5.0);  // the push is several newtons
  const double period = 1.0 / c.controller_rate;
  State x{0, 0}, lagging{0, 0};
  double worst = 0, lag = 0;
  for (std::size_t k = 0; k + 1 < r.series.time.size(); ++k) {
    const double t = r.series.time[k];
    ASSERT_NEAR(t, static_cast<double>(k) * period, 1e-12);
    EXPECT_NEAR(r.series.depth[k], x.depth, 1e-9) << "tick " << k;
    worst = std::max(worst, std::abs(r.series.depth[k] - x.depth));
    lag = std::max(lag, std::abs(lagging.depth - x.depth));
    const double dt = std::min(period, r.series.time[k + 1] - t);
    x = test::integrate(m, x, command(t), dt, c.plant_step);
    lagging = test::integrate(m, lagging, k == 0 ? m.net_buoyancy : command(t), dt, c.plant_step);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(lag, 1e-3);  // the push matters: a loop without it misses by more than a millimetre
}

TEST(Conservation, WithoutSynchronisationASwitchBetweenTicksIsLate) {
  // The plan switches at 32.538 s; a 100 Hz feedforward switches at 32.54 s, 1.8 ms late: the velocity
  // is then off by about (u2 - u1)/a * 1.8 ms = 1.1 mm/s, and the open loop never recovers it.
  const Plan plan = test::remus_plan(10.0, 20.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.sync_to_reference = false;
  const SimulationResult late = simulate(Reference(plan), c);
  ASSERT_TRUE(late.ok());
  EXPECT_GT(late.metrics.max_error, 1e-3);
  // The sliding-mode controller corrects it: more than ten times smaller.
  c.controller = ControllerKind::SlidingMode;
  EXPECT_LT(simulate(Reference(plan), c).metrics.max_error, 0.1 * late.metrics.max_error);
}

TEST(Conservation, OpenLoopOnAWrongModelMatchesAnIndependentReplayOfThePlannedThrust) {
  // The feedforward applies the planned thrust exactly (synchronised); the truth is the +30 % corner.
  // An independent RK4 of the truth under the plan's phase thrusts must land where the simulator does.
  const Plan plan = test::remus_plan(2.0, 20.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.plant = test::corner(kRemusModel, 7, 0.3);
  c.horizon = 12.0;
  c.plant_step = 1e-3;
  c.series_points = 2;
  const SimulationResult r = simulate(Reference(plan), c);
  ASSERT_TRUE(r.ok());
  State x{0, 0};
  for (const Phase& p : plan.phases()) x = test::integrate(c.plant, x, p.thrust, p.end_time - p.start_time, 1e-4);
  x = test::integrate(c.plant, x, kRemusModel.net_buoyancy, c.horizon - plan.duration(), 1e-4);
  EXPECT_NEAR(r.series.depth.back(), x.depth, 1e-9);
  EXPECT_NEAR(r.series.velocity.back(), x.velocity, 1e-10);
  EXPECT_GT(std::abs(x.depth - 2.0), 0.1);  // and it is far from the target: open loop does not work
}

// A run with every continuous-time part on: observer, noise, lag and rate limit, all disturbances.
SimulationConfig busy(double plant_step) {
  SimulationConfig c = test::section6_config(test::corner(kRemusModel, 5, 0.3), 2.0, 0.01);
  c.controller_rate = 100;
  c.plant_step = plant_step;
  c.estimator = {VelocityEstimator::Kind::Observer, 8.0};
  c.sensor.noise = 1e-3;
  c.actuator.time_constant = 0.05;
  c.actuator.rate_limit = 400;
  c.disturbance.constant = 0.5;
  c.disturbance.buoyancy_loss = -1.0;
  c.disturbance.ramp_start = 2.0;
  c.disturbance.ramp_end = 6.0;
  c.disturbance.random.rms = 0.3;
  c.series_points = 2;
  return c;
}

TEST(Convergence, HalvingThePlantStepChangesTheMetricsByLessThanTheStatedTolerance) {
  // With the controller at a fixed 100 Hz, the plant step only changes the integration (fourth order)
  // and the metrics' sampling: tolerances 1e-7 relative on integrals, 1e-6 m on the errors, one step on
  // the arrival time.
  const Reference ref(test::remus_plan(2.0, 20.0));
  const SimulationResult b = simulate(ref, busy(1e-3));
  const SimulationResult c = simulate(ref, busy(5e-4));
  ASSERT_TRUE(b.ok() && c.ok());
  const Metrics& m1 = b.metrics;
  const Metrics& m2 = c.metrics;
  EXPECT_NEAR(m1.max_error, m2.max_error, 1e-6);
  EXPECT_NEAR(m1.rms_error, m2.rms_error, 1e-6);
  EXPECT_NEAR(m1.overshoot, m2.overshoot, 1e-6);
  EXPECT_NEAR(m1.steady_state_error, m2.steady_state_error, 1e-6);
  EXPECT_NEAR(m1.arrival_time, m2.arrival_time, 1e-3 + 1e-9);
  EXPECT_NEAR(m1.thrust_impulse, m2.thrust_impulse, 1e-7 * m2.thrust_impulse);
  EXPECT_NEAR(m1.thrust_squared, m2.thrust_squared, 1e-7 * m2.thrust_squared);
  EXPECT_NEAR(m1.time_saturated, m2.time_saturated, 1e-12);
  EXPECT_NEAR(m1.chattering, m2.chattering, 1e-6 * m2.chattering);
}

TEST(Convergence, TheOpenLoopStateConvergesAtTheOrderOfRk4) {
  // Without feedback nothing hides the integration error: with the thruster's lag and rate limit and
  // every disturbance on, the final state's differences between h, h/2 and h/4 shrink at least 8-fold
  // (measured: 3.5e-8, 4.8e-10, 1.0e-11 for h = 10, 5, 2.5, 1.25 ms: faster than h^4 before the
  // asymptotic regime).
  const Reference ref(test::remus_plan(2.0, 20.0));
  const auto final_depth = [&](double h) {
    SimulationConfig c = busy(h);
    c.controller = ControllerKind::Feedforward;
    c.horizon = 8.0;
    const SimulationResult r = simulate(ref, c);
    EXPECT_TRUE(r.ok());
    return r.series.depth.back();
  };
  const double z1 = final_depth(1e-2), z2 = final_depth(5e-3), z3 = final_depth(2.5e-3);
  const double d1 = std::abs(z1 - z2), d2 = std::abs(z2 - z3);
  EXPECT_LT(d1, 1e-7);
  EXPECT_GT(d1 / d2, 8.0) << d1 << " " << d2;
}

// Hover: a step reference that does not move, the feedforward holding N; the thruster starts at 0.
SimulationConfig hover(const ThrusterModel::Config& actuator) {
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.actuator = actuator;
  c.hold_first_command = false;
  c.initial_thrust = 0;
  c.horizon = 3.0;
  c.controller_rate = 1000;
  c.series_points = 3001;  // every tick
  return c;
}

TEST(Thruster, LagRateLimitAndSaturationFollowTheirClosedForms) {
  const Reference still(StepReference{1.0, 1.0});
  const double n = kRemusModel.net_buoyancy;
  struct Case {
    ThrusterModel::Config actuator;
    double (*expected)(double);
  };
  const Case cases[] = {
      {{-40, 40, 0.2, 0}, [](double t) { return 7.0 * (1 - std::exp(-t / 0.2)); }},
      {{-40, 40, 0, 10}, [](double t) { return std::min(10.0 * t, 7.0); }},
      // Ramp at 10 N/s while the gap exceeds R tau = 2 N (until t = 0.5 s), then the exponential.
      {{-40, 40, 0.2, 10}, [](double t) { return t < 0.5 ? 10.0 * t : 7.0 - 2.0 * std::exp(-(t - 0.5) / 0.2); }},
      {{-40, 5, 0, 0}, [](double) { return 5.0; }},
  };
  for (const Case& k : cases) {
    const SimulationResult r = simulate(still, hover(k.actuator));
    ASSERT_TRUE(r.ok()) << message(r.code) << " " << r.field;
    ASSERT_EQ(r.series.size(), 3001u);
    for (std::size_t i = 1; i < r.series.size(); ++i) {
      EXPECT_NEAR(r.series.thrust_applied[i], k.expected(r.series.time[i]), 1e-11) << "t=" << r.series.time[i];
      EXPECT_EQ(r.series.thrust_command[i], n);
    }
  }
  // Energy of the lagged thrust: integral of 7 (1 - e^{-t/tau}) is 7 (H - tau (1 - e^{-H/tau})).
  const SimulationResult lag = simulate(still, hover({-40, 40, 0.2, 0}));
  EXPECT_NEAR(lag.metrics.thrust_impulse, 7.0 * (3.0 - 0.2 * (1 - std::exp(-3.0 / 0.2))), 1e-10);
  // The saturated actuator: commanded 7 N, clipped at 5 N for the whole run.
  const SimulationResult sat = simulate(still, hover({-40, 5, 0, 0}));
  EXPECT_NEAR(sat.metrics.time_saturated, 3.0, 1e-12);
  EXPECT_NEAR(sat.metrics.thrust_squared, 25.0 * 3.0, 1e-10);
}

TEST(Disturbance, PhasorsFollowTheDirectEvaluationAndStayWithinTheBound) {
  DisturbanceModel::Config cfg;
  cfg.constant = 1.5;
  cfg.buoyancy_loss = -0.5;
  cfg.ramp_start = 1.0;
  cfg.ramp_end = 3.0;
  cfg.sine = {2.0, 0.2, 0.3};
  cfg.random = {1.0, 0.05, 0.5, 16, 42};
  DisturbanceModel d(cfg);
  EXPECT_NEAR(d.bound(), 1.5 + 2.0 + 16 * std::sqrt(2.0 / 16), 1e-12);
  const double half = 5e-4;
  d.anchor(0.0, half);
  double worst = 0;
  for (int i = 1; i <= 2 * DisturbanceModel::kReanchorTicks * 10; ++i) {
    const double t = i * half;
    worst = std::max(worst, std::abs(d.advance(t) - d.at(t)));
  }
  EXPECT_LT(worst, 1e-12 * d.bound());
  // The ramp: 0 before 1 s, linear to -0.5 N at 3 s, then constant (the oscillation removed by
  // evaluating a copy without it).
  DisturbanceModel::Config ramp_only;
  ramp_only.buoyancy_loss = -0.5;
  ramp_only.ramp_start = 1.0;
  ramp_only.ramp_end = 3.0;
  const DisturbanceModel r(ramp_only);
  EXPECT_EQ(r.at(0.5), 0.0);
  EXPECT_NEAR(r.at(2.0), -0.25, 1e-15);
  EXPECT_EQ(r.at(10.0), -0.5);
  // The random part: mean square rms^2 over a long window, never beyond its bound, reproducible.
  DisturbanceModel::Config rnd;
  rnd.random = {0.8, 0.05, 0.5, 16, 7};
  const DisturbanceModel a(rnd), b(rnd);
  rnd.random.seed = 8;
  const DisturbanceModel other(rnd);
  double sum2 = 0, peak = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double t = i * 0.01;
    const double v = a.at(t);
    EXPECT_EQ(v, b.at(t));
    sum2 += v * v;
    peak = std::max(peak, std::abs(v));
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.8, 0.08);
  EXPECT_LE(peak, a.bound());
  EXPECT_NE(a.at(12.3), other.at(12.3));
}

// The loop's sinusoids (core/src/disturbance_lanes.hpp: Reinsch's recurrence over the stage times, or
// over the step ends with the midpoints interpolated) against sin() itself over two re-anchoring spans,
// 8 lanes of different seeds and frequencies (up to the fastest a 1 ms step allows, 100 Hz, for the
// exact recurrence); each lane of the 8 is bit for bit the same lane alone.
void expect_lanes_follow_the_sinusoids(int nodes, double fastest, double tolerance) {
  constexpr int W = 8;
  std::array<DisturbanceModel, W> models;
  std::array<const DisturbanceModel*, W> of{};
  for (int l = 0; l < W; ++l) {
    DisturbanceModel::Config cfg;
    cfg.constant = 0.5;
    cfg.sine = {2.0, l == W - 1 ? fastest : 0.1 + 0.05 * l, 0.3 * l};
    cfg.random = {1.0, 0.05, l == W - 2 ? fastest : 0.5, 16, static_cast<std::uint64_t>(42 + l)};
    models[static_cast<std::size_t>(l)] = DisturbanceModel(cfg);
    of[static_cast<std::size_t>(l)] = &models[static_cast<std::size_t>(l)];
  }
  const double half = 5e-4;
  DisturbanceLanes<W> lanes(of, nodes);
  lanes.anchor(0.0, 2 * half);
  std::vector<DisturbanceLanes<1>> alone;
  for (int l = 0; l < W; ++l) alone.emplace_back(std::array<const DisturbanceModel*, 1>{of[static_cast<std::size_t>(l)]}, nodes);
  for (auto& a : alone) a.anchor(0.0, 2 * half);
  double worst = 0;
  for (int i = 1; i <= DisturbanceModel::kReanchorTicks * 10 * 2; i += 2) {
    const double tm = i * half, te = (i + 1) * half;
    Lanes<W> dm, de;
    lanes.advance_step(tm, te, dm, de);
    for (int l = 0; l < W; ++l) {
      const DisturbanceModel& m = models[static_cast<std::size_t>(l)];
      worst = std::max({worst, std::abs(dm[l] - m.at(tm)) / m.bound(), std::abs(de[l] - m.at(te)) / m.bound()});
      Lanes<1> am, ae;
      alone[static_cast<std::size_t>(l)].advance_step(tm, te, am, ae);
      ASSERT_EQ(am[0], dm[l]) << "lane " << l << " at " << tm;
      ASSERT_EQ(ae[0], de[l]) << "lane " << l << " at " << te;
    }
  }
  EXPECT_LT(worst, tolerance);
}

TEST(Disturbance, LaneRecurrenceFollowsTheSinusoidsAndDoesNotDependOnTheWidth) {
  expect_lanes_follow_the_sinusoids(0, 100.0, 1e-12);
}

TEST(Disturbance, InterpolatedMidpointsFollowTheSinusoidsAndDoNotDependOnTheWidth) {
  expect_lanes_follow_the_sinusoids(1, 0.5, 1e-12);
  expect_lanes_follow_the_sinusoids(2, 0.5, 1e-11);
}

// The rule of disturbance_lanes.hpp: (3/128) span^4 sum |A| w^4 <= 1e-10 sum |A|, from the configuration.
TEST(Disturbance, MidpointsAreInterpolatedOnlyWhereTheCubicIsExactEnough) {
  DisturbanceModel::Config c;
  c.sine = {2.0, 0.1, 0.0};
  c.random = {0.5, 0.05, 0.5, 16, 1};  // docs/simulation.md section 5: 1.3e-12 at 1 ms, 2.1e-11 at 2 ms
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 1e-3), 2);
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 2e-3), 1);   // 3.4e-10 at 4 ms
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 5e-3), 0);   // 8.4e-10 at 5 ms
  c.random.frequency_max = 5.0;
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 1e-3), 0);
  c.random.rms = 0;
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 1e-3), 2);
  c.sine.frequency = 20.0;
  EXPECT_EQ(DisturbanceLanes<1>::nodes(c, 1e-3), 0);
  EXPECT_EQ(DisturbanceLanes<1>::nodes(DisturbanceModel::Config{}, 1e-3), 0);  // nothing oscillates
}

TEST(Disturbance, ThePlantFeelsItAsAForce) {
  // Hover thrust exactly N, the disturbance alone moves the vehicle: compare with an RK4 of the test.
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.horizon = 20.0;
  c.plant_step = 1e-3;
  c.controller_rate = 100;
  c.disturbance.constant = 0.4;
  c.disturbance.sine = {1.5, 0.25, 0.7};
  c.series_points = 2;
  const SimulationResult r = simulate(Reference(StepReference{3.0, 3.0}), c);
  ASSERT_TRUE(r.ok());
  const DisturbanceModel d(c.disturbance);
  const State x = test::rk4_forced(kRemusModel, {3.0, 0.0}, 0.0, 20.0, 40000,
                                   [&](double t) { return kRemusModel.net_buoyancy + d.at(t); });
  EXPECT_NEAR(r.series.depth.back(), x.depth, 1e-10);
  EXPECT_NEAR(r.series.velocity.back(), x.velocity, 1e-10);
  EXPECT_NEAR(r.disturbance_bound, 1.9, 1e-12);
}

TEST(Sensing, ObserverGainsPlaceADoublePoleAtExpOfMinusBandwidthTimesPeriod) {
  // Read the gains off the estimator's response to one innovation, then check the error map
  // [[1 - l1, T (1 - l1)], [-l2/T, 1 - l2]]: trace 2p and determinant p^2.
  const double T = 0.01, w = 8.0;
  VelocityEstimator est({VelocityEstimator::Kind::Observer, w}, kRemusModel, T);
  est.start(0.0, 0.0);
  est.correct(1.0, T);  // innovation 1 m
  const double l1 = est.depth(), l2 = est.velocity() * T;
  const double p = std::exp(-w * T);
  EXPECT_NEAR((1 - l1) + (1 - l2), 2 * p, 1e-14);
  EXPECT_NEAR((1 - l1) * (1 - l2) + (1 - l1) * l2, p * p, 1e-14);
}

TEST(Sensing, EstimatorsTrackAConstantVelocity) {
  // A vehicle descending at 0.2 m/s with the thrust that holds that speed (drag balanced): the
  // observer's and the filter's estimates converge from a wrong start; the true-velocity one is exact.
  const double v0 = 0.2, T = 0.01;
  const double u = kRemusModel.net_buoyancy + kRemusModel.drag * v0 * v0;
  for (auto kind : {VelocityEstimator::Kind::Observer, VelocityEstimator::Kind::DifferenceFilter}) {
    VelocityEstimator est({kind, 5.0}, kRemusModel, T);
    est.start(0.0, 0.0);
    for (int k = 1; k <= 400; ++k) {
      est.predict(T, u);
      est.correct(v0 * k * T, T);
    }
    EXPECT_NEAR(est.velocity(), v0, 1e-6) << name(kind);
  }
  // In a closed loop: true velocity exact; the others close, but not exact.
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config(test::corner(kRemusModel, 3, 0.3), 2.0, 0.01);
  EXPECT_EQ(simulate(ref, c).metrics.max_velocity_estimate_error, 0.0);
  c.estimator = {VelocityEstimator::Kind::Observer, 10.0};
  const double observer = simulate(ref, c).metrics.max_velocity_estimate_error;
  c.estimator = {VelocityEstimator::Kind::DifferenceFilter, 10.0};
  const double filter = simulate(ref, c).metrics.max_velocity_estimate_error;
  // The model-based observer beats the model-free filter at the same bandwidth (measured: 2.4 and
  // 5.8 cm/s, the worst being the thrust switch, where the +30 % corner's acceleration surprises both).
  EXPECT_GT(observer, 0.0);
  EXPECT_LT(observer, 0.03);
  EXPECT_LT(observer, 0.6 * filter);
  EXPECT_LT(filter, 0.08);
}

TEST(Sensing, NoiseAndBiasReachTheControllerButNotTheTruth) {
  // A 5 cm bias: the controller holds the *measured* depth on the reference, so the vehicle sits 5 cm
  // above it.
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config(kRemusModel, 2.0, 0.01);
  c.disturbance = {};
  c.sensor.bias = 0.05;
  c.horizon = 20.0;
  const SimulationResult r = simulate(ref, c);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.metrics.steady_state_error, -0.05, 1e-4);
  EXPECT_FALSE(r.sliding_mode.sensing_exact);
  EXPECT_FALSE(r.sliding_mode.guarantee_applies);
  // A slower sensor (10 Hz against a 1 kHz controller) with the observer predicting between samples.
  c.sensor = {10.0, 1e-3, 0.0, 3};
  c.estimator = {VelocityEstimator::Kind::Observer, 3.0};
  const SimulationResult slow = simulate(ref, c);
  ASSERT_TRUE(slow.ok()) << message(slow.code);
  EXPECT_LT(slow.metrics.max_error, 0.05);
  EXPECT_EQ(slow.grid.ticks_per_sample, 100);
}

TEST(Metrics, DefinitionsOnAnExactlyTrackedPlan) {
  const Plan plan = test::remus_plan(10.0, 20.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.horizon = 40.0;
  c.plant_step = 1e-3;
  const SimulationResult r = simulate(Reference(plan), c);
  ASSERT_TRUE(r.ok());
  // Arrival: the plan itself enters the 1 cm band when its braking arc is 1 cm short (bisection on the
  // closed form), within one plant step.
  double lo = plan.switch_times()[0], hi = plan.duration();
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (10.0 - plan.at(mid).depth > 0.01 ? lo : hi) = mid;
  }
  EXPECT_TRUE(r.metrics.arrived);
  EXPECT_GE(r.metrics.arrival_time, hi - 1e-9);
  EXPECT_LE(r.metrics.arrival_time, hi + 1e-3);
  EXPECT_EQ(r.metrics.reference_duration, plan.duration());
  // Chattering: the thrust steps 20 -> -20 -> 7 once each over the run.
  EXPECT_NEAR(r.metrics.chattering, (40.0 + 27.0) / 40.0, 1e-12);
  // Energy: the plan's own integrals plus the hover after it.
  const Energy e = plan.energy();
  const double hover = 40.0 - plan.duration();
  EXPECT_NEAR(r.metrics.thrust_impulse, e.thrust_impulse + 7.0 * hover, 1e-9 * e.thrust_impulse);
  EXPECT_NEAR(r.metrics.thrust_squared, e.thrust_squared + 49.0 * hover, 1e-9 * e.thrust_squared);
  EXPECT_NEAR(r.metrics.steady_state_error, 0.0, 1e-9);
  EXPECT_EQ(r.metrics.max_sliding, 0.0);  // not a sliding-mode run
  EXPECT_FALSE(r.sliding_mode.valid);
}

TEST(Metrics, SaturationTimeIsTheTimeTheCommandWasClipped) {
  // A plan designed for +-20 N on a thruster that only gives 15 N down: clipped for the whole
  // accelerating phase, which the synchronised ticks end exactly at the switch.
  const Plan plan = test::remus_plan(2.0, 20.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.actuator = {-40, 15, 0, 0};
  const SimulationResult r = simulate(Reference(plan), c);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.metrics.time_saturated, plan.switch_times()[0], 1e-12);
  // Overshoot and never arriving: undershoots, so no overshoot; the open loop stops short.
  EXPECT_GT(r.metrics.max_error, 0.1);
}

TEST(Metrics, OvershootAndSteadyStateAreMeasuredFromTheTarget) {
  // Open loop on a vehicle 30 % lighter overshoots a descent; measured against an independent replay.
  const Plan plan = test::remus_plan(2.0, 20.0);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  c.plant = {kRemusModel.inertia * 0.7, kRemusModel.drag, kRemusModel.net_buoyancy};
  c.horizon = 10.0;
  c.plant_step = 1e-3;
  c.metrics.steady_window = 2.0;
  const SimulationResult r = simulate(Reference(plan), c);
  ASSERT_TRUE(r.ok());
  double peak = -kInfinity, mean = 0;
  State x{0, 0};
  double t = 0;
  const auto track = [&](double tau, const State& s, double t0) {
    peak = std::max(peak, s.depth - 2.0);
    if (t0 + tau > 8.0) mean += (s.depth - 2.0) * 1e-4 / 2.0;
  };
  for (const Phase& p : plan.phases()) {
    const double t0 = t;
    x = test::integrate(c.plant, x, p.thrust, p.end_time - p.start_time, 1e-4,
                        [&](double tau, const State& s) { track(tau, s, t0); });
    t = p.end_time;
  }
  const double t0 = t;
  x = test::integrate(c.plant, x, 7.0, 10.0 - t, 1e-4, [&](double tau, const State& s) { track(tau, s, t0); });
  EXPECT_GT(peak, 0.01);
  EXPECT_NEAR(r.metrics.overshoot, peak, 1e-6);
  // The vehicle still creeps at ~0.07 m/s: the right-endpoint sums differ by about h z'/2 = 3.5e-5 m.
  EXPECT_NEAR(r.metrics.steady_state_error, mean, 1e-4);
}

// Regression: overshoot was measured against the schedule's last target, so a perfectly tracked
// 0 -> 5 -> 1 m schedule reported 4 m of it. Now each leg against its own target, checked against the
// full-resolution series, leg by leg.
TEST(Metrics, AScheduleOvershootsEachLegAgainstItsOwnTarget) {
  const Leg legs[] = {{5.0, 3.0}, {1.0, 2.0}, {1.0, 1.0}};
  const Schedule schedule =
      plan_schedule(TimeOptimalPlanner(kRemusModel, Constraints{{-20, 20}}), {0, 0}, legs).schedule;
  const Reference ref(schedule);
  SimulationConfig c = perfect(ControllerKind::Feedforward);
  const SimulationResult exact = simulate(ref, c);
  ASSERT_TRUE(exact.ok()) << message(exact.code);
  EXPECT_LE(exact.metrics.overshoot, 1e-9);
  // Open loop on a vehicle 30 % lighter: it overshoots both moves.
  c.plant = {kRemusModel.inertia * 0.7, kRemusModel.drag, kRemusModel.net_buoyancy};
  c.sync_to_reference = false;
  c.controller_rate = 1000;
  c.series_points = 100000;  // every tick
  const SimulationResult r = simulate(ref, c);
  ASSERT_TRUE(r.ok()) << message(r.code);
  double peak = 0;
  const auto& sl = schedule.legs();
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    const double t = r.series.time[k];
    std::size_t i = 0;
    while (i + 1 < sl.size() && t > sl[i + 1].start_time) ++i;
    const double target = sl[i].plan.target_depth(), travel = target - sl[i].plan.start().depth;
    const double past = r.series.depth[k] - target;
    peak = std::max(peak, travel > 0 ? past : travel < 0 ? -past : std::abs(past));
  }
  EXPECT_GT(peak, 0.05);
  // The metric samples every plant step, the series every tick (the same here: 1 ms).
  EXPECT_NEAR(r.metrics.overshoot, peak, 1e-9);
}

// Regression: the series recorded the thrust just before the tick, so an ideal thruster plotted one
// controller period late. Its applied thrust is the clipped command of the same row, and the rows
// integrate (zero-order hold) to the metric's integral of u^2.
TEST(Series, AnIdealThrustersAppliedThrustIsTheClippedCommandOfTheSameRow) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = perfect(ControllerKind::SlidingMode);
  c.plant = test::corner(kRemusModel, 5, 0.3);
  c.actuator = {-24, 24, 0, 0};  // the sliding-mode command clips at times
  c.sync_to_reference = false;
  c.series_points = 100000;
  const SimulationResult r = simulate(ref, c);
  ASSERT_TRUE(r.ok()) << message(r.code);
  ASSERT_EQ(static_cast<std::int64_t>(r.series.size()), r.grid.controller_ticks + 1);
  ASSERT_GT(r.metrics.time_saturated, 0.0);
  double squared = 0;
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    EXPECT_EQ(r.series.thrust_applied[k], std::clamp(r.series.thrust_command[k], -24.0, 24.0)) << k;
    if (k + 1 < r.series.size()) {
      squared += r.series.thrust_applied[k] * r.series.thrust_applied[k] * (r.series.time[k + 1] - r.series.time[k]);
    }
  }
  EXPECT_NEAR(r.metrics.thrust_squared, squared, 1e-9 * squared);
}

// Regression: step times were ta + j h, so a 1 ms grid reported arrivals like 33.922000000000004 s.
// With whole rates every time is the double nearest a whole number of plant steps.
TEST(Series, AtWholeRatesEveryTimeIsTheNearestDoubleToAWholeNumberOfSteps) {
  const Reference ref(test::remus_plan(10.0, 20.0));
  const auto on_grid = [](double t) { return t == std::round(t * 1000.0) / 1000.0; };
  SimulationConfig ideal = perfect(ControllerKind::SlidingMode);  // constant force over each hold
  ideal.sync_to_reference = false;
  int arrivals = 0;
  for (SimulationConfig c : {busy(1e-3), ideal}) {  // busy: lag, ramp, noise: the stepped force path
    c.controller_rate = 100;
    c.plant_step = 1e-3;
    c.series_points = 5000;
    c.metrics.arrival_tolerance = 0.05;  // busy's noise and buoyancy loss keep it centimetres off
    const SimulationResult r = simulate(ref, c);
    ASSERT_TRUE(r.ok()) << message(r.code);
    if (r.metrics.arrived) {
      ++arrivals;
      EXPECT_TRUE(on_grid(r.metrics.arrival_time)) << std::setprecision(17) << r.metrics.arrival_time;
    }
    for (std::size_t k = 0; k + 1 < r.series.size(); ++k) {
      ASSERT_TRUE(on_grid(r.series.time[k])) << k << " " << std::setprecision(17) << r.series.time[k];
    }
  }
  EXPECT_EQ(arrivals, 2);
}

TEST(Series, IsBoundedAndDoesNotChangeTheMetrics) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = busy(1e-3);
  c.series_points = 0;
  const SimulationResult none = simulate(ref, c);
  c.series_points = 1000;
  const SimulationResult some = simulate(ref, c);
  ASSERT_TRUE(none.ok() && some.ok());
  EXPECT_EQ(none.series.size(), 0u);
  EXPECT_EQ(some.series.size(), 1000u);
  EXPECT_EQ(some.series.time.front(), 0.0);
  EXPECT_EQ(some.series.time.back(), some.grid.horizon);
  for (const auto* col : {&some.series.depth, &some.series.thrust_applied, &some.series.sliding,
                          &some.series.estimated_velocity}) {
    EXPECT_EQ(col->size(), some.series.size());
  }
  test::expect_same_metrics(none.metrics, some.metrics);
  c.series_points = 7;
  EXPECT_EQ(simulate(ref, c).series.size(), 7u);
  // More points than ticks: every tick and the end.
  c.series_points = 100000;
  const SimulationResult all = simulate(ref, c);
  EXPECT_EQ(static_cast<std::int64_t>(all.series.size()), all.grid.controller_ticks + 1);
}

// b/a = 2.5e4 per metre: explicit RK4 at 1 ms is unstable above a few mm/s. The loop finds the
// non-finite state itself and says so (ReturnCode::SimulationDiverged at "plant_step"), in simulate()
// and in a Monte-Carlo; the same vehicle at a 10 us step, with the true velocity, runs.
TEST(Divergence, TheLoopFindsANonFiniteStateAndReturnsItsCode) {
  const HeaveModel stiff{2.0, 5e4, 0.0};
  const Plan plan = TimeOptimalPlanner(stiff, Constraints{{-1e6, 1e6}}).plan({0, 0}, 10.0).plan;
  const Reference ref(plan);
  SimulationConfig c;
  c.plant = stiff;
  c.nominal = stiff;
  c.actuator = {-1e6, 1e6, 0, 0};
  c.sliding_mode.uncertainty = Uncertainty::relative(stiff, 0.3, 0.0);
  c.series_points = 0;
  const SimulationResult r = simulate(ref, c);
  EXPECT_EQ(r.code, ReturnCode::SimulationDiverged);
  EXPECT_EQ(r.field, "plant_step");
  MonteCarloConfig mc;
  mc.base = c;
  mc.runs = 3;
  mc.spread = ParameterSpread::relative(stiff, 0.1);
  const MonteCarloResult m = run_monte_carlo(ref, mc);
  EXPECT_EQ(m.code, ReturnCode::SimulationDiverged);
  EXPECT_EQ(m.field, "plant_step");
  c.plant_step = 1e-5;
  c.controller_rate = 1000;
  c.horizon = 1.0;
  c.estimator.kind = VelocityEstimator::Kind::TrueVelocity;
  const SimulationResult fine = simulate(ref, c);
  EXPECT_TRUE(fine.ok()) << message(fine.code);
  EXPECT_TRUE(std::isfinite(fine.metrics.max_error));
}

TEST(Validation, EveryNewCodeHasAMessageAndAUniqueName) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(kLastReturnCode); ++i) {
    const auto code = static_cast<ReturnCode>(i);
    EXPECT_FALSE(message(code).empty()) << i;
    EXPECT_NE(message(code), "unknown error") << i;
    EXPECT_NE(name(code), "unknown") << i;
    EXPECT_TRUE(names.insert(std::string(name(code))).second) << name(code);
  }
  // The planner's codes keep their values.
  EXPECT_EQ(static_cast<int>(ReturnCode::DurationTooLong), 18);
  // Messages quote the limits from kSimulationLimits.
  EXPECT_NE(message(ReturnCode::TooManyPlantSteps).find(std::to_string(kSimulationLimits.max_plant_steps)),
            std::string::npos);
  EXPECT_NE(message(ReturnCode::RunsOutOfRange).find(std::to_string(kSimulationLimits.max_monte_carlo_runs)),
            std::string::npos);
  EXPECT_NE(message(ReturnCode::SeriesTooLong).find(std::to_string(kSimulationLimits.max_series_points)),
            std::string::npos);
  EXPECT_NE(message(ReturnCode::HorizonOutOfRange).find("86400"), std::string::npos);
}

TEST(Validation, BadConfigurationsAreRefusedWithTheirCodeAndField) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  struct Case {
    void (*mutate)(SimulationConfig&);
    ReturnCode code;
    const char* field;
  };
  const Case cases[] = {
      {[](SimulationConfig& c) { c.plant.inertia = 0; }, ReturnCode::InertiaOutOfRange, "plant"},
      {[](SimulationConfig& c) { c.nominal.drag = NAN; }, ReturnCode::NonFiniteInput, "nominal"},
      {[](SimulationConfig& c) { c.horizon = -1; }, ReturnCode::HorizonOutOfRange, "horizon"},
      {[](SimulationConfig& c) { c.horizon = 1e6; }, ReturnCode::HorizonOutOfRange, "horizon"},
      {[](SimulationConfig& c) { c.plant_step = 1e-6; }, ReturnCode::PlantStepOutOfRange, "plant_step"},
      {[](SimulationConfig& c) { c.horizon = 80000; c.plant_step = 1e-3; }, ReturnCode::TooManyPlantSteps, "horizon"},
      {[](SimulationConfig& c) { c.controller_rate = 0; }, ReturnCode::ControllerRateOutOfRange, "controller_rate"},
      {[](SimulationConfig& c) { c.controller_rate = 2e5; }, ReturnCode::ControllerRateOutOfRange, "controller_rate"},
      {[](SimulationConfig& c) { c.sensor.rate = 3000; }, ReturnCode::SensorRateInvalid, "sensor.rate"},
      {[](SimulationConfig& c) { c.sensor.rate = 300; }, ReturnCode::SensorRateInvalid, "sensor.rate"},
      {[](SimulationConfig& c) { c.sensor.noise = -1; }, ReturnCode::SensorOutOfRange, "sensor.noise"},
      {[](SimulationConfig& c) { c.estimator.bandwidth = 0; }, ReturnCode::SensorOutOfRange, "estimator.bandwidth"},
      {[](SimulationConfig& c) { c.actuator.min = 50; }, ReturnCode::ActuatorOutOfRange, "actuator.max"},
      {[](SimulationConfig& c) { c.actuator.time_constant = -1; }, ReturnCode::ActuatorOutOfRange, "actuator.time_constant"},
      {[](SimulationConfig& c) { c.hold_first_command = false; c.initial_thrust = 99; }, ReturnCode::ActuatorOutOfRange, "initial_thrust"},
      {[](SimulationConfig& c) { c.disturbance.sine.amplitude = 2e6; }, ReturnCode::DisturbanceOutOfRange, "disturbance.sine.amplitude"},
      {[](SimulationConfig& c) { c.disturbance.ramp_start = 5; c.disturbance.ramp_end = 1; }, ReturnCode::DisturbanceOutOfRange, "disturbance.ramp_end"},
      {[](SimulationConfig& c) { c.disturbance.random.rms = 1; c.disturbance.random.components = 65; }, ReturnCode::DisturbanceOutOfRange, "disturbance.random.components"},
      {[](SimulationConfig& c) { c.disturbance.sine = {1.0, 200.0, 0.0}; }, ReturnCode::DisturbanceTooFast, "disturbance.sine.frequency"},
      {[](SimulationConfig& c) { c.sliding_mode.lambda = 0; }, ReturnCode::ControllerOutOfRange, "sliding_mode.lambda"},
      {[](SimulationConfig& c) { c.sliding_mode.boundary_layer = 0; }, ReturnCode::ControllerOutOfRange, "sliding_mode.boundary_layer"},
      {[](SimulationConfig& c) { c.sliding_mode.uncertainty.eta = -1; }, ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.eta"},
      {[](SimulationConfig& c) { c.sliding_mode.uncertainty.inertia_max = 10; }, ReturnCode::UncertaintyOutOfRange, "sliding_mode.uncertainty.inertia_max"},
      {[](SimulationConfig& c) { c.controller = ControllerKind::Pid; c.pid.kp = -1; }, ReturnCode::ControllerOutOfRange, "pid.kp"},
      {[](SimulationConfig& c) { c.metrics.arrival_tolerance = 0; }, ReturnCode::ToleranceOutOfRange, "metrics.arrival_tolerance"},
      {[](SimulationConfig& c) { c.series_points = 100001; }, ReturnCode::SeriesTooLong, "series_points"},
      {[](SimulationConfig& c) { c.start_at_reference = false; c.initial.depth = 3e4; }, ReturnCode::DepthOutOfRange, "initial.depth"},
  };
  for (const Case& k : cases) {
    SimulationConfig c = test::section6_config(kRemusModel, 1.0, 0.02);
    k.mutate(c);
    const SimulationResult r = simulate(ref, c);
    EXPECT_EQ(r.code, k.code) << k.field << ": " << name(r.code) << " " << r.field;
    EXPECT_EQ(r.field, k.field);
  }
  EXPECT_EQ(simulate(Reference(), test::section6_config(kRemusModel, 1.0, 0.02)).code, ReturnCode::ReferenceInvalid);
  // Sign switching needs no boundary layer.
  SimulationConfig sign = test::section6_config(kRemusModel, 1.0, 0.0);
  sign.sliding_mode.switching = SlidingModeController::Switching::Sign;
  EXPECT_TRUE(validate(ref, sign).ok());
  // A horizon shorter than one controller period still runs one (short) hold.
  SimulationConfig tiny = test::section6_config(kRemusModel, 1.0, 0.02);
  tiny.horizon = 1e-7;
  const SimulationResult t = simulate(ref, tiny);
  EXPECT_TRUE(t.ok());
  EXPECT_EQ(t.controller_ticks, 1);
  EXPECT_EQ(t.plant_steps, 1);
  // The automatic horizon: reference plus settle time.
  SimulationConfig automatic = test::section6_config(kRemusModel, 1.0, 0.02);
  automatic.settle_time = 3.0;
  EXPECT_NEAR(grid(ref, automatic).horizon, ref.duration() + 3.0, 1e-12);
}

}  // namespace
}  // namespace heave
