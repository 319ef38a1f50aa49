#include "heave/least_energy.hpp"

#include <cmath>

namespace heave {
namespace {

struct Candidate {
  double speed = kInfinity;  // the limit
  double energy = kInfinity;
};

}  // namespace

LeastEnergyResult plan_least_energy(const TimeOptimalPlanner& planner, const PowerModel& power, const State& start,
                                    double target, std::optional<double> deadline) {
  LeastEnergyResult out;
  PlanResult fastest = planner.plan(start, target);
  if (!fastest.ok()) {
    out.code = fastest.code;
    return out;
  }
  out.time_optimal = fastest.plan;
  out.time_optimal_energy_wh = energy_wh(power, fastest.plan);
  out.plan = fastest.plan;
  out.energy_wh = out.time_optimal_energy_wh;
  if (fastest.plan.kind() == PlanKind::AtTarget) return out;

  const HeaveModel& model = planner.model();
  const ThrustLimits thrust = planner.constraints().thrust;
  const auto limited = [&](double v) { return TimeOptimalPlanner(model, Constraints{thrust, v}).plan(start, target); };
  double v_hi = std::min(planner.constraints().max_speed, fastest.plan.peak_speed());
  double v_lo;
  if (deadline) {
    PlanResult by = planner.plan_arrive_by(start, target, *deadline);
    if (!by.ok()) {
      out.code = by.code;
      return out;
    }
    if (!std::isfinite(by.plan.speed_limit()) || by.plan.duration() <= fastest.plan.duration()) {
      // The deadline leaves no room (or no limit slows this move): the fastest plan it is.
      return out;
    }
    v_lo = by.plan.speed_limit();
  } else {
    // The lowest limit whose plan lasts at most the valid duration: halve until it does not.
    v_lo = v_hi;
    for (int i = 0; i < 200; ++i) {
      const PlanResult r = limited(0.5 * v_lo);
      if (!r.ok()) break;
      v_lo *= 0.5;
      if (v_lo < 1e-9 * v_hi) break;
    }
  }
  if (!(v_lo < v_hi)) return out;

  const auto energy_at = [&](double v) {
    const PlanResult r = limited(v);
    return r.ok() ? energy_wh(power, r.plan) : kInfinity;
  };
  // Scan in log v.
  const double lo = std::log(v_lo), hi = std::log(v_hi);
  Candidate best{kInfinity, out.energy_wh};
  std::vector<double> speeds(kEnergyScanPoints);
  for (int i = 0; i < kEnergyScanPoints; ++i) {
    const double v = i == 0 ? v_lo : i + 1 == kEnergyScanPoints ? v_hi
                             : std::exp(lo + (hi - lo) * i / (kEnergyScanPoints - 1));
    speeds[static_cast<std::size_t>(i)] = v;
    const double e = energy_at(v);
    if (e < best.energy) {
      best = {v, e};
    }
  }
  // Golden-section search in the bracket around every local minimum of the scan: E(v) has a kink where
  // the cruise appears (v = the peak speed of the unlimited plan) and, with a table, one at each table
  // point the cruise thrust crosses, so it need not be unimodal over the whole range.
  std::vector<double> scanned(speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) scanned[i] = energy_at(speeds[i]);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const bool left = i == 0 || scanned[i] <= scanned[i - 1];
    const bool right = i + 1 == speeds.size() || scanned[i] <= scanned[i + 1];
    if (!left || !right || !std::isfinite(scanned[i])) continue;
    double a = speeds[i == 0 ? 0 : i - 1];
    double b = speeds[std::min(speeds.size() - 1, i + 1)];
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = energy_at(c), fd = energy_at(d);
    for (int k = 0; k < 200 && (b - a) > 1e-12 * b; ++k) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - g * (b - a);
        fc = energy_at(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + g * (b - a);
        fd = energy_at(d);
      }
    }
    for (const auto& [v, e] : {std::pair{c, fc}, std::pair{d, fd}}) {
      if (e < best.energy) best = {v, e};
    }
  }
  if (std::isfinite(best.speed)) {
    out.plan = limited(best.speed).plan;
    out.energy_wh = best.energy;
  }
  return out;
}

}  // namespace heave
