#pragma once
// Multi-leg depth schedules: each leg is planned from the state the previous one ended in, and the
// vehicle hovers (u = N) at each target for the leg's dwell time. A leg may carry its own speed limit
// (in place of the planner's) and an arrive-by time on the schedule's clock (heave-model.md section 9).
#include <optional>
#include <span>
#include <vector>

#include "heave/planner.hpp"

namespace heave {
namespace detail {
struct ScheduleAccess;  // plan_schedule's assembly of a schedule (core/src/plan_access.hpp)
}

struct Leg {
  double target_depth = 0;  // [m]
  double dwell = 0;         // hover at the target after arrival [s]
  // This leg's speed limit [m/s], in place of the planner's own for this leg only (which may be none).
  std::optional<double> max_speed{};
  // Arrive at the target by this time [s] since the start of the schedule (the clock of
  // ScheduledLeg::arrival_time()): the leg flies the plan with the lowest speed limit, at most its own,
  // that arrives by then (TimeOptimalPlanner::plan_arrive_by with the time left when the leg starts).
  std::optional<double> arrive_by{};
};

struct ScheduledLeg {
  Plan plan;               // times relative to start_time
  double start_time = 0;   // [s] since the start of the schedule
  double dwell = 0;        // [s]
  std::optional<double> arrive_by{};  // the leg's deadline when it had one [s] since the start
  double arrival_time() const { return start_time + plan.duration(); }
  double end_time() const { return arrival_time() + dwell; }
  Energy energy() const;   // plan plus the dwell's hover thrust
};

class Schedule {
 public:
  std::span<const ScheduledLeg> legs() const { return legs_; }
  double duration() const { return legs_.empty() ? 0.0 : legs_.back().end_time(); }  // [s]
  Energy energy() const;
  // The planned state at time t [s] since the start of the schedule (hover after the last dwell).
  Sample at(double t) const;

 private:
  friend struct detail::ScheduleAccess;
  void append(ScheduledLeg leg) { legs_.push_back(leg); }

  std::vector<ScheduledLeg> legs_;
};

// The field of a leg a failed schedule's code refers to.
enum class LegField { TargetDepth, Dwell, MaxSpeed, ArriveBy };

struct ScheduleResult : Status {
  std::size_t failed_leg = 0;  // index of the leg `code` refers to, when not Ok
  // Which of that leg's fields: Dwell also for DurationTooLong reached in the dwell rather than the
  // move; MaxSpeed for the leg's own limit out of range.
  LegField failed_field = LegField::TargetDepth;
  // With DurationTooLong: the time [s] the schedule would reach; with DeadlineTooShort: the earliest
  // arrival of the failed leg [s] since the start (its start time plus its minimum time).
  double failed_at = 0;
  Schedule schedule;  // the legs planned before the failed one
};

ScheduleResult plan_schedule(const TimeOptimalPlanner& planner, const State& start,
                             std::span<const Leg> legs);

}  // namespace heave
