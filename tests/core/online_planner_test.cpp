// The online planner in a closed loop: a plant integrated with RK4 (tests/support/plant.hpp, which
// shares nothing with the closed forms but the model) follows the set-points of a 1 kHz loop whose
// target jumps every few seconds. This executable replaces operator new to count allocations
// (support/allocation_counter.cpp), so it is separate from heave_core_tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "families.hpp"
#include "heave/online_planner.hpp"
#include "heave/presets.hpp"
#include "plant.hpp"

namespace heave {
namespace {

static_assert(noexcept(std::declval<OnlinePlanner&>().update(State{}, 0.0)));
static_assert(noexcept(std::declval<OnlinePlanner&>().set_constraints(Constraints{})));
static_assert(noexcept(OnlinePlanner(HeaveModel{}, Constraints{})));

const VehiclePreset& remus() { return *find_preset("remus-like"); }
Constraints remus_constraints(double max_speed = kInfinity) {
  Constraints c;
  c.thrust = {-30.0, 30.0};
  c.max_speed = max_speed;
  return c;
}

// One closed-loop run: every tick the planner sees the true state, the controller holds
// u = current.thrust + kp (current.depth - z) + kd (current.velocity - v), clipped to the actuator,
// over the tick, and RK4 integrates the plant (= the model) in `substeps` steps per tick.
struct Loop {
  HeaveModel model;
  Constraints constraints;
  OnlinePlanner::Config config;
  double actuator = 40.0;  // |u| limit [N]
  int substeps = 4;

  struct Tick {
    double time = 0;
    State plant;
    OnlinePlanner::Output out;
    double target = 0;
  };

  // targets: (time [s], depth [m]) jumps, the first at time 0.
  std::vector<Tick> run(State start, const std::vector<std::pair<double, double>>& targets, double horizon) const {
    OnlinePlanner planner(model, constraints, config);
    EXPECT_EQ(planner.status(), ReturnCode::Ok);
    const double T = config.period;
    const double w = 8.0;  // feedback bandwidth [rad/s]
    const double kp = model.inertia * w * w, kd = 2.0 * model.inertia * w;
    std::vector<Tick> ticks;
    State x = start;
    std::size_t next_target = 0;
    double target = targets.front().second;
    const auto n = static_cast<long>(std::llround(horizon / T));
    ticks.reserve(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * T;
      while (next_target < targets.size() && targets[next_target].first <= t + 1e-12) {
        target = targets[next_target++].second;
      }
      Tick tick{t, x, planner.update(x, target), target};
      const Sample& c = tick.out.current;
      const double u =
          std::clamp(c.thrust + kp * (c.depth - x.depth) + kd * (c.velocity - x.velocity), -actuator, actuator);
      for (int i = 0; i < substeps; ++i) x = test::rk4_step(model, x, u, T / substeps);
      ticks.push_back(tick);
    }
    return ticks;
  }
};

// The first tick time in [from, until) from which `depth(tick)` stays within `band` of `target` until
// `until`; kInfinity if none.
template <class Depth>
double band_entry(const std::vector<Loop::Tick>& ticks, double from, double until, double target, double band,
                  const Depth& depth) {
  double entry = kInfinity;
  for (const Loop::Tick& t : ticks) {
    if (t.time < from || t.time >= until) continue;
    if (std::abs(depth(t) - target) <= band) {
      if (!std::isfinite(entry)) entry = t.time;
    } else {
      entry = kInfinity;
    }
  }
  return entry;
}

TEST(OnlinePlanner, ClosedLoopWithTargetJumpsArrivesWhenTheClosedFormSays) {
  const Loop loop{remus().model(), remus_constraints(), {1e-3, OnlinePlanner::ReplanFrom::Measured}};
  // Jumps every few seconds, down and up, some before the previous move has arrived.
  const std::vector<std::pair<double, double>> targets = {{0.0, 4.0},   {3.0, 9.0},   {9.5, 6.0},
                                                          {12.0, 12.0}, {16.5, 11.0}, {20.0, 2.0}};
  const std::vector<Loop::Tick> ticks = loop.run({0.0, 0.0}, targets, 40.0);

  const TimeOptimalPlanner closed_form(loop.model, loop.constraints);
  int replans = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const Loop::Tick& tick = ticks[i];
    ASSERT_TRUE(tick.out.ok()) << tick.time;
    const bool jump = i == 0 || ticks[i - 1].target != tick.target;
    EXPECT_EQ(tick.out.replanned, jump) << tick.time;  // re-plans exactly when the target changes
    if (!jump) continue;
    ++replans;
    // The new plan is the closed form from the measured state, and it starts now.
    const PlanResult expected = closed_form.plan(tick.plant, tick.target);
    ASSERT_TRUE(expected.ok());
    EXPECT_DOUBLE_EQ(tick.out.time_to_go + loop.config.period, expected.plan.duration()) << tick.time;
    // The plant, flown by the loop, comes to rest where and when the closed form says: its velocity
    // crosses zero within two ticks of the plan's arrival (the thrust switch is held up to one tick).
    const double next_jump = i + 1 < ticks.size() ? [&] {
      for (std::size_t j = i + 1; j < ticks.size(); ++j) {
        if (ticks[j].target != tick.target) return ticks[j].time;
      }
      return kInfinity;
    }()
                                                   : kInfinity;
    const double arrival = tick.time + expected.plan.duration();
    if (arrival + 0.5 < next_jump) {
      // The plant enters and stays in a 1 mm band around the target within 5 ms of the time the
      // closed form does (the thrust switch is held up to one tick, which the feedback then corrects).
      const double band = 1e-3;
      const double plant_entry =
          band_entry(ticks, tick.time, next_jump, tick.target, band, [](const Loop::Tick& t) { return t.plant.depth; });
      const double plan_entry = band_entry(ticks, tick.time, next_jump, tick.target, band, [&](const Loop::Tick& t) {
        return expected.plan.at(t.time - tick.time).depth;
      });
      EXPECT_LT(plan_entry, arrival) << "jump at " << tick.time;
      EXPECT_NEAR(plant_entry, plan_entry, 5e-3) << "jump at " << tick.time;
      // The set-points arrive at rest at the first tick at or after the closed form's arrival, not before.
      for (std::size_t j = i; j < ticks.size() && ticks[j].time < next_jump; ++j) {
        const Sample& c = ticks[j].out.current;
        const bool arrived = c.depth == tick.target && c.velocity == 0.0;
        EXPECT_EQ(arrived, ticks[j].time >= arrival) << "jump at " << tick.time << ", tick " << ticks[j].time;
      }
      const auto at_arrival = static_cast<std::size_t>(std::llround(arrival / loop.config.period)) + 1;
      ASSERT_LT(at_arrival, ticks.size());
      EXPECT_NEAR(ticks[at_arrival].plant.depth, tick.target, 1e-4) << "jump at " << tick.time;
      // The set-points themselves are at rest at the target from the arrival on.
      EXPECT_EQ(ticks[at_arrival].out.current.depth, tick.target);
      EXPECT_EQ(ticks[at_arrival].out.current.velocity, 0.0);
    }
  }
  EXPECT_EQ(replans, static_cast<int>(targets.size()));
  EXPECT_NEAR(ticks.back().plant.depth, 2.0, 1e-6);
}

// Set-point continuity: depth and velocity move by at most what one tick of the plan's speed and
// acceleration allow, across re-plans too (from the set-point, to rounding; from the measured state,
// up to the tracking error at the jump); acceleration and thrust only jump between the designed bounds.
TEST(OnlinePlanner, SetPointsAreContinuousWherePhysicsRequires) {
  for (const auto from : {OnlinePlanner::ReplanFrom::SetPoint, OnlinePlanner::ReplanFrom::Measured}) {
    const Loop loop{remus().model(), remus_constraints(0.35), {1e-3, from}};
    const std::vector<std::pair<double, double>> targets = {
        {0.0, 5.0}, {2.0, 1.0}, {4.5, 8.0}, {6.0, 8.5}, {11.0, 3.0}};
    const std::vector<Loop::Tick> ticks = loop.run({0.0, 0.0}, targets, 30.0);
    const double T = loop.config.period;
    const double a_max = (30.0 + 30.0) / loop.model.inertia;  // bound of |z''| under these thrusts
    double max_tracking = 0;
    for (const Loop::Tick& t : ticks) {
      max_tracking = std::max(max_tracking, std::abs(t.out.current.depth - t.plant.depth));
    }
    EXPECT_LT(max_tracking, 2e-3);
    for (std::size_t i = 1; i < ticks.size(); ++i) {
      const Sample& a = ticks[i - 1].out.setpoint;
      const Sample& b = ticks[i].out.setpoint;
      const double slack = from == OnlinePlanner::ReplanFrom::SetPoint || !ticks[i].out.replanned
                               ? 1e-12
                               : std::abs(ticks[i].out.current.depth - ticks[i - 1].out.setpoint.depth) + 1e-12;
      // A plan from a measured state a little above the limit starts there (and brakes to the limit).
      const double speed = std::max({0.35, std::abs(ticks[i].out.current.velocity), std::abs(a.velocity)});
      EXPECT_LE(std::abs(b.depth - a.depth), speed * T + slack) << b.time;
      EXPECT_LE(std::abs(b.velocity), speed + 1e-12) << b.time;
      const double velocity_slack =
          from == OnlinePlanner::ReplanFrom::SetPoint || !ticks[i].out.replanned
              ? 1e-12
              : std::abs(ticks[i].out.current.velocity - ticks[i - 1].out.setpoint.velocity) + 1e-12;
      EXPECT_LE(std::abs(b.velocity - a.velocity), a_max * T + velocity_slack) << b.time;
      EXPECT_GE(b.thrust, -30.0 - 1e-9);
      EXPECT_LE(b.thrust, 30.0 + 1e-9);
      // The set-point for t_k given at tick k-1 is the state the plan has at t_k.
      if (!ticks[i].out.replanned) {
        EXPECT_EQ(ticks[i].out.current.depth, a.depth) << b.time;
        EXPECT_EQ(ticks[i].out.current.velocity, a.velocity) << b.time;
      } else if (from == OnlinePlanner::ReplanFrom::SetPoint) {
        EXPECT_NEAR(ticks[i].out.current.depth, a.depth, 1e-12) << b.time;
        EXPECT_NEAR(ticks[i].out.current.velocity, a.velocity, 1e-12) << b.time;
      }
    }
  }
}

// A seeded family of vehicles and random target sequences: every set-point is finite, within the
// designed bounds and, without a re-plan, exactly the plan's value at its time.
TEST(OnlinePlanner, RandomVehiclesAndTargetsStayWithinTheDesign) {
  test::Family family(1414);
  for (int c = 0; c < 40; ++c) {
    const test::Case k = family.any();
    OnlinePlanner planner(k.model, k.constraints, {family.log_uniform(1e-4, 0.1), OnlinePlanner::ReplanFrom::SetPoint});
    ASSERT_EQ(planner.status(), ReturnCode::Ok);
    double target = k.target;
    State measured = k.start;
    for (int i = 0; i < 2000; ++i) {
      if (family.coin(0.01)) target = std::clamp(target + family.distance(), -kValidRange.depth, kValidRange.depth);
      const OnlinePlanner::Output out = planner.update(measured, target);
      ASSERT_TRUE(out.ok()) << c << " " << i;
      const Sample& s = out.setpoint;
      ASSERT_TRUE(std::isfinite(s.depth) && std::isfinite(s.velocity) && std::isfinite(s.acceleration));
      const double scale = std::max(
          {std::abs(k.constraints.thrust.min), std::abs(k.constraints.thrust.max), std::abs(k.model.net_buoyancy)});
      EXPECT_GE(s.thrust, k.constraints.thrust.min - 1e-9 * scale);
      EXPECT_LE(s.thrust, k.constraints.thrust.max + 1e-9 * scale);
      const Sample again = planner.plan().at(s.time - planner.plan_start());
      EXPECT_EQ(again.depth, s.depth);
      EXPECT_EQ(again.velocity, s.velocity);
      measured = {s.depth, s.velocity};
    }
  }
}

TEST(OnlinePlanner, UpdatesNeverAllocate) {
  OnlinePlanner planner(remus().model(), remus_constraints(0.4));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> depth(0.0, 100.0);
  State x{0, 0};
  double target = 10;
  planner.update(x, target);
  test::count_allocations(true);
  for (int i = 0; i < 100000; ++i) {
    if (i % 97 == 0) target = depth(rng);
    if (i % 1000 == 0) planner.set_constraints(remus_constraints(i % 2000 == 0 ? 0.3 : kInfinity));
    const OnlinePlanner::Output out = planner.update(x, target);
    x = {out.setpoint.depth, out.setpoint.velocity};
  }
  test::count_allocations(false);
  EXPECT_EQ(test::allocations(), 0);
  // The counter counts: a vector allocates.
  test::count_allocations(true);
  std::vector<double> v(3);
  test::count_allocations(false);
  EXPECT_EQ(test::allocations(), 1);
}

// update() plans into the spare of two plans and swaps them on success: after replans one after the
// other and a refusal between them, the plan followed is always the last accepted one, equal to the
// planner's own plan from the same state.
TEST(OnlinePlanner, TheLastAcceptedPlanIsFollowedThroughReplansAndRefusals) {
  const TimeOptimalPlanner offline(remus().model(), remus_constraints());
  OnlinePlanner planner(remus().model(), remus_constraints());
  State at{0, 0};
  for (const double target : {5.0, 8.0, std::nan(""), 2.0, 3 * kValidRange.depth, 6.0}) {
    const double followed = planner.plan().target_depth();
    const OnlinePlanner::Output out = planner.update(at, target);
    if (std::isfinite(target) && target < kValidRange.depth) {
      ASSERT_TRUE(out.replanned) << target;
      const Plan expected = offline.plan(at, target).plan;
      EXPECT_EQ(planner.plan().target_depth(), target);
      EXPECT_EQ(planner.plan().duration(), expected.duration());
      EXPECT_EQ(out.setpoint.depth, expected.at(planner.config().period).depth);
    } else {
      EXPECT_FALSE(out.replanned) << target;
      EXPECT_EQ(planner.plan().target_depth(), followed);
    }
    at = {out.setpoint.depth, out.setpoint.velocity};
  }
}

TEST(OnlinePlanner, RefusalsKeepTheLoopGoing) {
  OnlinePlanner planner(remus().model(), remus_constraints());
  const OnlinePlanner::Output first = planner.update({0, 0}, 5.0);
  ASSERT_TRUE(first.ok());
  // A NaN target or one beyond the valid range: the code, and the old plan goes on.
  const OnlinePlanner::Output nan = planner.update({first.setpoint.depth, first.setpoint.velocity}, std::nan(""));
  EXPECT_EQ(nan.code, ReturnCode::NonFiniteInput);
  EXPECT_FALSE(nan.replanned);
  EXPECT_EQ(nan.setpoint.depth, planner.plan().at(2e-3).depth);
  const OnlinePlanner::Output far = planner.update({0, 0}, 3 * kValidRange.depth);
  EXPECT_EQ(far.code, ReturnCode::DepthOutOfRange);
  EXPECT_EQ(planner.plan().target_depth(), 5.0);
  // Inverted bounds are refused and the constraints kept; valid new ones re-plan at the next tick.
  Constraints bad = remus_constraints();
  bad.thrust = {30, -30};
  EXPECT_EQ(planner.set_constraints(bad), ReturnCode::ThrustBoundsInverted);
  EXPECT_EQ(planner.constraints().thrust.max, 30.0);
  EXPECT_FALSE(planner.update({0, 0}, 5.0).replanned);
  EXPECT_EQ(planner.set_constraints(remus_constraints(0.2)), ReturnCode::Ok);
  const OnlinePlanner::Output slower = planner.update({far.setpoint.depth, far.setpoint.velocity}, 5.0);
  EXPECT_TRUE(slower.replanned);
  EXPECT_EQ(planner.plan().speed_limit(), 0.2);
  // Before any plan, a refused request holds the given depth at rest with u = N.
  OnlinePlanner fresh(remus().model(), remus_constraints());
  const OnlinePlanner::Output held = fresh.update({3.0, 0.0}, std::nan(""));
  EXPECT_EQ(held.code, ReturnCode::NonFiniteInput);
  EXPECT_EQ(held.setpoint.depth, 3.0);
  EXPECT_EQ(held.setpoint.thrust, remus().model().net_buoyancy);
  // A period the simulator would refuse as a controller rate, and a bad model.
  EXPECT_EQ(OnlinePlanner(remus().model(), remus_constraints(), {1e-6, OnlinePlanner::ReplanFrom::Measured}).status(),
            ReturnCode::ControllerRateOutOfRange);
  EXPECT_EQ(OnlinePlanner(remus().model(), remus_constraints(), {0.0, OnlinePlanner::ReplanFrom::Measured}).status(),
            ReturnCode::ControllerRateOutOfRange);
  OnlinePlanner broken(HeaveModel{-1, 1, 0}, remus_constraints());
  EXPECT_EQ(broken.status(), ReturnCode::InertiaOutOfRange);
  EXPECT_EQ(broken.update({0, 0}, 1.0).code, ReturnCode::InertiaOutOfRange);
}

TEST(OnlinePlanner, ResetStartsTheClockAndThePlanOver) {
  OnlinePlanner planner(remus().model(), remus_constraints(), {0.01, OnlinePlanner::ReplanFrom::Measured});
  for (int i = 0; i < 50; ++i) planner.update({0, 0}, 5.0);
  EXPECT_EQ(planner.tick(), 50);
  planner.reset();
  const OnlinePlanner::Output out = planner.update({2.0, 0.0}, 5.0);  // same target, but no plan after reset
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.setpoint.time, 0.01);
  EXPECT_EQ(planner.plan().start().depth, 2.0);
}

}  // namespace
}  // namespace heave
