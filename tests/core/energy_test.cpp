// Energy in watt-hours (heave/power.hpp) and the energy objective (heave/least_energy.hpp) against
// independent computations: a power table interpolated here, the plant replayed by RK4, and a brute-force
// scan over speed limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "families.hpp"
#include "heave/least_energy.hpp"
#include "heave/power.hpp"
#include "heave/schedule.hpp"
#include "heave/simulation.hpp"
#include "plant.hpp"

namespace heave {
namespace {

const HeaveModel kRemus{65.979, 131.0, 7.0};

PowerModel table_model(double hotel) {
  PowerModel p;
  p.hotel = hotel;
  p.kind = PowerModel::Thrusters::Table;
  // An asymmetric thruster: reverse thrust costs more.
  p.table = {{-40, 420}, {-20, 160}, {-5, 22}, {0, 0}, {5, 15}, {20, 110}, {40, 300}};
  return p;
}

// Piecewise-linear interpolation written independently of the library's.
double table_power(const std::vector<PowerPoint>& t, double u) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (u <= t[i].thrust)
      return t[i - 1].power + (u - t[i - 1].thrust) * (t[i].power - t[i - 1].power) / (t[i].thrust - t[i - 1].thrust);
  }
  return t.back().power;
}

TEST(Power, MomentumTheoryIsTheIdealDiskFormula) {
  PowerModel p;
  p.hotel = 0;
  p.disk_area = 0.01;
  p.efficiency = 0.5;
  // P = |u|^1.5 / (eta sqrt(2 rho A)) = 1000 / (0.5 sqrt(20.5)) at 100 N.
  EXPECT_NEAR(p.thruster_power(100), 1000.0 / (0.5 * std::sqrt(20.5)), 1e-9);
  EXPECT_EQ(p.thruster_power(-100), p.thruster_power(100));
  EXPECT_EQ(p.thruster_power(0), 0.0);
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::Ok);
  p.efficiency = 1.5;
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
  p.efficiency = 0.5;
  p.disk_area = kValidRange.disk_area * 1.5;
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
  p.disk_area = 0.01;
  p.water_density = kValidRange.water_density * 1.5;
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
}

TEST(Power, TablesAreValidatedAndMustCoverTheRange) {
  PowerModel p = table_model(40);
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::Ok);
  EXPECT_EQ(p.validate({-30, 50}), ReturnCode::PowerTableTooNarrow);
  p.table[2].thrust = -25;  // not increasing
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
  p = table_model(40);
  p.table[1].power = -1;
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
  p = table_model(-1);
  EXPECT_EQ(p.validate({-30, 30}), ReturnCode::PowerModelInvalid);
  for (double u = -40; u <= 40; u += 0.37) EXPECT_NEAR(p.thruster_power(u), table_power(p.table, u), 1e-9) << u;
}

TEST(Power, PlanEnergyIsTheIntegralOfPowerAlongAnRk4Replay) {
  const PowerModel p = table_model(35);
  test::Family f(1502);
  for (int i = 0; i < 40; ++i) {
    const HeaveModel m = kRemus;
    const State start{f.uniform(0, 10), f.uniform(-0.5, 0.5)};
    const double target = f.uniform(-5, 30);
    const PlanResult r = TimeOptimalPlanner(m, Constraints{{-30, 30}, f.coin() ? 0.3 : kInfinity}).plan(start, target);
    ASSERT_TRUE(r.ok());
    // The replay's own clock and thrust: energy = sum of (hotel + P(u)) over its steps.
    double joules = 0, t_prev = 0;
    for (const Phase& ph : r.plan.phases()) {
      const double u = ph.thrust;
      test::integrate(m, ph.start, u, ph.end_time - ph.start_time, 1e-3, [&](double tau, const State&) {
        joules += (35 + table_power(p.table, u)) * (ph.start_time + tau - t_prev);
        t_prev = ph.start_time + tau;
      });
    }
    EXPECT_NEAR(energy_wh(p, r.plan), joules / 3600.0, 1e-9 * (1 + joules / 3600.0)) << i;
  }
}

TEST(Power, ScheduleEnergyAddsTheDwellsAtHoverPower) {
  const PowerModel p = table_model(40);
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const Leg legs[] = {{10.0, 30.0}, {2.0, 5.0}};
  const Schedule s = plan_schedule(planner, {0, 0}, legs).schedule;
  const double hover = 40 + table_power(p.table, 7.0);  // u = N = 7 N
  double expected = 0;
  for (const ScheduledLeg& leg : s.legs()) expected += energy_wh(p, leg.plan) + hover * leg.dwell / 3600.0;
  EXPECT_NEAR(energy_wh(p, s), expected, 1e-12 * expected);
}

// The least energy over speed limits by brute force: every limit of a fine log grid.
double brute_force_energy(const HeaveModel& m, const ThrustLimits& t, const PowerModel& p, const State& s,
                          double target, double v_lo, double v_hi, double deadline) {
  double best = kInfinity;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double v = std::exp(std::log(v_lo) + (std::log(v_hi) - std::log(v_lo)) * i / n);
    const PlanResult r = TimeOptimalPlanner(m, Constraints{t, v}).plan(s, target);
    if (!r.ok() || r.plan.duration() > deadline) continue;
    best = std::min(best, energy_wh(p, r.plan));
  }
  const PlanResult fastest = TimeOptimalPlanner(m, Constraints{t}).plan(s, target);
  if (fastest.plan.duration() <= deadline) best = std::min(best, energy_wh(p, fastest.plan));
  return best;
}

// A momentum-theory power model of the seeded family: hotel 1 to 500 W, disk 0.002 to 0.2 m^2 (both
// log-uniform), efficiency 0.2 to 0.8 (in that order of draws).
PowerModel random_momentum_power(test::Family& f) {
  PowerModel p;
  p.hotel = f.log_uniform(1, 500);
  p.disk_area = f.log_uniform(0.002, 0.2);
  p.efficiency = f.uniform(0.2, 0.8);
  return p;
}

TEST(LeastEnergy, BruteForceOverSpeedLimitsFindsNothingBetter) {
  test::Family f(1503);
  int interior = 0;
  for (int i = 0; i < 24; ++i) {
    const HeaveModel m = f.vehicle();
    const ThrustLimits t = f.thrust(m);
    const PowerModel p = random_momentum_power(f);
    const State start{0, 0};
    const double target = (f.coin() ? 1 : -1) * f.log_uniform(0.5, 300);
    const TimeOptimalPlanner planner(m, Constraints{t});
    const LeastEnergyResult r = plan_least_energy(planner, p, start, target);
    ASSERT_TRUE(r.ok());
    EXPECT_LE(r.energy_wh, r.time_optimal_energy_wh);
    EXPECT_NEAR(r.energy_wh, energy_wh(p, r.plan), 1e-12 * r.energy_wh);
    const double peak = r.time_optimal.peak_speed();
    const double brute = brute_force_energy(m, t, p, start, target, peak * 1e-4, peak, kInfinity);
    EXPECT_LE(r.energy_wh, brute * (1 + 1e-9)) << i;
    if (r.plan.peak_speed() < 0.999 * peak) ++interior;
  }
  EXPECT_GT(interior, 5);  // the family has interior optima: the hotel load makes slow cruising costly
}

TEST(LeastEnergy, WithADeadlineItArrivesInTimeAndBruteForceFindsNothingBetter) {
  PowerModel p;
  p.hotel = 5;  // a small hotel load: the slowest plan that still arrives is the cheapest
  p.disk_area = 0.01;
  p.efficiency = 0.5;
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  const double t_min = planner.plan({0, 0}, 20).plan.duration();
  for (const double slack : {1.0, 1.1, 1.5, 3.0}) {
    const double deadline = t_min * slack;
    const LeastEnergyResult r = plan_least_energy(planner, p, {0, 0}, 20, deadline);
    ASSERT_TRUE(r.ok());
    EXPECT_LE(r.plan.duration(), deadline * (1 + 1e-12));
    const double brute = brute_force_energy(kRemus, {-30, 30}, p, {0, 0}, 20, 1e-3, 1.0, deadline);
    EXPECT_LE(r.energy_wh, brute * (1 + 1e-9)) << slack;
  }
  EXPECT_EQ(plan_least_energy(planner, p, {0, 0}, 20, 0.5 * t_min).code, ReturnCode::DeadlineTooShort);
}

// The family with partial thrusts (least_energy.hpp): a brute force over the accelerate and brake
// thrusts and the cruise speed (the planner's plans on a log grid of each) finds nothing lower, and on a
// short move a gentle brake beats the designed thrust's family clearly.
constexpr double kMinThrustFraction = 0.01;  // least_energy.cpp's lower bound on the thrust fractions

double brute_force_partial(const HeaveModel& m, const ThrustLimits& t, const PowerModel& p, const State& s,
                           double target) {
  double best = kInfinity;
  const double n = m.net_buoyancy;
  for (int i = 0; i <= 14; ++i) {
    for (int j = 0; j <= 14; ++j) {
      const double x_lo = std::pow(kMinThrustFraction, i / 14.0), x_hi = std::pow(kMinThrustFraction, j / 14.0);
      const ThrustLimits r{n - x_lo * (n - t.min), n + x_hi * (t.max - n)};
      const PlanResult fastest = TimeOptimalPlanner(m, Constraints{r}).plan(s, target);
      if (!fastest.ok()) continue;
      best = std::min(best, energy_wh(p, fastest.plan));
      const double peak = fastest.plan.peak_speed();
      for (int k = 0; k <= 300; ++k) {
        const PlanResult q = TimeOptimalPlanner(m, Constraints{r, peak * std::pow(1e-3, k / 300.0)}).plan(s, target);
        if (q.ok()) best = std::min(best, energy_wh(p, q.plan));
      }
    }
  }
  return best;
}

TEST(LeastEnergy, PartialThrustsBruteForceFindsNothingBetter) {
  PowerModel p;
  p.hotel = 40;
  p.disk_area = 0.01;
  p.efficiency = 0.5;
  const TimeOptimalPlanner planner(kRemus, Constraints{{-30, 30}});
  for (const double target : {2.0, 10.0, -6.0}) {
    const LeastEnergyResult r = plan_least_energy(planner, p, {0, 0}, target);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(r.energy_wh, energy_wh(p, r.plan), 1e-12 * r.energy_wh);
    for (const Phase& ph : r.plan.phases()) {
      EXPECT_GE(ph.thrust, -30.0 - 1e-12);
      EXPECT_LE(ph.thrust, 30.0 + 1e-12);
    }
    EXPECT_LE(r.energy_wh, brute_force_partial(kRemus, {-30, 30}, p, {0, 0}, target) * (1 + 1e-9)) << target;
  }
  // A 2 m dive: braking gently (buoyancy and drag brake for free) saves more than 2 % against the designed
  // thrusts' best cruise speed.
  const LeastEnergyResult r = plan_least_energy(planner, p, {0, 0}, 2.0);
  const double designed =
      brute_force_energy(kRemus, {-30, 30}, p, {0, 0}, 2.0, 1e-3, r.time_optimal.peak_speed(), kInfinity);
  EXPECT_LT(r.energy_wh, 0.98 * designed);
  EXPECT_GT(r.plan.phases().back().thrust, -30.0 + 1.0);  // the brake is gentler than the designed -30 N
}

// Coasting (heave-model.md section 12): the least-energy plan may accelerate in two constant thrusts and
// coast at a constant thrust between its cruise and its brake. Such plans are checked against the plant replayed by RK4
// under their phases' thrusts and times only, their energy against the test's own sum over the phases, and (below) a
// brute force over the coast's parameters computed by quadrature here.
double momentum_power(const PowerModel& p, double u) {
  return p.hotel + std::pow(std::abs(u), 1.5) / (p.efficiency * std::sqrt(2.0 * p.water_density * p.disk_area));
}

TEST(LeastEnergy, CoastingPlansArriveAtRestOnAnRk4ReplayOfTheirThrusts) {
  test::Family f(1504);
  int coasting = 0;
  for (int i = 0; i < 24; ++i) {
    const HeaveModel m = f.vehicle();
    const ThrustLimits t = f.thrust(m);
    const PowerModel p = random_momentum_power(f);
    const double target = (f.coin() ? 1 : -1) * f.log_uniform(0.5, 100);
    const LeastEnergyResult r = plan_least_energy(TimeOptimalPlanner(m, Constraints{t}), p, {0, 0}, target);
    ASSERT_TRUE(r.ok());
    EXPECT_LE(r.energy_wh, r.time_optimal_energy_wh);
    double joules = 0;
    bool coast = false;
    for (const Phase& ph : r.plan.phases()) {
      joules += momentum_power(p, ph.thrust) * (ph.end_time - ph.start_time);
      EXPECT_GE(ph.thrust, t.min - 1e-9 * std::abs(t.min)) << i;
      EXPECT_LE(ph.thrust, t.max + 1e-9 * std::abs(t.max)) << i;
      coast = coast || ph.kind == PhaseKind::Coast;
    }
    EXPECT_NEAR(r.energy_wh, joules / 3600.0, 1e-12 * r.energy_wh) << i;
    if (!coast) continue;
    ++coasting;
    EXPECT_EQ(r.plan.kind(), PlanKind::AccelerateCruiseCoastBrake) << i;
    EXPECT_EQ(name(PhaseKind::Coast), "coast");
    // A step small against every phase's time constant (a short phase gets its own smaller steps).
    double step = 1e-2 * r.plan.duration();
    for (const Phase& ph : r.plan.phases()) {
      if (ph.arc.rate > 0) step = std::min(step, 2e-3 / ph.arc.rate);
    }
    const State end = test::replay(r.plan, step);
    const double scale = std::abs(target);
    EXPECT_NEAR(end.depth, target, 1e-6 * scale) << i;
    EXPECT_NEAR(end.velocity, 0.0, 1e-6 * r.plan.peak_speed()) << i;
    // The coast slows the travel: its end speed is below its start speed, above the brake's end.
    for (const Phase& ph : r.plan.phases()) {
      if (ph.kind != PhaseKind::Coast) continue;
      EXPECT_LT(std::abs(ph.end.velocity), std::abs(ph.start.velocity)) << i;
      EXPECT_GT(std::abs(ph.end.velocity), 0.0) << i;
    }
  }
  EXPECT_GT(coasting, 8);  // measured 12 of the 24 least-energy plans coast
}

// The coasting plan's energy by quadrature in the speed w (dt = a dw / F(w), dy = a w dw / F(w) with
// F the net force along the motion), written independently of arc.hpp; kInfinity when the shape cannot
// make the move.
// u_0 up to v_m first (a boost; v_m = 0: none).
double quadrature_coast_energy(const HeaveModel& m, const PowerModel& p, double distance, double u_0, double v_m,
                               double u_a, double v, double u_c, double w, double u_b) {
  const double n = m.net_buoyancy, a = m.inertia, b = m.drag;
  struct Leg {
    double time = 0, length = 0;
    bool ok = true;
  };
  // From w0 to w1 under thrust u (descent, sign +1): Simpson's rule on 1000 intervals of tau in [0, 1],
  // w = w0 + (w1 - w0) (1 - (1 - tau)^4), a mesh graded towards w1, where a push that ends near its
  // terminal speed has 1/F nearly singular.
  const auto leg = [&](double u, double w0, double w1) {
    Leg out;
    if (w0 == w1) return out;
    const int k = 1000;
    for (int j = 0; j <= k; ++j) {
      const double tau = static_cast<double>(j) / k, rest = 1 - tau;
      const double ww = w0 + (w1 - w0) * (1 - rest * rest * rest * rest);
      const double dw = 4 * (w1 - w0) * rest * rest * rest;  // dw / dtau
      const double force = (u - n) - b * ww * ww;
      if (force == 0 || (force > 0) != (w1 > w0)) {
        out.ok = false;
        return out;
      }
      const double c = (j == 0 || j == k) ? 1 : (j % 2 ? 4 : 2);
      out.time += c * a / force * dw / (3.0 * k);
      out.length += c * a * ww / force * dw / (3.0 * k);
    }
    return out;
  };
  if (!(v_m < v)) return kInfinity;
  const Leg boost = leg(u_0, 0, v_m), acc = leg(u_a, v_m, v), coast = leg(u_c, v, w), brake = leg(u_b, w, 0);
  if (!boost.ok || !acc.ok || !coast.ok || !brake.ok) return kInfinity;
  const double cruise = distance - boost.length - acc.length - coast.length - brake.length;
  if (cruise < 0) return kInfinity;
  return (momentum_power(p, u_0) * boost.time + momentum_power(p, u_a) * acc.time +
          momentum_power(p, n + b * v * v) * cruise / v + momentum_power(p, u_c) * coast.time +
          momentum_power(p, u_b) * brake.time) /
         3600.0;
}

TEST(LeastEnergy, BruteForceOverCoastsFindsNothingBetter) {
  // Dives of the table's vehicles (heave-model.md section 12, "Against the numerical optimum"): a grid
  // over the coast's thrust and end speed and the brake's thrust (and the cruise speed) around the
  // answer, and one over the two accelerations, by the quadrature above, finds nothing lower than the
  // answer by more than 0.1 %; the answer's own energy by quadrature is its exact energy to 1e-6.
  struct Case {
    HeaveModel m;
    ThrustLimits t;
    double hotel, area, efficiency, target;
  };
  const Case cases[] = {{kRemus, {-30, 30}, 40, 0.01, 0.5, 2.0},
                        {kRemus, {-30, 30}, 40, 0.01, 0.5, 10.0},
                        {{150, 120, 10}, {-70, 110}, 60, 0.03, 0.6, 5.0},
                        {{1500, 900, -40}, {-800, 800}, 500, 0.2, 0.4, 20.0}};
  for (const Case& c : cases) {
    PowerModel p;
    p.hotel = c.hotel, p.disk_area = c.area, p.efficiency = c.efficiency;
    const LeastEnergyResult r = plan_least_energy(TimeOptimalPlanner(c.m, Constraints{c.t}), p, {0, 0}, c.target);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.plan.kind(), PlanKind::AccelerateCruiseCoastBrake) << c.target;
    const auto all = r.plan.phases();
    ASSERT_GE(all.size(), 4u);
    ASSERT_LE(all.size(), 5u);
    const bool boosted = all.size() == 5;  // two accelerate phases
    const auto ph = all.subspan(boosted ? 1 : 0);
    const double u_0 = all[0].thrust, v_m = boosted ? all[0].end.velocity : 0.0;
    const double u_a = ph[0].thrust, v = ph[1].start.velocity;
    // The answer itself by quadrature: the same energy to the quadrature's error.
    const double self =
        quadrature_coast_energy(c.m, p, c.target, u_0, v_m, u_a, v, ph[2].thrust, ph[2].end.velocity, ph[3].thrust);
    EXPECT_NEAR(self, r.energy_wh, 1e-6 * r.energy_wh) << c.target;
    double best = kInfinity;
    const double n = c.m.net_buoyancy;
    for (int iv = -4; iv <= 4; ++iv) {
      const double vv = v * (1 + 0.01 * iv);
      for (int ic = 0; ic <= 20; ++ic) {
        const double u_c = c.t.min + (n + c.m.drag * vv * vv - c.t.min) * (ic + 0.5) / 21;
        for (int iw = 1; iw <= 20; ++iw) {
          for (int ib = 0; ib <= 10; ++ib) {
            const double u_b = n - (n - c.t.min) * std::pow(kMinThrustFraction, ib / 10.0);
            best =
                std::min(best, quadrature_coast_energy(c.m, p, c.target, u_0, v_m, u_a, vv, u_c, vv * iw / 21.0, u_b));
          }
        }
      }
    }
    // The accelerations: a grid over the boost's thrust and end speed and the second thrust (the rest
    // as answered).
    for (int i0 = 0; i0 <= 10; ++i0) {
      for (int im = 0; im <= 20; ++im) {
        for (int ia = 1; ia <= 20; ++ia) {
          const double f_a = c.m.drag * v * v + (c.t.max - n - c.m.drag * v * v) * ia / 21.0;
          const double f_0 = f_a + (c.t.max - n - f_a) * i0 / 10.0;
          best = std::min(best, quadrature_coast_energy(c.m, p, c.target, n + f_0, v * im / 21.0, n + f_a, v,
                                                        ph[2].thrust, ph[2].end.velocity, ph[3].thrust));
        }
      }
    }
    // The coasting search is local (least_energy.cpp): the grids may find a little lower, measured at
    // most 1.8e-4 of the energy (the ROV's 20 m dive); more than 1e-3 would be a search that lost its way.
    EXPECT_LE(r.energy_wh, best * (1 + 1e-3)) << c.target;
  }
}

TEST(LeastEnergy, TheCruiseOptimumMatchesTheClosedForm) {
  // N = 0, momentum theory: the cruise costs (h + c (b v^2)^1.5) D / v per metre... minimised at
  // v* = (h / (2 c b^1.5))^(1/3), c = 1/(eta sqrt(2 rho A)); on a long move the optimum tends to it.
  const HeaveModel m{65.979, 131.0, 0.0};
  PowerModel p;
  p.hotel = 20;
  p.disk_area = 0.01;
  p.efficiency = 0.5;
  const double c = 1.0 / (p.efficiency * std::sqrt(2 * p.water_density * p.disk_area));
  const double v_star = std::cbrt(p.hotel / (2 * c * std::pow(m.drag, 1.5)));
  const LeastEnergyResult r = plan_least_energy(TimeOptimalPlanner(m, Constraints{{-30, 30}}), p, {0, 0}, 5000);
  ASSERT_TRUE(r.ok());
  // It cruises (and may coast before its brake).
  EXPECT_TRUE(r.plan.kind() == PlanKind::AccelerateCruiseBrake ||
              r.plan.kind() == PlanKind::AccelerateCruiseCoastBrake);
  EXPECT_NEAR(r.plan.speed_limit(), v_star, 1e-2 * v_star);
}

TEST(SimulationEnergy, IntegratesTheAppliedThrustsPower) {
  const PowerModel p = table_model(40);
  const Plan plan = TimeOptimalPlanner(kRemus, Constraints{{-20, 20}}).plan({0, 0}, 5).plan;
  SimulationConfig c;
  c.plant = kRemus;
  c.nominal = kRemus;
  c.actuator = {-40, 40, 0.2, 0};  // a lagged thruster: the applied thrust is smooth
  c.series_points = 20000;
  c.power = p;
  const SimulationResult r = simulate(Reference(plan), c);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.metrics.energy_wh.has_value());
  // Trapezoids over the recorded series of the applied thrust, with the test's own interpolation.
  const TimeSeries& s = r.series;
  double joules = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s.time[i] - s.time[i - 1];
    joules += 0.5 * dt * (table_power(p.table, s.thrust_applied[i]) + table_power(p.table, s.thrust_applied[i - 1]));
  }
  joules += 40 * s.time.back();
  EXPECT_NEAR(*r.metrics.energy_wh, joules / 3600.0, 2e-3 * joules / 3600.0);
  // Without a power model there is no energy.
  c.power.reset();
  EXPECT_FALSE(simulate(Reference(plan), c).metrics.energy_wh.has_value());
}

}  // namespace
}  // namespace heave
