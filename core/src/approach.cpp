// The final approach of every plan (heave-model.md sections 4, 4.1, 5 and 5.1), in the frame of the travel:
// y the distance covered, w >= 0 the speed, g+ = d.push.net, g- = d.brake.net, L = 2*b*D/a.
//
// Switch of the one-switch plan: the accelerating arc from (0, w0) follows
//     g+ - b w^2 = (g+ - b w0^2) exp(-2 b y / a),
// the braking arc into (D, 0) follows
//     g- + b w^2 = g- exp(2 b (D - y) / a).
// They meet at X = exp(2 b ys / a) = (g- e^L + g+ - b w0^2) / (g+ + g-). With q = X - 1 =
// (g- expm1(L) - b w0^2) / (g+ + g-), every quantity of the plan follows from q and expm1(L) alone
// (heave-model.md section 4.1): ln X = log1p(q), the switch speed b ws^2 / g- = (g+ expm1(L) + b w0^2) / ((g+ + g-) X),
// and the accelerating time k+ ts = asinh(q / (r0 sqrt(X) + sqrt(r0^2 + q))), r0 = w0/V+: one expm1,
// one log1p, one asinh and the braking atan per plan. For L > 50, e^L would overflow before long:
// the same quantities are written with e^-L (section 4.1, "Long moves").
// Speed limit vm < sqrt(g+/b): accelerate to vm over y1, cruise, brake over y3 = (a/2b) log1p(b vm^2/g-);
// this is the optimum iff D > y1 + y3; at equality it is the one-switch plan, which it joins continuously.
#include "approach.hpp"

#include <cmath>

#include "elementary.hpp"
#include "heave/arc.hpp"

namespace heave::detail {
namespace {

// log1p(u) where |u| < 1e-8 is u to the last bit of any sum it enters here (the dropped u^2/2 is
// below 5e-17 absolute, added to an L of at least 36): spares the call on long moves.
double small_log1p(double u) { return std::abs(u) < 1e-8 ? u : std::log1p(u); }

}  // namespace

PlanKind approach(PlanBuilder& builder, const HeaveModel& model, const Direction& d, const Cruise& cruise,
                  double max_speed, double distance, double w0, double target) {
  const double s = d.sign;
  const double len = model.length_scale();
  const Force& push = d.push;
  const Force& brake = d.brake;
  double D = distance;

  if (w0 > max_speed) {
    // Faster than the limit: brake at full thrust down to it first, the quickest way back inside.
    // y0 = (a/2b) (log1p(r0^2) - log1p(rm^2)), written as one log1p without the cancellation.
    const double r0 = w0 / brake.speed, rm = max_speed / brake.speed;
    const double y0 = len * 0.5 * log1p_fast((r0 - rm) * (r0 + rm) / (1.0 + rm * rm));
    builder.oppose(PhaseKind::SlowDown, s, brake, arc::oppose_time(r0, rm) / brake.rate,
                   State{builder.state().depth + s * y0, s * max_speed});
    D -= y0;
    w0 = max_speed;
  }

  if (cruise.speed > 0) {
    const double vm = cruise.speed, rm = cruise.push_ratio;
    // From rest both are the planner's constants; from r0 = w0/V+ < rm:
    //   y1 = (a/2b) log1p((rm^2 - r0^2) / (1 - rm^2)),  k+ t1 = atanh(rm) - atanh(r0) = atanh((rm - r0)/(1 - r0 rm)),
    // both of the same rm and r0 (the duration is stationary in them only when y1 and t1 agree).
    double y1 = cruise.accelerate, t1 = cruise.accelerate_time;
    if (w0 > 0) {
      const double r0 = w0 / push.speed;
      y1 = len * 0.5 * log1p_fast((rm - r0) * (rm + r0) / ((1.0 - rm) * (1.0 + rm)));
      // 1 - r0 rm = (1 - rm) + rm (1 - r0): both near 1 without the cancellation.
      t1 = atanh_fast((rm - r0) / ((1.0 - rm) + rm * (1.0 - r0))) / push.rate;
    }
    const double y3 = cruise.brake;
    if (D > y1 + y3) {  // at equality the cruise has zero length: the one-switch plan below
      if (y1 > 0) builder.push(PhaseKind::Accelerate, s, push, t1, State{builder.state().depth + s * y1, s * vm});
      builder.cruise(s, vm, cruise.thrust, (D - y1 - y3) / vm, State{target - s * y3, s * vm});
      builder.oppose(PhaseKind::Brake, s, brake, cruise.brake_time, State{target, 0.0});
      return PlanKind::AccelerateCruiseBrake;
    }
  }

  const double L = 2.0 * D / len;
  const double bw2 = model.drag * w0 * w0;
  const double g = push.net + brake.net;
  const double r0 = w0 / push.speed;
  double ln_x = 0;       // 2 b ys / a, the accelerating arc's delta doubled
  double rs = w0 / brake.speed;  // switch speed over V-: with no accelerating arc, the start speed
  double x_push = 0;     // k+ times the accelerating time
  double x_brake = -1;   // k- times the braking time; < 0: atan(rs)
  if (L <= 50.0) {
    const double E = expm1_fast(L);
    const double q = (brake.net * E - bw2) / g;  // X - 1
    if (q > 0) {
      ln_x = log1p_fast(q);
      rs = std::sqrt((push.net * E + bw2) / (g * (1.0 + q)));
      x_push = asinh_fast(q / (r0 * std::sqrt(1.0 + q) + std::sqrt(r0 * r0 + q)));
    }
  } else {
    const double e = std::exp(-L);
    const double ce = (push.net - bw2) * e;
    ln_x = L + d.log_brake_share + small_log1p(ce / brake.net);
    if (ln_x > 0) {
      rs = std::sqrt((push.net - ce) / (brake.net + ce));
      const double delta = 0.5 * ln_x;
      if (delta > 20.0) {
        // asinh(Z) with Z = e^delta (1 - Q) / (r0 + S), Q = e^-2delta = 1/X, S = sqrt(1 + (r0^2 - 1) Q):
        // asinh Z = delta + ln((1 - Q) (1 + sqrt(1 + Z^-2)) / (r0 + S)), Z^-2 = Q (r0 + S)^2 / (1 - Q)^2.
        const double Q = e * g / (brake.net + ce);
        const double S = std::sqrt(1.0 + (r0 * r0 - 1.0) * Q);
        const double z_inv = (r0 + S) / (1.0 - Q);
        x_push = delta + std::log((1.0 - Q) * (1.0 + std::sqrt(1.0 + Q * z_inv * z_inv)) / (r0 + S));
      } else {
        x_push = arc::push_time(r0, delta);  // a fast start nearly on its braking curve
      }
      // atan(rs) = atan(r_inf) + atan(u), u = (rs - r_inf) / (1 + rs r_inf); atan(u) = u below 1e-8.
      const double u = (rs - d.far_switch_ratio) / (1.0 + rs * d.far_switch_ratio);
      if (std::abs(u) < 1e-8) x_brake = d.far_brake_angle + u;
    } else {
      ln_x = 0;
    }
  }
  if (x_brake < 0) x_brake = std::atan(rs);
  const double delta_a = 0.5 * ln_x;
  if (delta_a > 0) {
    builder.push(PhaseKind::Accelerate, s, push, x_push / push.rate,
                 State{builder.state().depth + s * len * delta_a, s * brake.speed * rs});
  }
  builder.oppose(PhaseKind::Brake, s, brake, x_brake / brake.rate, State{target, 0.0});
  return PlanKind::AccelerateBrake;
}

}  // namespace heave::detail
