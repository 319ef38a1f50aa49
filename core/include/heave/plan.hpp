#pragma once
// A planned depth change: a few constant-thrust phases, evaluated in closed form at any time.
#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "heave/arc.hpp"
#include "heave/model.hpp"
#include "heave/state.hpp"

namespace heave {
namespace detail {
struct PlanAccess;  // the planner's assembly of a plan (core/src/plan_access.hpp)
}

enum class PhaseKind : unsigned char {
  Stop,        // thrust against a motion away from the target, or an unavoidable overshoot, to rest
  SlowDown,    // braking thrust from a start speed above the speed limit down to the limit
  Accelerate,  // thrust towards the target (u2 going down, u1 going up)
  Cruise,      // at the speed limit; the thrust balances drag and buoyancy
  Brake,       // thrust against the motion, arriving at rest at the target
  Coast,       // least-energy plans only: a constant thrust between the cruise and the brake under which
               // drag and buoyancy slow the travel (heave-model.md section 12, "Coasting")
};

enum class PlanKind : unsigned char {
  AtTarget,               // already at rest at the target: hover
  AccelerateBrake,        // one switch (the seed's Plan II), possibly after a Stop or SlowDown
  AccelerateCruiseBrake,  // speed-limited cruise (the seed's Plan I)
  AccelerateCruiseCoastBrake,  // least-energy plans only: a coast between the cruise and the brake
};

std::string_view name(PhaseKind kind);  // "accelerate", ...
std::string_view name(PlanKind kind);   // "accelerate_brake", ...

struct Phase {
  PhaseKind kind = PhaseKind::Cruise;
  double start_time = 0;  // [s]
  double end_time = 0;    // [s]
  double thrust = 0;      // u [N], constant over the phase
  State start;            // at start_time
  State end;              // at end_time
  Arc arc;                // closed-form evaluation
};

class Plan {
 public:
  // Stop|SlowDown, Accelerate, Cruise, Brake; or (least-energy plans) Accelerate, Accelerate, Cruise,
  // Coast, Brake.
  static constexpr std::size_t kMaxPhases = 5;

  double duration() const { return duration_; }  // [s]
  PlanKind kind() const { return kind_; }
  std::span<const Phase> phases() const { return {phases_.items, count_}; }
  const HeaveModel& model() const { return model_; }
  const State& start() const { return start_; }
  double target_depth() const { return target_; }      // [m]
  double speed_limit() const { return speed_limit_; }  // [m/s], kInfinity when none was set
  double peak_speed() const;                           // max |z'| over the plan [m/s]
  Energy energy() const;                               // of the feedforward thrust over the plan

  // Instants [s] at which the designed thrust changes, in order (at most kMaxPhases - 1).
  std::span<const double> switch_times() const { return {switches_.data(), switch_count_}; }

  // The planned state at time t [s]. For t >= duration() the vehicle hovers at the target with
  // u = N; t < 0 gives the start state with the first phase's thrust.
  Sample at(double t) const;

  // out[i] = at(times[i]) for i < min(times.size(), out.size()). Times in non-decreasing order are
  // sampled in one walk over the phases (no search per sample); a time earlier than the one before
  // it starts the walk again, so any order gives the same answers as at().
  void sample(std::span<const double> times, std::span<Sample> out) const;

  // An empty plan (duration 0, at(t) answers the start state, here 0 m at rest); plans come from
  // TimeOptimalPlanner.
  Plan() = default;

 private:
  friend struct detail::PlanAccess;
  Phase& append(double thrust, double start_time);
  void finish(PlanKind kind);
  Sample hover(double t) const;

  HeaveModel model_;
  State start_;
  double target_ = 0;
  double speed_limit_ = 0;
  double duration_ = 0;
  PlanKind kind_ = PlanKind::AtTarget;
  // The first count_ phases are set. The union leaves the storage uninitialised (zeroing its 544
  // bytes was a tenth of a plan's cost) and keeps Plan trivially copyable.
  union Phases {
    Phases() {}  // NOLINT(modernize-use-equals-default): = default would value-initialise
    Phase items[kMaxPhases];
  } phases_;
  std::size_t count_ = 0;
  std::array<double, kMaxPhases> switches_{};
  std::size_t switch_count_ = 0;
};

}  // namespace heave
