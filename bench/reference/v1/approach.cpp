// The final approach of every plan (heave-model.md sections 4 and 5), in the frame of the travel:
// y the distance covered, w >= 0 the speed, g+ = d.push, g- = d.brake, L = 2*b*D/a.
//
// Switch of the one-switch plan: the accelerating arc from (0, w0) follows
//     g+ - b w^2 = (g+ - b w0^2) exp(-2 b y / a),
// the braking arc into (D, 0) follows
//     g- + b w^2 = g- exp(2 b (D - y) / a).
// They meet at X = exp(2 b ys / a) = (g- e^L + g+ - b w0^2) / (g+ + g-), i.e.
//     ln X = log1p((g- expm1(L) - b w0^2) / (g+ + g-))                        (moderate L)
//          = L + ln(g- / (g+ + g-)) + log1p((g+ - b w0^2) e^-L / g-)          (large L)
// and the switch speed, with e^-L in place of e^L so nothing overflows,
//     b ws^2 / g- = (-g+ expm1(-L) + b w0^2 e^-L) / (g- + (g+ - b w0^2) e^-L).
// Speed limit vm < sqrt(g+/b): accelerate to vm over y1, cruise, brake over y3 = (a/2b) log1p(b vm^2/g-);
// this is the optimum iff D > y1 + y3; at equality it is the one-switch plan, which it joins continuously.
#include "approach.hpp"

#include <algorithm>
#include <cmath>

#include "arc.hpp"

namespace heave_v1::detail {

PlanKind approach(PlanBuilder& builder, const HeaveModel& model, const Direction& d, double distance,
                  double w0, double target, double max_speed) {
  const double s = d.sign;
  const double len = model.length_scale();
  const double vp = terminal_speed(model, d.push);
  const double kp = rate(model, d.push);
  const double vb = terminal_speed(model, d.brake);
  const double kb = rate(model, d.brake);
  double D = distance;

  if (w0 > max_speed) {
    // Faster than the limit: brake at full thrust down to it first, the quickest way back inside.
    const double r0 = w0 / vb, rm = max_speed / vb;
    const double y0 = len * arc::oppose_distance(r0, rm);
    builder.oppose(PhaseKind::SlowDown, s, d.brake, d.u_brake, arc::oppose_time(r0, rm) / kb,
                   State{builder.state().depth + s * y0, s * max_speed});
    D -= y0;
    w0 = max_speed;
  }

  if (max_speed < vp) {
    const double rb = max_speed / vb;
    const double y1 = len * arc::push_distance_between(w0 / vp, max_speed / vp);
    const double y3 = len * 0.5 * std::log1p(rb * rb);
    if (D > y1 + y3) {  // at equality the cruise has zero length: the one-switch plan below
      if (y1 > 0) {
        builder.push(PhaseKind::Accelerate, s, d.push, d.u_push, arc::push_time(w0 / vp, y1 / len) / kp,
                     State{builder.state().depth + s * y1, s * max_speed});
      }
      const double cruise_thrust = model.net_buoyancy + s * model.drag * max_speed * max_speed;
      builder.cruise(s, max_speed, cruise_thrust, (D - y1 - y3) / max_speed,
                     State{target - s * y3, s * max_speed});
      builder.oppose(PhaseKind::Brake, s, d.brake, d.u_brake, std::atan(rb) / kb, State{target, 0.0});
      return PlanKind::AccelerateCruiseBrake;
    }
  }

  const double L = 2.0 * D / len;
  const double bw2 = model.drag * w0 * w0;
  const double c = d.push - bw2;
  double ln_x = L <= 50.0 ? std::log1p((d.brake * std::expm1(L) - bw2) / (d.push + d.brake))
                          : L + std::log(d.brake / (d.push + d.brake)) + std::log1p(c * std::exp(-L) / d.brake);
  double rs;  // switch speed over vb
  if (ln_x > 0) {
    const double e = std::exp(-L);
    rs = std::sqrt(std::max(0.0, (-d.push * std::expm1(-L) + bw2 * e) / (d.brake + c * e)));
  } else {
    ln_x = 0;  // on the braking curve (to rounding): brake now
    rs = w0 / vb;
  }
  const double delta_a = 0.5 * ln_x;
  if (delta_a > 0) {
    builder.push(PhaseKind::Accelerate, s, d.push, d.u_push, arc::push_time(w0 / vp, delta_a) / kp,
                 State{builder.state().depth + s * len * delta_a, s * vb * rs});
  }
  builder.oppose(PhaseKind::Brake, s, d.brake, d.u_brake, std::atan(rs) / kb, State{target, 0.0});
  return PlanKind::AccelerateBrake;
}

}  // namespace heave_v1::detail
