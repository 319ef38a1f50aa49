// The controllers in closed loop: the sliding-mode guarantee of heave-model.md section 6 at the corners
// of the uncertainty box, what happens without actuator margin, the integral surface, sign switching;
// the PID regulator baseline against its analytic linear step response.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "heave/simulation.hpp"
#include "simulation_cases.hpp"

namespace heave {
namespace {

using test::kRemusModel;

struct Layer {
  double lambda, phi;
};

struct CornerResult {
  double worst_error = 0;
  int worst_corner = 0;
  bool all_guarantees = true, all_bounds = true, any_within_actuator = false, all_within_actuator = true;
};

CornerResult run_corners(const Plan& plan, Layer layer) {
  CornerResult out;
  const Reference ref(plan);
  for (int k = 0; k < 8; ++k) {
    const SimulationResult r = simulate(ref, test::section6_config(test::corner(kRemusModel, k, 0.3), layer.lambda, layer.phi));
    EXPECT_TRUE(r.ok()) << message(r.code);
    EXPECT_TRUE(r.sliding_mode.valid);
    EXPECT_TRUE(r.sliding_mode.bounds_cover_truth) << k;
    if (r.metrics.max_error > out.worst_error) {
      out.worst_error = r.metrics.max_error;
      out.worst_corner = k;
    }
    out.all_guarantees = out.all_guarantees && r.sliding_mode.guarantee_applies;
    out.all_bounds = out.all_bounds && r.sliding_mode.bound_held;
    out.any_within_actuator = out.any_within_actuator || r.sliding_mode.command_within_actuator;
    out.all_within_actuator = out.all_within_actuator && r.sliding_mode.command_within_actuator;
  }
  return out;
}

class SlidingModeMargin : public ::testing::TestWithParam<double> {};

TEST_P(SlidingModeMargin, WithMarginTheErrorStaysWithinPhiOverLambdaAtEveryCorner) {
  // Designed at +-20 N inside a +-40 N actuator, +-30 % on a, b, N and a 2 N wave force.
  // Section 6 quotes a worst |e| of about 1.3 cm (lambda = 1, phi = 0.02) and 3.6 mm (lambda = 2,
  // phi = 0.01); measured here 1.33-1.36 cm and 3.61-3.63 mm with eta = 0.05 m/s^2.
  const Plan plan = test::remus_plan(GetParam(), 20.0);
  const CornerResult wide = run_corners(plan, {1.0, 0.02});
  EXPECT_LE(wide.worst_error, 0.02);
  EXPECT_NEAR(wide.worst_error, 0.0135, 0.001);
  EXPECT_TRUE(wide.all_guarantees);
  EXPECT_TRUE(wide.all_bounds);
  const CornerResult narrow = run_corners(plan, {2.0, 0.01});
  EXPECT_LE(narrow.worst_error, 0.005);
  EXPECT_NEAR(narrow.worst_error, 0.0036, 0.0003);
  EXPECT_TRUE(narrow.all_guarantees);
  EXPECT_TRUE(narrow.all_bounds);
}

TEST_P(SlidingModeMargin, WithoutMarginTheErrorIsLargeAndTheResultSaysSo) {
  // Designed at the full +-40 N: nothing is left for K. Section 6: 0.4 m on a 2 m dive, 1.7 m on 10 m;
  // measured 0.30 m and 1.55 m with this wave phase (0.28-0.40 m and 1.27-1.84 m over wave phases and
  // +-2 N constant forces).
  const double depth = GetParam();
  const CornerResult r = run_corners(test::remus_plan(depth, 40.0), {1.0, 0.02});
  EXPECT_GT(r.worst_error, depth < 5 ? 0.25 : 1.2);
  EXPECT_FALSE(r.all_guarantees);
  EXPECT_FALSE(r.all_bounds);
  EXPECT_FALSE(r.all_within_actuator);
  // The worst corner: heavier, more drag, more buoyant. Its report names every failed condition.
  const SimulationResult worst = simulate(Reference(test::remus_plan(depth, 40.0)),
                                          test::section6_config(test::corner(kRemusModel, r.worst_corner, 0.3), 1.0, 0.02));
  EXPECT_EQ(r.worst_corner, 7);
  EXPECT_FALSE(worst.sliding_mode.guarantee_applies);
  EXPECT_FALSE(worst.sliding_mode.margin_covers_gain);
  EXPECT_FALSE(worst.sliding_mode.command_within_actuator);
  EXPECT_TRUE(worst.sliding_mode.bounds_cover_truth);
  EXPECT_NEAR(worst.sliding_mode.margin_low, 0.0, 1e-9);
  EXPECT_NEAR(worst.sliding_mode.margin_high, 0.0, 1e-9);
  EXPECT_GT(worst.metrics.time_saturated, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Dives, SlidingModeMargin, ::testing::Values(2.0, 10.0));

TEST(SlidingMode, ReportedGainAndBoundAgreeWithAnIndependentScan) {
  const Plan plan = test::remus_plan(10.0, 20.0);
  const SimulationResult r = simulate(Reference(plan), test::section6_config(kRemusModel, 2.0, 0.01));
  ASSERT_TRUE(r.ok());
  // K at e = 0: max over the plan of da |z''| + db z'^2, plus dN + D + a_max eta (a_max = 1.3 a_h).
  const double da = 0.3 * kRemusModel.inertia, db = 0.3 * kRemusModel.drag, dn = 0.3 * 7.0;
  double peak = 0;
  for (int i = 0; i <= 200000; ++i) {
    const Sample s = plan.at(plan.duration() * i / 200000.0);
    peak = std::max(peak, da * std::abs(s.acceleration) + db * s.velocity * s.velocity);
  }
  const Sample sw = plan.at(plan.switch_times()[0]);  // the largest: braking at the switch speed
  peak = std::max(peak, da * std::abs(sw.acceleration) + db * sw.velocity * sw.velocity);
  EXPECT_NEAR(r.sliding_mode.gain_required, peak + dn + 2.0 + 1.3 * kRemusModel.inertia * 0.05, 1e-9);
  EXPECT_EQ(r.sliding_mode.error_bound, 0.01 / 2.0);
  // The gain actually used never exceeds what the bounds give along the run, and comes close to it.
  EXPECT_LE(r.sliding_mode.gain_max, r.sliding_mode.gain_required * 1.01);
  EXPECT_GT(r.sliding_mode.gain_max, r.sliding_mode.gain_required * 0.98);
  // Margins: 20 N each side; the bounds ask for about 24.3 N, so the design check fails although the
  // command never leaves the actuator range (inside the layer only part of K is used).
  EXPECT_NEAR(r.sliding_mode.margin_low, 20.0, 1e-9);
  EXPECT_NEAR(r.sliding_mode.margin_high, 20.0, 1e-9);
  EXPECT_FALSE(r.sliding_mode.margin_covers_gain);
  EXPECT_TRUE(r.sliding_mode.command_within_actuator);
  EXPECT_TRUE(r.sliding_mode.guarantee_applies);
  // With a little more room (+-50 N) the design check passes too.
  SimulationConfig roomy = test::section6_config(kRemusModel, 2.0, 0.01);
  roomy.actuator = {-50, 50, 0, 0};
  EXPECT_TRUE(simulate(Reference(plan), roomy).sliding_mode.margin_covers_gain);
}

TEST(SlidingMode, TheGuaranteeNeedsEveryOneOfItsConditions) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  const SimulationConfig base = test::section6_config(test::corner(kRemusModel, 6, 0.3), 1.0, 0.02);
  ASSERT_TRUE(simulate(ref, base).sliding_mode.guarantee_applies);
  const auto check = [&](auto mutate, bool SlidingModeReport::*condition) {
    SimulationConfig c = base;
    mutate(c);
    const SimulationResult r = simulate(ref, c);
    ASSERT_TRUE(r.ok()) << message(r.code);
    EXPECT_FALSE(r.sliding_mode.*condition);
    EXPECT_FALSE(r.sliding_mode.guarantee_applies);
  };
  // Bounds that do not cover the truth: 20 % stated, 30 % real.
  check([](SimulationConfig& c) { c.sliding_mode.uncertainty = Uncertainty::relative(kRemusModel, 0.2, 2.0); },
        &SlidingModeReport::bounds_cover_truth);
  // A disturbance above the stated D.
  check([](SimulationConfig& c) { c.disturbance.sine.amplitude = 3.0; }, &SlidingModeReport::bounds_cover_truth);
  // A fixed gain below what the bounds need.
  check([](SimulationConfig& c) {
    c.sliding_mode.gain_mode = SlidingModeController::GainMode::Fixed;
    c.sliding_mode.gain = 5.0;
  }, &SlidingModeReport::gain_covers_bounds);
  // A thruster lag.
  check([](SimulationConfig& c) { c.actuator.time_constant = 0.05; }, &SlidingModeReport::actuator_ideal);
  // Estimated velocity.
  check([](SimulationConfig& c) { c.estimator = {VelocityEstimator::Kind::Observer, 10.0}; },
        &SlidingModeReport::sensing_exact);
  // Starting off the reference by 10 cm: a reaching phase first.
  check([](SimulationConfig& c) {
    c.start_at_reference = false;
    c.initial = {0.1, 0.0};
  }, &SlidingModeReport::starts_in_layer);
  // Regression: s(0) = 0 with e(0) = 3 cm (six times phi/lambda) was reported as starting in the layer.
  check([](SimulationConfig& c) {
    c.start_at_reference = false;
    c.initial = {0.03, -0.03};  // s = e' + lambda e = -0.03 + 1 * 0.03 = 0
  }, &SlidingModeReport::starts_in_layer);
  // A controller at 10 Hz: K T/(phi a_min) is about 2.6.
  check([](SimulationConfig& c) { c.controller_rate = 10; }, &SlidingModeReport::sampling_fast_enough);
  // Sign switching: no layer for the held command to stay in.
  check([](SimulationConfig& c) { c.sliding_mode.switching = SlidingModeController::Switching::Sign; },
        &SlidingModeReport::sampling_fast_enough);
}

// Regression: at 10 Hz on the nominal plant with exact sensing every condition was reported true
// while the held command let |e| pass phi/lambda and |s| reach five times phi. What the report now
// says, the run confirms: not fast enough at 10 Hz and the bound breaks; fast enough at 1 kHz with
// the thrust switches on ticks, and the bound holds.
TEST(SlidingMode, AControllerTooSlowForItsLayerIsNotGuaranteed) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config(kRemusModel, 2.0, 0.01);
  c.disturbance = {};
  c.actuator = {-200, 200, 0, 0};
  c.controller_rate = 10;
  const SimulationResult slow = simulate(ref, c);
  ASSERT_TRUE(slow.ok()) << message(slow.code);
  EXPECT_FALSE(slow.sliding_mode.sampling_fast_enough);
  EXPECT_FALSE(slow.sliding_mode.guarantee_applies);
  EXPECT_FALSE(slow.sliding_mode.bound_held);
  EXPECT_GT(slow.metrics.max_sliding, 0.01);
  c.controller_rate = 1000;
  c.sync_to_reference = true;
  const SimulationResult fast = simulate(ref, c);
  EXPECT_TRUE(fast.sliding_mode.sampling_fast_enough);
  EXPECT_TRUE(fast.sliding_mode.guarantee_applies);
  EXPECT_TRUE(fast.sliding_mode.bound_held);
  EXPECT_LE(fast.metrics.max_sliding, 0.01);
}

// The switch kick: at 100 Hz without synchronisation the stale command after a 40 N thrust switch moves
// s by up to 40 N x 10 ms / a_min, more than the layer's margin; synchronised, the switch is on a tick.
TEST(SlidingMode, AThrustSwitchBetweenTicksMustFitInTheLayersMargin) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config(kRemusModel, 1.0, 0.02);
  c.controller_rate = 100;
  EXPECT_FALSE(simulate(ref, c).sliding_mode.sampling_fast_enough);
  c.sync_to_reference = true;
  EXPECT_TRUE(simulate(ref, c).sliding_mode.sampling_fast_enough);
}

TEST(SlidingMode, WithAnObserverAndNoisyDepthTheErrorStaysSmallButIsNotGuaranteed) {
  // 2 mm depth noise at 100 Hz, observer at 8 rad/s, controller at 100 Hz: measured worst 3.1 cm at the
  // corners (the observer's model is 30 % off at the thrust switch), against the 5 mm the exact-sensing
  // theory promises.
  const Reference ref(test::remus_plan(10.0, 20.0));
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    SimulationConfig c = test::section6_config(test::corner(kRemusModel, k, 0.3), 2.0, 0.01);
    c.controller_rate = 100;
    c.sensor.noise = 0.002;
    c.estimator = {VelocityEstimator::Kind::Observer, 8.0};
    const SimulationResult r = simulate(ref, c);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r.sliding_mode.guarantee_applies);
    worst = std::max(worst, r.metrics.max_error);
  }
  EXPECT_LT(worst, 0.04);
}

TEST(SlidingMode, IntegralSurfaceRemovesTheBuoyancyOffsetOfTheLayer) {
  // Only the net buoyancy is wrong, by +2 N. Inside the layer at rest the proportional surface settles
  // where -K s/phi supplies the missing 2 N: s = -2 phi/K0, e = s/lambda, with K0 = dN + D + a_max eta
  // (zr'' = 0, v = 0). The integral surface drives e to zero.
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config({kRemusModel.inertia, kRemusModel.drag, 9.0}, 1.0, 0.02);
  c.disturbance = {};
  c.horizon = 40.0;
  c.metrics.steady_window = 5.0;
  const SimulationResult p = simulate(ref, c);
  const double k0 = 0.3 * 7.0 + 2.0 + 1.3 * kRemusModel.inertia * 0.05;
  EXPECT_NEAR(p.metrics.steady_state_error, -2.0 * 0.02 / (1.0 * k0), 1e-3 * 2.0 * 0.02 / k0);
  c.sliding_mode.surface = SlidingModeController::Surface::Integral;
  const SimulationResult i = simulate(ref, c);
  ASSERT_TRUE(i.ok());
  EXPECT_LT(std::abs(i.metrics.steady_state_error), 1e-6);
  EXPECT_EQ(i.sliding_mode.error_bound, 2.0 * 0.02 / (1.0 * std::exp(1.0)));
  EXPECT_LE(i.metrics.max_error, i.sliding_mode.error_bound);
  EXPECT_TRUE(i.sliding_mode.bound_held);
}

TEST(SlidingMode, IntegralSurfaceKeepsItsBoundAtTheCorners) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  for (int k = 0; k < 8; ++k) {
    SimulationConfig c = test::section6_config(test::corner(kRemusModel, k, 0.3), 2.0, 0.01);
    c.sliding_mode.surface = SlidingModeController::Surface::Integral;
    const SimulationResult r = simulate(ref, c);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r.sliding_mode.guarantee_applies) << k;
    EXPECT_LE(r.metrics.max_error, 2.0 * 0.01 / (2.0 * std::exp(1.0))) << k;
  }
}

TEST(SlidingMode, SignSwitchingChattersWhereTheBoundaryLayerDoesNot) {
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config(test::corner(kRemusModel, 3, 0.3), 2.0, 0.01);
  const SimulationResult layer = simulate(ref, c);
  c.sliding_mode.switching = SlidingModeController::Switching::Sign;
  const SimulationResult sign = simulate(ref, c);
  ASSERT_TRUE(layer.ok() && sign.ok());
  EXPECT_GT(sign.metrics.chattering, 100.0 * layer.metrics.chattering);
  EXPECT_LT(sign.metrics.max_error, layer.metrics.max_error);  // but tracks tighter
  EXPECT_EQ(sign.sliding_mode.error_bound, 0.0);
}

SimulationConfig pid_config(double bandwidth) {
  SimulationConfig c = test::section6_config(kRemusModel, 1.0, 0.02);
  c.disturbance = {};
  c.controller = ControllerKind::Pid;
  c.pid = PidController::Config::tuned(kRemusModel, bandwidth);
  c.horizon = 20.0;
  return c;
}

TEST(Pid, SmallStepOvershootsByTheLinearTheory) {
  // A 1 mm step: drag (b v^2 ~ 1e-4 N) and saturation play no part, and the closed loop is
  // (kp p + ki)/(a p^3 + kd p^2 + kp p + ki) with its triple pole at -w: the step response is
  // 1 - e^{-x}(1 + x - x^2), x = w t, whose peak at x = 3 is 1 + 5 e^-3.
  const SimulationResult r = simulate(Reference(StepReference{5.0, 5.001}), pid_config(1.0));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.metrics.overshoot / 0.001, 5.0 * std::exp(-3.0), 2e-3);
  EXPECT_EQ(r.metrics.time_saturated, 0.0);
}

TEST(Pid, LargeStepSaturatesAndWindsUpWhereTheTimeOptimalPlanDoesNot) {
  // 2 m on the REMUS with a +-40 N actuator: the regulator saturates; without anti-windup the
  // integral overshoots further (measured 1.21 m; 0.14 m clamping, 0.19 m back-calculation). The
  // sliding-mode controller on the time-optimal plan (designed at only +-20 N) arrives earlier (7.6 s
  // against 12.0 s with clamping) and without overshoot.
  const Reference step(StepReference{0.0, 2.0});
  SimulationConfig c = pid_config(1.0);
  c.pid.anti_windup = PidController::AntiWindup::None;
  const SimulationResult none = simulate(step, c);
  c.pid.anti_windup = PidController::AntiWindup::Clamping;
  const SimulationResult clamping = simulate(step, c);
  c.pid.anti_windup = PidController::AntiWindup::BackCalculation;
  const SimulationResult back = simulate(step, c);
  ASSERT_TRUE(none.ok() && clamping.ok() && back.ok());
  EXPECT_GT(none.metrics.time_saturated, 0.5);
  EXPECT_GT(none.metrics.overshoot, 0.1);
  EXPECT_GT(none.metrics.overshoot, 1.2 * clamping.metrics.overshoot);
  EXPECT_GT(none.metrics.overshoot, 1.2 * back.metrics.overshoot);
  SimulationConfig smc = test::section6_config(kRemusModel, 2.0, 0.01);
  smc.disturbance = {};
  smc.horizon = 20.0;
  const SimulationResult planned = simulate(Reference(test::remus_plan(2.0, 20.0)), smc);
  ASSERT_TRUE(planned.ok());
  EXPECT_LT(planned.metrics.overshoot, 1e-3);
  EXPECT_TRUE(planned.metrics.arrived);
  EXPECT_LT(planned.metrics.arrival_time, clamping.metrics.arrival_time - 3.0);
}

TEST(Comparison, TheTimeOptimalPlanArrivesFirstAndKeepsTheGuarantee) {
  // Section 6's setting at its worst corner, the three references of a 10 m dive within +-20 N:
  // the sliding-mode controller flies all three inside the bound, and the arrival order is the
  // references' own (measured: 33.0 s, 57.0 s, 110.2 s at the 1 cm band).
  const SimulationConfig c = test::section6_config(test::corner(kRemusModel, 7, 0.3), 2.0, 0.01);
  const TrackingComparison t = compare_tracking({-20, 20}, 0.0, 10.0, c);
  ASSERT_TRUE(t.ok()) << message(t.code) << " " << t.field;
  EXPECT_EQ(t.time_optimal.metrics.reference_duration, t.durations.time_optimal);
  EXPECT_EQ(t.quintic.metrics.reference_duration, t.durations.quintic);
  EXPECT_EQ(t.filtered_step.metrics.reference_duration, t.durations.filtered_step);
  for (const SimulationResult* r : {&t.time_optimal, &t.quintic, &t.filtered_step}) {
    EXPECT_TRUE(r->metrics.arrived);
    EXPECT_TRUE(r->sliding_mode.guarantee_applies);
    EXPECT_LE(r->metrics.max_error, 0.005);
    // Arrival within the band is close to the reference's own (within its 1 cm band and the error).
    EXPECT_NEAR(r->metrics.arrival_time, r->metrics.reference_duration, 3.0);
  }
  EXPECT_LT(t.time_optimal.metrics.arrival_time, t.quintic.metrics.arrival_time - 20.0);
  EXPECT_LT(t.quintic.metrics.arrival_time, t.filtered_step.metrics.arrival_time - 40.0);
  // Bad designed bounds are named.
  EXPECT_EQ(compare_tracking({20, -20}, 0.0, 10.0, c).field, "designed");
  EXPECT_EQ(compare_tracking({-20, 20}, 0.0, 3e4, c).field, "reference");
}

TEST(Feedforward, OpenLoopDriftsAwayOnAWrongModel) {
  // The baseline without feedback: a 10 % buoyancy error alone leaves the vehicle drifting.
  const Reference ref(test::remus_plan(2.0, 20.0));
  SimulationConfig c = test::section6_config({kRemusModel.inertia, kRemusModel.drag, 7.7}, 1.0, 0.02);
  c.controller = ControllerKind::Feedforward;
  c.disturbance = {};
  c.horizon = 30.0;
  const SimulationResult r = simulate(ref, c);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.metrics.arrived);
  EXPECT_GT(r.metrics.max_error, 0.5);
}

}  // namespace
}  // namespace heave
