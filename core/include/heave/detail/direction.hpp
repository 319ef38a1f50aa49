#pragma once
// Internal to the planner (not an API): the constants of one direction of travel, which
// TimeOptimalPlanner computes once at construction so that plan() spends its time on the few
// transcendental functions of the request itself (heave-model.md section 4.1). Declared in a public
// header only because the planner holds them by value.
namespace heave::detail {

// One constant thrust seen from the frame of the travel.
struct Force {
  double net = 0;     // g > 0: magnitude of the net force u - N [N]
  double thrust = 0;  // u [N]
  double speed = 0;   // V = sqrt(g/b) [m/s]: the terminal speed of a push under g
  double rate = 0;    // k = sqrt(b*g)/a [1/s]
  double accel = 0;   // g/a [m/s^2]
};

// The speed limit of one direction when it can bind (below the terminal speed of the push): the
// parts of the speed-limited plan that do not depend on the start (heave-model.md section 5).
struct Cruise {
  double speed = 0;            // vm [m/s]; 0 when the limit cannot bind
  double push_ratio = 0;       // rm = vm/V+ (< 1)
  double brake_ratio = 0;      // rb = vm/V-
  double accelerate = 0;       // y1 from rest to vm [m]: -(a/2b) log1p(-rm^2)
  double brake = 0;            // y3 from vm to rest [m]: (a/2b) log1p(rb^2)
  double accelerate_time = 0;  // from rest to vm [s]: atanh(rm)/k+
  double brake_time = 0;       // from vm to rest [s]: atan(rb)/k-
  double thrust = 0;           // N + sign*b*vm^2 [N]
};

struct Direction {
  double sign = 1;  // +1 travelling down, -1 up
  Force push;       // accelerates the travel: u2 going down, u1 going up
  Force brake;      // brakes it: u1 going down, u2 going up
  // Of the one-switch plan over a long distance (L = 2bD/a > 50, heave-model.md section 4.1):
  double log_brake_share = 0;   // ln(g-/(g+ + g-))
  double far_switch_ratio = 0;  // sqrt(g+/g-): the switch speed over V- as L grows
  double far_brake_angle = 0;   // atan(far_switch_ratio)
  Cruise cruise;                // at the planner's own speed limit
};

}  // namespace heave::detail
