#pragma once
// The evaluation of an Arc, inline: Plan::at and Plan::sample write its result straight into the
// Sample they return. (Through Arc::evaluate's three references the caller reloaded the state as
// one 16-byte load from three 8-byte stores, a store-forwarding stall that cost a third of a call.)
#include <algorithm>
#include <cmath>

#include "elementary.hpp"
#include "heave/arc.hpp"

namespace heave::detail {

struct ArcState {
  double depth, velocity, acceleration;
};

// Two transcendental functions per state (heave-model.md section 3.1), where the formulas of
// heave/arc.hpp take three or four.
inline ArcState evaluate(const Arc& arc, double tau) {
  tau = std::clamp(tau, 0.0, arc.duration);
  const double s = arc.direction;
  switch (arc.type) {
    case Arc::Type::Cruise: return {arc.anchor_depth + s * arc.speed_scale * tau, s * arc.speed_scale, 0.0};
    case Arc::Type::Push: {
      const double x = arc.rate * tau;
      const double r0 = arc.ratio;
      if (x < 0.5) {
        // From p = expm1(x), every term positive (no cancellation at small x):
        //   cosh x + r0 sinh x - 1 = p (p + r0 (2 + p)) / (2 (1 + p)),
        //   tanh x = p (2 + p) / h,  1 - tanh x = 2 / h,  h = 2 + p (2 + p).
        const double p = std::expm1(x);
        const double h = 2.0 + p * (2.0 + p);
        const double t = p * (2.0 + p) / h;
        const double inv_den = 1.0 / (1.0 + r0 * t);
        const double r = (r0 + t) * inv_den;
        const double delta = log1p_fast(p * (p + r0 * (2.0 + p)) / (2.0 * (1.0 + p)));
        // 1 - r = (1 - r0)(1 - tanh x) / (1 + r0 tanh x): no cancellation as r approaches 1.
        return {arc.anchor_depth + s * arc.length * delta, s * arc.speed_scale * r,
                s * arc.accel_scale * ((1.0 - r0) * (2.0 / h) * inv_den) * (1.0 + r)};
      }
      // From x = 1/2 on, with e = e^-2x (which underflows harmlessly to 0 on long arcs) and
      // M = (1 + r0) + (1 - r0) e = 2 e^-x (cosh x + r0 sinh x):
      //   delta = x + ln(M/2),  r = ((1 + r0) - (1 - r0) e)/M,  1 - r^2 = 4 (1 - r0)(1 + r0) e / M^2,
      // one division, which waits for the exp. Beyond x = 10 the log need not wait for it either:
      // with c0 = ln((1 + r0)/2) and w = (1 - r0) e / M (|w| < 2.1e-9),
      //   delta = x + c0 - log1p(-w) = x + c0 + w (1 + w/2)   (the dropped w^3/3 is below 1e-26).
      const double e = std::exp(-2.0 * x);
      const double a = 1.0 + r0, b = 1.0 - r0;
      const double inv = 1.0 / (a + b * e);
      double delta;
      if (x > 10.0) {
        const double c0 = r0 == 0.0 ? -0.69314718055994530942 : std::log(0.5 * a);
        const double w = b * e * inv;
        delta = (x + c0) + w * (1.0 + 0.5 * w);
      } else {
        delta = x + std::log(0.5 * (a + b * e));
      }
      return {arc.anchor_depth + s * arc.length * delta, s * arc.speed_scale * (a - b * e) * inv,
              s * arc.accel_scale * 4.0 * (a * b) * e * inv * inv};
    }
    case Arc::Type::Oppose: {
      // With T = tan x (x = k * time left, r1 the ratio at the end):
      //   r = (r1 + T) / (1 - r1 T),  delta left = (1/2) log1p((r^2 - r1^2) / (1 + r1^2))
      //                                          = (1/2) log1p(T (r + r1) / (1 - r1 T)).
      const double x = arc.rate * (arc.duration - tau);
      const double r1 = arc.ratio;
      const double T = std::tan(x);
      const double inv_den = 1.0 / (1.0 - r1 * T);
      const double r = std::max(0.0, (r1 + T) * inv_den);
      return {arc.anchor_depth - s * arc.length * 0.5 * log1p_fast(T * (r + r1) * inv_den), s * arc.speed_scale * r,
              -s * arc.accel_scale * (1.0 + r * r)};
    }
  }
  return {arc.anchor_depth, 0.0, 0.0};
}

}  // namespace heave::detail
