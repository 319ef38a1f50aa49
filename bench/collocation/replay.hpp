#pragma once
// What an NLP solution really achieves: its control replayed on the plant with a fine RK4.
//
// The collocation's discrete dynamics only approximate the plant, so an NLP's tf can undercut the
// true minimum time by up to its integration error. The replay removes that error: apply the NLP's
// control (clipped to [u1, u2], hence admissible) to the exact plant a*v' = u - N - b*v|v| from the
// start state, and follow it until the vehicle comes to rest in the final approach direction
// (continuing, if it has not stopped at the NLP's tf, with the full braking thrust). The plant then
// really is at rest at some depth z_stop at time t_stop under an admissible control, so
//
//     t_stop >= T*(start -> rest at z_stop)     (with the speed limit raised to the replay's peak speed)
//
// must hold if the closed form T* is the minimum. This is exact up to the RK4 error (~1e-12 s here),
// with no discretisation tolerance.
//
// With a speed limit, the collocation only imposes |v| <= v_m at its points, and the replayed control
// would overshoot it slightly between them. The replay therefore runs the NLP's control through a
// speed governor: on reaching |v| = v_m the thrust is cut to the cruise thrust N +- b*v_m^2 for as
// long as the NLP's thrust would push beyond the limit (integrated exactly: the boundary arc is
// v = +-v_m, entry and exit found by bisection). The governed control is admissible and respects the
// limit. For safety the comparison uses the limit max(v_m, replay's peak speed), a relaxation (its
// T* can only be smaller).
#include "collocation.hpp"

namespace heave::collocation {

// The NLP's control at time t in [0, tf]: linear between nodes (trapezoidal), the quadratic through
// node, midpoint and node (Hermite-Simpson), clipped to [u1, u2].
double control_at(const Trajectory& trajectory, const ThrustLimits& limits, double t);

struct Replay {
  bool came_to_rest = false;
  double stop_time = 0;   // [s] the plant is at rest (final approach direction) ...
  double stop_depth = 0;  // [m] ... at this depth
  double peak_speed = 0;  // [m/s] max |v| up to stop_time
  State at_tf;            // plant state at the NLP's tf
};

// approach_sign: direction of the final approach (+1 down, -1 up).
Replay replay(const Problem& problem, const Trajectory& trajectory, double approach_sign);

struct Verdict {
  Replay replay;
  double closed = 0;  // T*(start -> rest at the target): the closed-form minimum time
  double bound = 0;   // T*(start -> rest at replay.stop_depth), speed limit max(v_m, peak speed)
  double margin = 0;  // replay.stop_time - bound: >= 0 when the closed form is optimal
  // The time-equivalent of the NLP's integration error: |tf - t_stop| + |bound - closed|. Since
  // margin >= 0, tf >= closed - discretisation_error: the most the NLP's tf can undercut T*.
  double discretisation_error = 0;
  bool ok() const { return replay.came_to_rest; }
};

// `reference` (default: the problem's own constraints) is the thrust range and speed limit of the
// closed form the replay is compared with; a narrower range than the NLP's gives a closed form that
// is not optimal for the NLP's problem, which the margin must expose (a test of the test).
Verdict verify_against_closed_form(const Problem& problem, const Trajectory& trajectory,
                                   const Constraints* reference = nullptr);

// Direction of the closed-form plan's final approach.
double approach_sign(const Plan& plan);

}  // namespace heave::collocation
