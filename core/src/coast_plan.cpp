#include "coast_plan.hpp"

#include <cmath>

#include "direction.hpp"
#include "plan_access.hpp"
#include "plan_builder.hpp"

namespace heave::detail {
namespace {

struct Travel {
  double time = 0;      // [s]
  double distance = 0;  // [m]
};

// From speed w0 to speed w1 under the constant along-motion force f (heave/arc.hpp): a push (f > 0,
// both speeds on one side of the terminal speed), an opposing force (f < 0, w1 <= w0), or none.
std::optional<Travel> travel(const HeaveModel& m, double f, double w0, double w1) {
  const double len = m.length_scale();
  if (w0 == w1) return Travel{};
  if (f > 0) {
    const double speed = terminal_speed(m, f), k = rate(m, f);
    const double r0 = w0 / speed, r1 = w1 / speed;
    // A push approaches its terminal speed from either side, never crossing it.
    if (!((r0 < r1 && r1 < 1.0) || (r0 > r1 && r1 > 1.0))) return std::nullopt;
    const double delta = arc::push_distance_between(r0, r1);
    return Travel{arc::push_time(r0, delta) / k, len * delta};
  }
  if (f < 0) {
    if (!(w1 < w0)) return std::nullopt;
    const double speed = terminal_speed(m, -f), k = rate(m, -f);
    const double r0 = w0 / speed, r1 = w1 / speed;
    return Travel{arc::oppose_time(r0, r1) / k, len * arc::oppose_distance(r0, r1)};
  }
  return std::nullopt;  // f = 0 (drag alone) has no arc of the plan's kinds
}

}  // namespace

double along_force(const HeaveModel& model, double sign, double thrust) { return sign * (thrust - model.net_buoyancy); }

std::optional<double> coast_and_brake_distance(const HeaveModel& m, double sign, const CoastShape& s) {
  const double v = s.cruise_speed, w = s.coast_end_speed;
  if (!(v > 0 && w > 0 && w <= v)) return std::nullopt;
  const std::optional<Travel> coast = travel(m, along_force(m, sign, s.coast_thrust), v, w);
  const std::optional<Travel> brake = travel(m, along_force(m, sign, s.brake_thrust), w, 0.0);
  if (!coast || !brake) return std::nullopt;
  return coast->distance + brake->distance;
}

std::optional<CoastSegments> coast_segments(const HeaveModel& m, const State& start, double target,
                                            const CoastShape& s) {
  const double sign = target > start.depth ? 1.0 : -1.0;
  const double distance = std::abs(target - start.depth);
  const double w0 = sign * start.velocity, v = s.cruise_speed, w = s.coast_end_speed;
  if (!(distance > 0 && w0 >= 0 && v > 0 && w > 0 && w <= v)) return std::nullopt;
  const bool boost = s.boost_end_speed > w0;
  if (boost && !(s.boost_end_speed < v)) return std::nullopt;
  const std::optional<Travel> first =
      boost ? travel(m, along_force(m, sign, s.boost_thrust), w0, s.boost_end_speed) : std::optional<Travel>(Travel{});
  const std::optional<Travel> accelerate =
      travel(m, along_force(m, sign, s.accelerate_thrust), boost ? s.boost_end_speed : w0, v);
  const std::optional<Travel> coast = travel(m, along_force(m, sign, s.coast_thrust), v, w);
  const std::optional<Travel> brake = travel(m, along_force(m, sign, s.brake_thrust), w, 0.0);
  if (!first || !accelerate || !coast || !brake) return std::nullopt;
  CoastSegments out;
  out.sign = sign;
  out.boost_time = first->time, out.boost_distance = first->distance;
  out.accelerate_time = accelerate->time, out.accelerate_distance = accelerate->distance;
  out.coast_time = coast->time, out.coast_distance = coast->distance;
  out.brake_time = brake->time, out.brake_distance = brake->distance;
  out.cruise_distance = distance - first->distance - accelerate->distance - coast->distance - brake->distance;
  // A cruise shorter than rounding (the family's plan without one, rebuilt here) is none.
  if (out.cruise_distance < 0 && out.cruise_distance > -1e-12 * distance) out.cruise_distance = 0;
  if (!(out.cruise_distance >= 0)) return std::nullopt;
  out.cruise_time = out.cruise_distance / v;
  return out;
}

double energy_wh(const PowerModel& power, const CoastShape& s, const HeaveModel& m, const CoastSegments& g) {
  const double cruise_thrust = m.net_buoyancy + g.sign * m.drag * s.cruise_speed * s.cruise_speed;
  return energy_wh(power, s.boost_thrust, g.boost_time) + energy_wh(power, s.accelerate_thrust, g.accelerate_time) +
         energy_wh(power, cruise_thrust, g.cruise_time) + energy_wh(power, s.coast_thrust, g.coast_time) +
         energy_wh(power, s.brake_thrust, g.brake_time);
}

Plan coast_plan(const HeaveModel& m, const State& start, double target, const CoastShape& s, const CoastSegments& g) {
  Plan plan;
  PlanAccess::reset(plan, m, start, target, s.cruise_speed);
  PlanBuilder b(plan, m.length_scale(), start);
  const double sign = g.sign, v = s.cruise_speed, w = s.coast_end_speed;
  double travelled = 0;  // carried in the frame of travel (planner.cpp: depths would round it)
  const auto at = [&](double y, double speed) {
    travelled += y;
    return State{start.depth + sign * travelled, sign * speed};
  };
  if (g.boost_time > 0) {
    const double f = along_force(m, sign, s.boost_thrust);
    b.push(PhaseKind::Accelerate, sign, force(m, f, s.boost_thrust), g.boost_time,
           at(g.boost_distance, s.boost_end_speed));
  }
  if (g.accelerate_time > 0) {
    // From a start faster than v the first phase slows the travel down to v.
    const PhaseKind kind = sign * start.velocity < v ? PhaseKind::Accelerate : PhaseKind::SlowDown;
    const double f = along_force(m, sign, s.accelerate_thrust);
    if (f > 0) {
      b.push(kind, sign, force(m, f, s.accelerate_thrust), g.accelerate_time, at(g.accelerate_distance, v));
    } else {
      b.oppose(kind, sign, force(m, -f, s.accelerate_thrust), g.accelerate_time, at(g.accelerate_distance, v));
    }
  }
  if (g.cruise_time > 0) {
    b.cruise(sign, v, m.net_buoyancy + sign * m.drag * v * v, g.cruise_time, at(g.cruise_distance, v));
  }
  if (g.coast_time > 0) {
    const double f = along_force(m, sign, s.coast_thrust);
    if (f > 0) {
      b.push(PhaseKind::Coast, sign, force(m, f, s.coast_thrust), g.coast_time, at(g.coast_distance, w));
    } else {
      b.oppose(PhaseKind::Coast, sign, force(m, -f, s.coast_thrust), g.coast_time, at(g.coast_distance, w));
    }
  }
  const double f = along_force(m, sign, s.brake_thrust);
  at(g.brake_distance, 0.0);
  b.oppose(PhaseKind::Brake, sign, force(m, -f, s.brake_thrust), g.brake_time, State{target, 0.0});
  PlanAccess::finish(plan, g.coast_time > 0    ? PlanKind::AccelerateCruiseCoastBrake
                           : g.cruise_time > 0 ? PlanKind::AccelerateCruiseBrake
                                               : PlanKind::AccelerateBrake);
  return plan;
}

}  // namespace heave::detail
