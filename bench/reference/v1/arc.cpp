// Closed-form arcs; the derivation is in heave/arc.hpp.
#include "arc.hpp"

#include <algorithm>
#include <cmath>

namespace heave_v1::arc {

double push_distance(double r0, double x) {
  if (x < 0.5) {
    // cosh x + r0 sinh x = 1 + 2 sinh^2(x/2) + r0 sinh x: no cancellation for small x.
    const double h = std::sinh(0.5 * x);
    return std::log1p(2.0 * h * h + r0 * std::sinh(x));
  }
  // = x + ln((1 + r0 + (1 - r0) e^{-2x}) / 2): no overflow for large x.
  return x + std::log(0.5 * ((1.0 + r0) + (1.0 - r0) * std::exp(-2.0 * x)));
}

double push_ratio(double r0, double x) {
  const double t = std::tanh(x);
  return (r0 + t) / (1.0 + r0 * t);
}

double push_time(double r0, double delta) {
  if (delta <= 0.0) return 0.0;
  if (delta <= 20.0) {
    const double m = std::expm1(2.0 * delta);
    return std::asinh(m / (r0 * std::exp(delta) + std::sqrt(r0 * r0 + m)));
  }
  // Large delta: the asinh argument Z = e^delta (1 - e^{-2 delta}) / (r0 + sqrt(1 + (r0^2-1) e^{-2 delta}))
  // would overflow; use asinh(Z) = ln Z + ln(1 + sqrt(1 + Z^-2)).
  const double q = std::exp(-2.0 * delta);
  const double ln_z =
      delta + std::log1p(-q) - std::log(r0 + std::sqrt(1.0 + (r0 * r0 - 1.0) * q));
  if (ln_z < 20.0) return std::asinh(std::exp(ln_z));
  return ln_z + std::log1p(std::sqrt(1.0 + std::exp(-2.0 * ln_z)));
}

double push_distance_between(double r0, double r1) {
  // 1 - r^2 = (1 - r0^2) e^{-2 delta}; for r > 1 the same with both sides negated.
  if (r0 <= 1.0 && r1 <= 1.0) return 0.5 * (std::log1p(-r0 * r0) - std::log1p(-r1 * r1));
  return 0.5 * (std::log((r0 - 1.0) * (r0 + 1.0)) - std::log((r1 - 1.0) * (r1 + 1.0)));
}

double oppose_distance_left(double r1, double x) {
  const double h = std::sin(0.5 * x);
  // cos x - r1 sin x = 1 - 2 sin^2(x/2) - r1 sin x
  return -std::log1p(-2.0 * h * h - r1 * std::sin(x));
}

double oppose_ratio_left(double r1, double x) {
  const double t = std::tan(x);
  return (r1 + t) / (1.0 - r1 * t);
}

double oppose_time(double r0, double r1) {
  // atan r0 - atan r1 without cancellation when r0 and r1 are close.
  return std::atan((r0 - r1) / (1.0 + r0 * r1));
}

double oppose_distance(double r0, double r1) {
  return 0.5 * (std::log1p(r0 * r0) - std::log1p(r1 * r1));
}

}  // namespace heave_v1::arc

namespace heave_v1 {

void Arc::evaluate(double tau, double& depth, double& velocity, double& acceleration) const {
  tau = std::clamp(tau, 0.0, duration);
  switch (type) {
    case Type::Cruise:
      depth = anchor_depth + direction * speed_scale * tau;
      velocity = direction * speed_scale;
      acceleration = 0.0;
      return;
    case Type::Push: {
      const double x = rate * tau;
      const double r = arc::push_ratio(ratio, x);
      depth = anchor_depth + direction * length * arc::push_distance(ratio, x);
      velocity = direction * speed_scale * r;
      acceleration = direction * accel_scale * (1.0 - r) * (1.0 + r);
      return;
    }
    case Type::Oppose: {
      const double x = rate * (duration - tau);
      const double r = std::max(0.0, arc::oppose_ratio_left(ratio, x));
      depth = anchor_depth - direction * length * arc::oppose_distance_left(ratio, x);
      velocity = direction * speed_scale * r;
      acceleration = -direction * accel_scale * (1.0 + r * r);
      return;
    }
  }
}

}  // namespace heave_v1
