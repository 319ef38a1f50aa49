#include "heave/least_energy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "coast_plan.hpp"
#include "extremum.hpp"
#include "heave/envelope.hpp"
#include "heave/limits.hpp"

namespace heave {
namespace {

// The search over thrust ranges (least_energy.hpp): a kThrustGridPoints^2 grid of the fractions of the
// designed net forces in [kMinThrustFraction, 1], each point with a speed search of kEnergyCoarseScanPoints.
constexpr int kEnergyCoarseScanPoints = 64;
constexpr int kThrustGridPoints = 8;
constexpr double kMinThrustFraction = 0.01;
// The coasting search (heave-model.md section 12, "Coasting"): kCoastRounds rounds over the five
// coordinates, each a scan of kCoastScanPoints points of its interval and a golden section around the
// best to kCoastTolerance; the rounds stop early when one lowers the energy by less than 1e-12
// relative.
constexpr int kCoastRounds = 12;
constexpr int kCoastScanPoints = 16;
constexpr double kCoastTolerance = 1e-9;
constexpr int kCoastBisections = 60;
constexpr int kCoastGridPoints = 8;
constexpr double kCoastMinGain = 1e-6;
constexpr double kCoastMinSpeedFraction = 0.25;  // v from this fraction of the family's cruise speed

// What a candidate plan costs: its energy, or kInfinity when it leaves the request's envelope (a gentle
// brake from a moving start overshoots further than the designed thrust: such a plan is not a candidate,
// so the answer stays inside whenever the time-optimal plan does; heave-model.md section 12).
struct CandidateCost {
  const PowerModel& power;
  const Envelope* envelope = nullptr;
  bool admissible(const Plan& plan) const { return !envelope || !breach(*envelope, depth_extremes(plan)); }
  double operator()(const Plan& plan) const { return admissible(plan) ? energy_wh(power, plan) : kInfinity; }
};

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
                             const CandidateCost& cost, const State& start, double target,
                             std::optional<double> deadline, int points) {
  SpeedSearch out;
  const TimeOptimalPlanner planner(model, Constraints{thrust, max_speed});
  const PlanResult fastest = planner.plan(start, target);
  if (!fastest.ok()) return out;
  if (!deadline || fastest.plan.duration() <= *deadline) {
    out.energy = cost(fastest.plan);
    out.fastest = std::isfinite(out.energy);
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
    return r.ok() ? cost(r.plan) : kInfinity;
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
    const Extremum m = golden_minimum(
        energy_at, speeds[i == 0 ? 0 : i - 1], speeds[std::min(speeds.size() - 1, i + 1)],
        [](double a, double b) { return !((b - a) > 1e-12 * b); }, 200);
    offer(m.place, m.value);
  }
  return out;
}

// The thrust range of fractions (x_lo, x_hi) of the designed net forces: the plan accelerates and brakes
// with N - x_lo (N - u1) and N + x_hi (u2 - N).
ThrustLimits partial(const ThrustLimits& designed, double n, double x_lo, double x_hi) {
  return {n - x_lo * (n - designed.min), n + x_hi * (designed.max - n)};
}

// The coasting plan of the least energy near the plan `from` (heave-model.md section 12, "Coasting"):
// a coordinate search over (y_a, ln v, y_c, kappa, ln x_b) (their definitions below) from the family's
// plan (kappa = 0: no coast). Writes into `out` when it finds less energy.
void least_by_coasting(const TimeOptimalPlanner& planner, const CandidateCost& cost, const State& start, double target,
                       std::optional<double> deadline, LeastEnergyResult& out) {
  const Plan& from = out.plan;
  const std::span<const Phase> phases = from.phases();
  if (phases.empty() || phases.front().kind == PhaseKind::Stop) return;
  const PowerModel& power = cost.power;
  const HeaveModel& m = planner.model();
  const ThrustLimits designed = planner.constraints().thrust;
  const double sign = target > start.depth ? 1.0 : -1.0;
  const double n = m.net_buoyancy;
  const double push = sign > 0 ? designed.max - n : n - designed.min;   // F+ [N]
  const double brake = sign > 0 ? n - designed.min : designed.max - n;  // F- [N]
  const double v_cap = std::min(planner.constraints().max_speed, std::sqrt(push / m.drag));
  // The family plan's cruise speed, or the speed its first phase ends at (the switch).
  const Phase& first = phases.front();
  const Phase& last = phases.back();
  const double v_from = std::min(v_cap, phases.size() == 1 ? std::abs(start.velocity) : std::abs(first.end.velocity));
  if (!(v_from > 0)) return;
  // A thrust the search reaches as N + sign x (a fraction of the designed net force) may round one ulp
  // past the designed bound (20.000000000000004 N for 20): a plan never commands outside [u1, u2].
  const auto to_thrust = [&](double along) { return std::clamp(n + sign * along, designed.min, designed.max); };
  const double lx = std::log(kMinThrustFraction);
  // The coordinates and their intervals.
  std::array<double, 7> q{}, lo{}, hi{};
  const auto fraction = [&](double thrust, double full) {
    return std::clamp(std::abs(thrust - n) / full, kMinThrustFraction, 1.0);
  };
  // The first phase takes the start speed w0 to v: from below an acceleration with f(u_a) in (b v^2, F+],
  // from above a slow-down with f(u_a) in [-F-, b v^2), as the fraction y_a of the way from b v^2.
  const double w0 = sign * start.velocity;
  const auto first_force = [&](double y, double v) {
    const double c = m.drag * v * v;
    return w0 < v ? c + y * (push - c) : c - y * (c + brake);
  };
  {
    const double c = m.drag * v_from * v_from, f = detail::along_force(m, sign, first.thrust);
    q[0] = phases.size() == 1 ? 1.0 : std::clamp(w0 < v_from ? (f - c) / (push - c) : (c - f) / (c + brake), 0.0, 1.0);
  }
  lo[0] = 0, hi[0] = 1;
  q[1] = std::log(v_from);
  lo[1] = std::log(kCoastMinSpeedFraction * v_from), hi[1] = std::log(v_cap);
  q[4] = std::log(last.kind == PhaseKind::Brake ? fraction(last.thrust, brake) : 1.0);
  lo[4] = lx, hi[4] = 0;
  // The coast slows the cruise: f(u_c) = -F- + y_c (F- + b v^2), and must be weaker than the brake
  // (f(u_c) > f(u_b)). Its initial thrust: the one of least thruster power among 0 and the table's
  // points in that range.
  const double cruise_force = m.drag * v_from * v_from;
  double coast_force = -brake, least_power = kInfinity;
  const auto consider = [&](double thrust) {
    const double f = detail::along_force(m, sign, thrust);
    if (f > -brake && f < cruise_force && f != 0 && power.thruster_power(thrust) < least_power) {
      least_power = power.thruster_power(thrust), coast_force = f;
    }
  };
  consider(0.0);
  for (const PowerPoint& p : power.table) consider(p.thrust);
  q[2] = (coast_force + brake) / (cruise_force + brake);
  lo[2] = 0, hi[2] = 1;
  // The coast's length as kappa, the share it takes of the family plan's cruise (kappa = 0: none,
  // kappa = 1: no cruise left): the end speed w solves
  //     coast(v -> w) + brake(w -> 0) = brake(v -> 0) + kappa * cruise(v)
  // by bisection (the left side grows as w falls, the coast being the weaker force), so that the
  // cruise never runs negative whatever the other coordinates.
  q[3] = 0, lo[3] = 0, hi[3] = 1;
  // The boost: f(u_0) = b v^2 + y_0 (F+ - b v^2) (as y_a) from w0 to v_m = w0 + phi (v - w0) (phi = 0:
  // none; only from a start slower than v).
  q[5] = 1, lo[5] = 0, hi[5] = 1;
  q[6] = 0, lo[6] = 0, hi[6] = 1;

  bool share = true;  // x[3] is kappa (else theta = w / v, the form that finds short coasts of long moves)
  const auto shape_of = [&](const std::array<double, 7>& x) -> std::optional<detail::CoastShape> {
    const double v = std::exp(x[1]);
    detail::CoastShape s;
    const double f_a = first_force(x[0], v);
    s.accelerate_thrust = to_thrust(f_a);
    if (w0 < v && x[6] > 0) {
      s.boost_thrust = to_thrust(m.drag * v * v + x[5] * (push - m.drag * v * v));
      s.boost_end_speed = w0 + x[6] * (v - w0);
    }
    s.cruise_speed = v;
    const double f_b = -std::exp(x[4]) * brake, c = m.drag * v * v;
    s.brake_thrust = to_thrust(f_b);
    const double f_c = -brake + x[2] * (brake + c);
    s.coast_thrust = to_thrust(f_c);
    s.coast_end_speed = v;
    const std::optional<detail::CoastSegments> family = detail::coast_segments(m, start, target, s);
    if (!family) return std::nullopt;
    if (!share) {
      s.coast_end_speed = x[3] * v;
      return s;
    }
    if (x[3] == 0) return s;
    if (!(f_c > f_b)) return std::nullopt;
    const double goal = family->brake_distance + x[3] * family->cruise_distance;
    double low = f_c > 0 ? std::sqrt(f_c / m.drag) : 0.0, high = v;  // w in (low, high]
    for (int k = 0; k < kCoastBisections && high - low > 1e-15 * v; ++k) {
      s.coast_end_speed = 0.5 * (low + high);
      const std::optional<double> d = detail::coast_and_brake_distance(m, sign, s);
      (d && *d <= goal ? high : low) = s.coast_end_speed;
    }
    s.coast_end_speed = high;
    return s;
  };
  const auto energy_of = [&](const std::array<double, 7>& x) {
    const std::optional<detail::CoastShape> s = shape_of(x);
    if (!s) return kInfinity;
    const std::optional<detail::CoastSegments> g = detail::coast_segments(m, start, target, *s);
    // As every plan (and the family's speed search: v_lo), a coasting plan lasts at most the valid
    // duration: without a hotel load the energy falls without bound as the move slows, and the search
    // would otherwise answer a cruise of micrometres a second for a year.
    if (!g || (deadline && g->duration() > *deadline) || g->duration() > kValidRange.duration) return kInfinity;
    return detail::energy_wh(power, *s, m, *g);
  };
  // The coordinate search from x: kCoastRounds rounds, each coordinate in turn scanned and refined.
  const auto search = [&](std::array<double, 7> p) {
    double best = energy_of(p);
    for (int round = 0; round < kCoastRounds; ++round) {
      const double before = best;
      for (std::size_t i = 0; i < p.size(); ++i) {
        std::array<double, 7> x = p;
        const auto along = [&](double value) {
          x[i] = value;
          return energy_of(x);
        };
        int best_k = -1;
        double scan_best = best;
        for (int k = 0; k <= kCoastScanPoints; ++k) {
          const double e = along(lo[i] + (hi[i] - lo[i]) * k / kCoastScanPoints);
          if (e < scan_best) scan_best = e, best_k = k;
        }
        // Around the best scan point, or around the current value when no scan point is better.
        const double h = (hi[i] - lo[i]) / kCoastScanPoints;
        const double centre = best_k < 0 ? p[i] : lo[i] + h * best_k;
        if (best_k >= 0) best = scan_best, p[i] = centre;
        const Extremum e = golden_minimum(
            along, std::max(lo[i], centre - h), std::min(hi[i], centre + h),
            [](double a, double b) { return !((b - a) > kCoastTolerance); }, 100);
        if (e.value < best) best = e.value, p[i] = e.place;
      }
      if (!(best < before * (1 - 1e-12))) break;
    }
    return std::pair{best, p};
  };
  // Five starts: (A) the family's plan, (B) the same with the designed brake and half its cruise
  // coasting (both with kappa), (C) the family's plan with theta = 1, then (D) and (E) below.
  auto [best, q_best] = search(q);
  bool best_share = true;
  std::array<double, 7> q2 = q;
  q2[3] = 0.5, q2[4] = 0;
  if (const auto [e, x] = search(q2); e < best) best = e, q_best = x;
  share = false;
  q2 = q;
  q2[3] = 1;
  if (const auto [e, x] = search(q2); e < best) best = e, q_best = x, best_share = false;
  // (D) In the theta form from the best point of a grid over the end of the plan: y_c and theta at
  // kCoastGridPoints + 1 values each in [0, 1], ln x_b at kCoastGridPoints + 1 values in its interval.
  // The lowest point of a grid from `centre` over three coordinates, each at kCoastGridPoints + 1 values
  // evenly over its interval [lo, hi] (`centre` itself when nothing is below `e_centre`).
  const auto grid_best = [&](const std::array<double, 7>& centre, std::array<std::size_t, 3> c, double e_centre) {
    std::array<double, 7> g = centre, g_best = centre;
    double e_grid = e_centre;
    const auto at = [&](std::size_t k, int i) { return lo[k] + (hi[k] - lo[k]) * i / kCoastGridPoints; };
    for (int i = 0; i <= kCoastGridPoints; ++i) {
      for (int j = 0; j <= kCoastGridPoints; ++j) {
        for (int k = 0; k <= kCoastGridPoints; ++k) {
          g[c[0]] = at(c[0], i), g[c[1]] = at(c[1], j), g[c[2]] = at(c[2], k);
          if (const double e = energy_of(g); e < e_grid) e_grid = e, g_best = g;
        }
      }
    }
    return std::pair{e_grid, g_best};
  };
  if (const auto [e_grid, g_best] = grid_best(q, {2, 3, 4}, kInfinity); std::isfinite(e_grid)) {
    if (const auto [e, x] = search(g_best); e < best) best = e, q_best = x, best_share = false;
  }
  // (E) In the form of the best so far, from the best point of a grid over the accelerations around
  // it: y_a, y_0 and phi at kCoastGridPoints + 1 values each in [0, 1].
  {
    share = best_share;
    const std::array<double, 7> g_best = grid_best(q_best, {0, 5, 6}, best).second;
    if (const auto [e, x] = search(g_best); e < best) best = e, q_best = x;
  }
  q = q_best;
  share = best_share;
  // A boost or a coast that saves less than 1e-9 of the energy is left out (no phase that changes
  // nothing: a coast at the brake's own thrust, say).
  if (q[6] > 0) {
    std::array<double, 7> plain = q;
    plain[6] = 0;
    if (const double e = energy_of(plain); e <= best * (1 + 1e-9)) q = plain, best = e;
  }
  {
    std::array<double, 7> plain = q;
    plain[3] = share ? 0.0 : 1.0;
    if (const double e = energy_of(plain); e <= best * (1 + 1e-9)) q = plain, best = e;
  }
  // A coast that saves less than kCoastMinGain of the energy is not worth a phase more.
  if (!(best < out.energy_wh * (1 - kCoastMinGain))) return;
  const std::optional<detail::CoastShape> s = shape_of(q);
  if (!s) return;
  const std::optional<detail::CoastSegments> g = detail::coast_segments(m, start, target, *s);
  if (!g) return;
  // A coasting plan runs monotonically from the start to the target (it starts towards the target
  // and ends at rest there), so it stays inside an envelope that holds both; checked all the same.
  Plan coasting = detail::coast_plan(m, start, target, *s, *g);
  if (!cost.admissible(coasting)) return;
  out.plan = coasting;
  out.energy_wh = energy_wh(power, out.plan);
}

}  // namespace

LeastEnergyResult plan_least_energy(const TimeOptimalPlanner& planner, const PowerModel& power, const State& start,
                                    double target, std::optional<double> deadline, const Envelope* envelope) {
  LeastEnergyResult out;
  const CandidateCost cost{power, envelope};
  const PlanResult fastest = planner.plan(start, target);
  if (!fastest.ok()) {
    // As a PlanResult: the refused time-optimal plan comes with the code (its duration says by how much
    // a too-slow limit is too slow).
    out.code = fastest.code;
    out.plan = fastest.plan;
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
  SpeedSearch best = least_over_speed(model, designed, max_speed, cost, start, target, deadline, kEnergyScanPoints);
  double best_lo = 1, best_hi = 1;
  // 2. Partial thrusts: the fractions (x_lo, x_hi) of the designed net forces in [kMinThrustFraction, 1],
  // a log grid of kThrustGridPoints^2, then golden sections in log x along each axis in turn from the
  // best point of the grid, each with the coarser speed search; the best found is searched again finely.
  const auto coarse = [&](double x_lo, double x_hi) {
    return least_over_speed(model, partial(designed, n, x_lo, x_hi), max_speed, cost, start, target, deadline,
                            kEnergyCoarseScanPoints)
        .energy;
  };
  const double lx = std::log(kMinThrustFraction);
  std::vector<double> grid(kThrustGridPoints);
  for (int i = 0; i < kThrustGridPoints; ++i)
    grid[static_cast<std::size_t>(i)] = std::exp(lx * (1.0 - static_cast<double>(i) / (kThrustGridPoints - 1)));
  // The grid holds x = 1 (the designed thrusts): (1, 1) is its last point, searched once.
  double x_lo = 1, x_hi = 1, e_best = kInfinity;
  for (const double a : grid) {
    for (const double b : grid) {
      const double e = coarse(a, b);
      if (e < e_best) e_best = e, x_lo = a, x_hi = b;
    }
  }
  // A table's points are kinks of P_thr: where the power dips at an interior point, the best brake or
  // acceleration may sit exactly there, between grid points, where no golden section converges to it.
  // Each table thrust inside the designed range is tried as the brake and the accelerate bound (the
  // other fraction at the grid's best), before the golden sections start from the best of all.
  for (const PowerPoint& p : power.table) {
    const double frac_lo = (n - p.thrust) / (n - designed.min), frac_hi = (p.thrust - n) / (designed.max - n);
    for (const auto& [lo_x, hi_x] : {std::pair{frac_lo, x_hi}, std::pair{x_lo, frac_hi}}) {
      if (!(lo_x >= kMinThrustFraction && lo_x <= 1 && hi_x >= kMinThrustFraction && hi_x <= 1)) continue;
      const double e = coarse(lo_x, hi_x);
      if (e < e_best) e_best = e, x_lo = lo_x, x_hi = hi_x;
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
      const Extremum m = golden_minimum(
          f, std::max(lx, std::log(x) - step), std::min(0.0, std::log(x) + step),
          [](double a, double b) { return !((b - a) > 1e-6); }, 40);
      if (m.value < e_best) e_best = m.value, x = std::exp(m.place);
    }
  }
  if (x_lo != 1 || x_hi != 1) {
    const SpeedSearch fine = least_over_speed(model, partial(designed, n, x_lo, x_hi), max_speed, cost, start, target,
                                              deadline, kEnergyScanPoints);
    if (fine.energy < best.energy) best = fine, best_lo = x_lo, best_hi = x_hi;
  }
  if (std::isfinite(best.energy) && best.energy < out.energy_wh) {
    const ThrustLimits thrust = best_lo == 1 && best_hi == 1 ? designed : partial(designed, n, best_lo, best_hi);
    const PlanResult chosen =
        TimeOptimalPlanner(model, Constraints{thrust, best.fastest ? max_speed : best.speed}).plan(start, target);
    if (chosen.ok()) {
      out.plan = chosen.plan;
      out.energy_wh = energy_wh(power, chosen.plan);
    }
  }
  // 3. Coasting, from the family's least-energy plan.
  least_by_coasting(planner, cost, start, target, deadline, out);
  return out;
}

}  // namespace heave
