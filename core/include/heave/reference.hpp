#pragma once
// References for the tracking controller: the depth z_d(t) the vehicle is asked to follow, with z_d' and
// z_d''. Four kinds:
//   - the time-optimal Plan of the planner, or a multi-leg Schedule of plans;
//   - the two baselines the seed paper argues against (its introduction; heave-model.md section 7), each
//     made as fast as the same designed thrust bounds allow: a quintic rest-to-rest polynomial (Fraga et
//     al. 2003) and a low-pass-filtered step;
//   - a bare step of the set-point, the input of the PID regulator baseline (no trajectory at all).
//
// Fastest quintic. With s = t/T and p(s) = 10 s^3 - 15 s^4 + 6 s^5, z_d = z0 + D p(s):
//     z_d' = (D/T) p'(s),   z_d'' = (D/T^2) p''(s)
//     u_d - N = a z_d'' + b z_d'|z_d'| = (D/T^2) g(s),   g(s) = a p''(s) + b |D| p'(s)^2
// The shape g of the thrust profile does not depend on T; only its scale 1/T^2 does. So u1 <= u_d <= u2
// holds iff T^2 >= |D| max(g_max/f_acc, -g_min/f_brake), f_acc the net force available along the travel
// (u2 - N going down, N - u1 going up) and f_brake the one against it; equality is the fastest quintic.
// g_max > 0 (g(0) = 0, p'' > 0 at first) and g_min < 0 (p'' ~ -60 (1 - s) beats p'^2 ~ (1 - s)^4 near s = 1)
// are found as extrema of the degree-8 polynomial g on [0, 1]: a dense scan, then golden-section refinement
// around the best sample, which is exact to rounding because g has at most 7 critical points.
//
// Fastest filtered step. A critically damped second-order filter w^2/(p + w)^2 of the step D at t = 0
// (a first-order filter is not trackable: its z_d' jumps, which would need an impulse of thrust). x = w t:
//     z_d = z0 + D (1 - (1 + x) e^-x),   z_d' = D w x e^-x,   z_d'' = D w^2 (1 - x) e^-x
//     u_d - N = w^2 D h(x),   h(x) = a (1 - x) e^-x + b |D| x^2 e^-2x
// The profile again only scales (with w^2): w^2 = min(f_acc/(|D| h_max), f_brake/(|D| (-h_min))), with
// h_max >= h(0) = a and h_min < 0, found the same way on x in [0, 40] (h is below 1e-15 of a beyond).
// The filter never arrives: its duration is the time it enters, and stays within, a tolerance band of the
// target, the root of (1 + x) e^-x = tol/|D| (monotone for x > 0).
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "heave/model.hpp"
#include "heave/plan.hpp"
#include "heave/result.hpp"
#include "heave/schedule.hpp"

namespace heave {

// The reference at one instant.
struct ReferencePoint {
  double depth = 0;         // z_d [m]
  double velocity = 0;      // z_d' [m/s]
  double acceleration = 0;  // z_d'' [m/s^2] (right-hand limit where it jumps)
};

// Rest-to-rest quintic z0 -> ze in T; holds ze afterwards and z0 before t = 0.
struct QuinticReference {
  double start_depth = 0;   // z0 [m]
  double target_depth = 0;  // ze [m]
  double duration = 0;      // T [s]; 0 only for ze = z0
  ReferencePoint at(double t) const;
};

// Critically damped filter of a step z0 -> ze applied at t = 0.
struct FilteredStepReference {
  double start_depth = 0;        // z0 [m]
  double target_depth = 0;       // ze [m]
  double natural_frequency = 0;  // w [rad/s], the double pole; 0 only for ze = z0
  double duration = 0;           // [s] time the output enters and stays within the design tolerance
  ReferencePoint at(double t) const;

  // Time [s] the filtered step of size |step| [m] enters and stays within `tolerance` [m] of its end.
  static double settling_time(double step, double natural_frequency, double tolerance);
};

// The set-point jumps from z0 to ze at t = 0 (z_d = ze, z_d' = z_d'' = 0 for t >= 0).
struct StepReference {
  double start_depth = 0;   // z0 [m], where the vehicle starts
  double target_depth = 0;  // ze [m]
  ReferencePoint at(double) const { return {target_depth, 0.0, 0.0}; }
};

enum class ReferenceKind : unsigned char { None, Step, Quintic, FilteredStep, Plan, Schedule };
std::string_view name(ReferenceKind kind);  // "none", "step", "quintic", "filtered_step", "plan", "schedule"

// A reference of any kind. Evaluation dispatches on the kind with a switch: no virtual call, no
// allocation. A Schedule is held by value; pass the Reference by const reference to share it.
class Reference {
 public:
  Reference() = default;  // empty: validate() answers ReferenceInvalid
  explicit Reference(const Plan& plan) : value_(plan) {}
  explicit Reference(const Schedule& schedule) : value_(schedule) {}
  explicit Reference(const QuinticReference& q) : value_(q) {}
  explicit Reference(const FilteredStepReference& f) : value_(f) {}
  explicit Reference(const StepReference& s) : value_(s) {}

  ReferenceKind kind() const { return static_cast<ReferenceKind>(value_.index()); }

  // Ok, or ReferenceInvalid (empty, negative duration, filter rate not > 0, non-finite depth), or
  // DepthOutOfRange.
  ReturnCode validate() const;

  ReferencePoint at(double t) const {
    // get_if, not get: the index is known here, and get would add a throwing check per call.
    switch (value_.index()) {
      case 1: return std::get_if<StepReference>(&value_)->at(t);
      case 2: return std::get_if<QuinticReference>(&value_)->at(t);
      case 3: return std::get_if<FilteredStepReference>(&value_)->at(t);
      case 4: return point(std::get_if<Plan>(&value_)->at(t));
      case 5: return point(std::get_if<Schedule>(&value_)->at(t));
      default: return {};
    }
  }

  double start_depth() const;   // z_d before the reference starts moving [m] (a step's start)
  double target_depth() const;  // where it ends [m]
  // When the reference itself arrives [s]: a plan's or schedule's duration, the quintic's T, the
  // filtered step's settling time; 0 for a step.
  double duration() const;

  // The instants in (0, horizon) where z_d'' jumps (thrust switches of a plan, leg boundaries of a
  // schedule, the end of a quintic), ascending, appended to `out`.
  void events(double horizon, std::vector<double>& out) const;

  // max over t >= 0 of (acceleration_weight |z_d''| + speed_squared_weight z_d'^2), weights >= 0.
  // Exact for plans and schedules (both terms are affine in the squared speed ratio along every arc, so
  // the extremes sit at phase ends); an extremum search for the baselines.
  double peak_of(double acceleration_weight, double speed_squared_weight) const;
  double peak_speed() const;         // max |z_d'| [m/s]
  double peak_acceleration() const;  // max |z_d''| [m/s^2]

  // The range of u_d = a z_d'' + b z_d'|z_d'| + N over t >= 0 (including the hover after the end)
  // for `model` [N]: the thrust this reference needs if `model` is the truth.
  ThrustLimits feedforward_range(const HeaveModel& model) const;

  const Plan* plan() const { return std::get_if<Plan>(&value_); }
  const Schedule* schedule() const { return std::get_if<Schedule>(&value_); }
  const QuinticReference* quintic() const { return std::get_if<QuinticReference>(&value_); }
  const FilteredStepReference* filtered_step() const { return std::get_if<FilteredStepReference>(&value_); }
  const StepReference* step() const { return std::get_if<StepReference>(&value_); }

 private:
  static ReferencePoint point(const Sample& s) { return {s.depth, s.velocity, s.acceleration}; }

  // The order of the alternatives is the order of ReferenceKind.
  std::variant<std::monostate, StepReference, QuinticReference, FilteredStepReference, Plan, Schedule> value_;
};

struct QuinticDesign : Status {
  QuinticReference reference;
};

struct FilteredStepDesign : Status {
  FilteredStepReference reference;
};

// The shortest quintic from rest at start_depth to rest at target_depth [m] whose feedforward stays in
// the designed bounds `thrust` for `model`.
QuinticDesign fastest_quintic(const HeaveModel& model, const ThrustLimits& thrust, double start_depth,
                              double target_depth);

// The fastest critically damped filtered step whose feedforward stays in `thrust`; its duration is the
// time it enters and stays within `tolerance` [m] of the target.
FilteredStepDesign fastest_filtered_step(const HeaveModel& model, const ThrustLimits& thrust, double start_depth,
                                         double target_depth, double tolerance);

// The durations of the three references of one rest-to-rest depth change under the same thrust bounds
// (heave-model.md section 7). The time-optimal plan and the quintic arrive at rest exactly; the filtered
// step "arrives" when it enters and stays within `tolerance` [m] of the target.
struct BaselineComparison : Status {
  double time_optimal = 0;   // [s]
  double quintic = 0;        // [s]
  double filtered_step = 0;  // [s]
  double quintic_excess() const { return quintic / time_optimal - 1.0; }              // fraction longer
  double filtered_step_excess() const { return filtered_step / time_optimal - 1.0; }  // fraction longer
};

BaselineComparison compare_baselines(const HeaveModel& model, const ThrustLimits& thrust, double start_depth,
                                     double target_depth, double tolerance);

}  // namespace heave
