#pragma once
// Constant-thrust arcs of the heave model in closed form (heave-model.md section 3).
//
// Along one arc the thrust u is constant and the velocity keeps its sign. Let w >= 0 be the speed
// along the motion and g > 0 the magnitude of the net force u - N along (push) or against (oppose)
// the motion. With V = sqrt(g/b) (terminal speed), k = sqrt(b*g)/a (rate) and the dimensionless
//     r = w/V,   x = k*t,   delta = b*y/a   (y the distance travelled),
// the equation a*w' = +-g - b*w^2 integrates to:
//
// Push (a*w' = g - b*w^2). With w = V*tanh(theta) for r < 1, or V*coth(theta) for r > 1, theta = x + theta0,
// the addition theorems of tanh and coth give one formula for both:
//     r(x)     = (r0 + tanh x) / (1 + r0*tanh x)
//     delta(x) = ln(cosh x + r0*sinh x)                     (= ln cosh(theta)/cosh(theta0), or sinh)
//     1 - r^2  = (1 - r0^2) * exp(-2*delta)                 (phase plane)
// and inverting with sinh(theta1 - theta0) written without cancellation:
//     x(delta) = asinh( expm1(2 delta) / (r0*exp(delta) + sqrt(r0^2 + expm1(2 delta))) )
// r0 = 1 is the cruise at the terminal speed: x = delta.
//
// Oppose (a*w' = -g - b*w^2), evaluated backwards from the end of the arc where r = r1, s = time left:
//     w = V*tan(atan(r1) + k*s):   r(s) = (r1 + tan x)/(1 - r1*tan x),   x = k*s
//     distance left  delta(s) = -ln(cos x - r1*sin x)
//     1 + r^2 = (1 + r1^2) * exp(2*delta)
// so braking from r0 to rest takes x = atan(r0) over delta = log1p(r0^2)/2.
//
// Every formula is written with expm1/log1p and never forms exp(2*b*y/a) itself, which overflows a
// double after a few hundred metres on a small vehicle: they stay finite and accurate from micrometres
// to ocean depth.
#include "prelude.hpp"
#include "heave/state.hpp"

namespace heave_v1::arc {

double push_distance(double r0, double x);   // delta after x, start ratio r0 >= 0
double push_ratio(double r0, double x);      // r after x
double push_time(double r0, double delta);   // x to travel delta >= 0
double push_distance_between(double r0, double r1);  // delta from r0 to r1, both < 1 or both > 1

double oppose_distance_left(double r1, double x);  // delta still to go when x = k*(time left)
double oppose_ratio_left(double r1, double x);     // r when x = k*(time left)
double oppose_time(double r0, double r1);          // x to slow from r0 to r1 <= r0
double oppose_distance(double r0, double r1);      // delta to slow from r0 to r1 <= r0

}  // namespace heave_v1::arc

namespace heave_v1 {

// One constant-thrust arc with its evaluation coefficients, as stored in a Plan's phases.
struct Arc {
  enum class Type : unsigned char {
    Push,    // net force along the motion; anchored at its start
    Oppose,  // net force against the motion; anchored at its end (exact arrival at rest)
    Cruise,  // constant velocity, the thrust balances drag and buoyancy; anchored at its start
  };

  Type type = Type::Cruise;
  double direction = 1;    // sign of the motion over the arc: +1 down, -1 up
  double speed_scale = 0;  // V [m/s] (Cruise: the cruise speed)
  double rate = 0;         // k [1/s]
  double length = 0;       // a/b [m]
  double accel_scale = 0;  // g/a [m/s^2]
  double ratio = 0;        // r at the anchor
  double duration = 0;     // [s]
  double anchor_depth = 0; // z at the anchor [m]

  // The state tau seconds after the start of the arc, tau in [0, duration].
  void evaluate(double tau, double& depth, double& velocity, double& acceleration) const;
};

}  // namespace heave_v1
