#include "heave/least_energy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heave {
namespace {

// The search over thrust ranges (least_energy.hpp): a kThrustGridPoints^2 grid of the fractions of the
// designed net forces in [kMinThrustFraction, 1], each point with a speed search of kEnergyCoarseScanPoints.
constexpr int kEnergyCoarseScanPoints = 64;
constexpr int kThrustGridPoints = 8;
constexpr double kMinThrustFraction = 0.01;
constexpr double kGolden = 0.6180339887498949;  // (sqrt(5) - 1) / 2

// The least energy over cruise speeds of the plans of one thrust range: E(v) of
// TimeOptimalPlanner(model, {thrust, v}).plan(start, target) for v in [v_lo, v_hi] (heave-model.md
// section 12), scanned at `points` speeds in log v and refined by golden sections around every local
// minimum of the scan; the range's fastest plan is a candidate too. energy is kInfinity when no plan
// of this range arrives by the deadline.
struct SpeedSearch {
  double energy = kInfinity;
  double speed = kInfinity;  // the limit of the best plan (kInfinity: the range's fastest plan)
  bool fastest = false;      // whether the best plan is the range's fastest
};

SpeedSearch least_over_speed(const HeaveModel& model, const ThrustLimits& thrust, double max_speed,
                             const PowerModel& power, const State& start, double target,
                             std::optional<double> deadline, int points) {
  SpeedSearch out;
  const TimeOptimalPlanner planner(model, Constraints{thrust, max_speed});
  const PlanResult fastest = planner.plan(start, target);
  if (!fastest.ok()) return out;
  if (!deadline || fastest.plan.duration() <= *deadline) {
    out.energy = energy_wh(power, fastest.plan);
    out.fastest = true;
  }
  if (fastest.plan.kind() == PlanKind::AtTarget) return out;
  const auto limited = [&](double v) { return TimeOptimalPlanner(model, Constraints{thrust, v}).plan(start, target); };
  const double v_hi = std::min(max_speed, fastest.plan.peak_speed());
  double v_lo;
  if (deadline) {
    const PlanResult by = planner.plan_arrive_by(start, target, *deadline);
    if (!by.ok() || !std::isfinite(by.plan.speed_limit()) || by.plan.duration() <= fastest.plan.duration()) return out;
    v_lo = by.plan.speed_limit();
  } else {
    // The lowest limit whose plan lasts at most the valid duration: halve until it does not.
    v_lo = v_hi;
    for (int i = 0; i < 200; ++i) {
      if (!limited(0.5 * v_lo).ok()) break;
      v_lo *= 0.5;
      if (v_lo < 1e-9 * v_hi) break;
    }
  }
  if (!(v_lo < v_hi)) return out;
  const auto energy_at = [&](double v) {
    const PlanResult r = limited(v);
    return r.ok() ? energy_wh(power, r.plan) : kInfinity;
  };
  const auto offer = [&](double v, double e) {
    if (e < out.energy) out = {e, v, false};
  };
  const double lo = std::log(v_lo), hi = std::log(v_hi);
  std::vector<double> speeds(static_cast<std::size_t>(points)), scanned(speeds.size());
  for (int i = 0; i < points; ++i) {
    const auto k = static_cast<std::size_t>(i);
    speeds[k] = i == 0 ? v_lo : i + 1 == points ? v_hi : std::exp(lo + (hi - lo) * i / (points - 1));
    scanned[k] = energy_at(speeds[k]);
    offer(speeds[k], scanned[k]);
  }
  // E(v) has a kink where the cruise appears and, with a table, one at each table point the cruise
  // thrust crosses: it need not be unimodal, so every local minimum of the scan is refined, once per
  // run of equal values (strict on the left): a flat E(v), e.g. a power model of zeros, is one
  // refinement, not one per scan point.
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const bool left = i == 0 || scanned[i] < scanned[i - 1];
    const bool right = i + 1 == speeds.size() || scanned[i] <= scanned[i + 1];
    if (!left || !right || !std::isfinite(scanned[i])) continue;
    double a = speeds[i == 0 ? 0 : i - 1];
    double b = speeds[std::min(speeds.size() - 1, i + 1)];
    double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
    double fc = energy_at(c), fd = energy_at(d);
    for (int k = 0; k < 200 && (b - a) > 1e-12 * b; ++k) {
      if (fc < fd) {
        b = d, d = c, fd = fc, c = b - kGolden * (b - a), fc = energy_at(c);
      } else {
        a = c, c = d, fc = fd, d = a + kGolden * (b - a), fd = energy_at(d);
      }
    }
    offer(c, fc);
    offer(d, fd);
  }
  return out;
}

// The thrust range of fractions (x_lo, x_hi) of the designed net forces: the plan accelerates and brakes
// with N - x_lo (N - u1) and N + x_hi (u2 - N).
ThrustLimits partial(const ThrustLimits& designed, double n, double x_lo, double x_hi) {
  return {n - x_lo * (n - designed.min), n + x_hi * (designed.max - n)};
}

}  // namespace

LeastEnergyResult plan_least_energy(const TimeOptimalPlanner& planner, const PowerModel& power, const State& start,
                                    double target, std::optional<double> deadline) {
  LeastEnergyResult out;
  const PlanResult fastest = planner.plan(start, target);
  if (!fastest.ok()) {
    out.code = fastest.code;
    return out;
  }
  out.time_optimal = fastest.plan;
  out.time_optimal_energy_wh = energy_wh(power, fastest.plan);
  out.plan = fastest.plan;
  out.energy_wh = out.time_optimal_energy_wh;
  if (deadline) {
    const PlanResult by = planner.plan_arrive_by(start, target, *deadline);
    if (!by.ok()) {
      out.code = by.code;
      return out;
    }
  }
  if (fastest.plan.kind() == PlanKind::AtTarget) return out;

  const HeaveModel& model = planner.model();
  const ThrustLimits designed = planner.constraints().thrust;
  const double max_speed = planner.constraints().max_speed;
  const double n = model.net_buoyancy;
  // 1. The designed thrusts, every cruise speed (the accelerate / cruise / brake family at full thrust).
  SpeedSearch best = least_over_speed(model, designed, max_speed, power, start, target, deadline, kEnergyScanPoints);
  double best_lo = 1, best_hi = 1;
  // 2. Partial thrusts: the fractions (x_lo, x_hi) of the designed net forces in [kMinThrustFraction, 1],
  // a log grid of kThrustGridPoints^2, then golden sections in log x along each axis in turn from the
  // best point of the grid, each with the coarser speed search; the best found is searched again finely.
  const auto coarse = [&](double x_lo, double x_hi) {
    return least_over_speed(model, partial(designed, n, x_lo, x_hi), max_speed, power, start, target, deadline,
                            kEnergyCoarseScanPoints)
        .energy;
  };
  const double lx = std::log(kMinThrustFraction);
  std::vector<double> grid(kThrustGridPoints);
  for (int i = 0; i < kThrustGridPoints; ++i) grid[static_cast<std::size_t>(i)] = std::exp(lx * (1.0 - static_cast<double>(i) / (kThrustGridPoints - 1)));
  double x_lo = 1, x_hi = 1, e_best = coarse(1, 1);
  for (const double a : grid) {
    for (const double b : grid) {
      const double e = coarse(a, b);
      if (e < e_best) e_best = e, x_lo = a, x_hi = b;
    }
  }
  const double step = -lx / (kThrustGridPoints - 1);  // grid spacing in log x
  for (int round = 0; round < 3; ++round) {
    for (int axis = 0; axis < 2; ++axis) {
      double& x = axis == 0 ? x_lo : x_hi;
      const auto f = [&](double log_x) {
        const double saved = x;
        x = std::exp(log_x);
        const double e = coarse(x_lo, x_hi);
        x = saved;
        return e;
      };
      double a = std::max(lx, std::log(x) - step), b = std::min(0.0, std::log(x) + step);
      double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
      double fc = f(c), fd = f(d);
      for (int k = 0; k < 40 && (b - a) > 1e-6; ++k) {
        if (fc < fd) {
          b = d, d = c, fd = fc, c = b - kGolden * (b - a), fc = f(c);
        } else {
          a = c, c = d, fc = fd, d = a + kGolden * (b - a), fd = f(d);
        }
      }
      for (const auto& [lg, e] : {std::pair{c, fc}, std::pair{d, fd}}) {
        if (e < e_best) e_best = e, x = std::exp(lg);
      }
    }
  }
  if (x_lo != 1 || x_hi != 1) {
    const SpeedSearch fine = least_over_speed(model, partial(designed, n, x_lo, x_hi), max_speed, power, start, target,
                                              deadline, kEnergyScanPoints);
    if (fine.energy < best.energy) best = fine, best_lo = x_lo, best_hi = x_hi;
  }
  if (!std::isfinite(best.energy) || !(best.energy < out.energy_wh)) return out;
  const ThrustLimits thrust = best_lo == 1 && best_hi == 1 ? designed : partial(designed, n, best_lo, best_hi);
  const PlanResult chosen = TimeOptimalPlanner(model, Constraints{thrust, best.fastest ? max_speed : best.speed}).plan(start, target);
  if (!chosen.ok()) return out;
  out.plan = chosen.plan;
  out.energy_wh = energy_wh(power, chosen.plan);
  return out;
}

}  // namespace heave
