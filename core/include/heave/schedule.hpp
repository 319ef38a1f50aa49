#pragma once
// Multi-leg depth schedules: each leg is planned from the state the previous one ended in, and the
// vehicle hovers (u = N) at each target for the leg's dwell time.
#include <span>
#include <vector>

#include "heave/planner.hpp"

namespace heave {

struct Leg {
  double target_depth = 0;  // [m]
  double dwell = 0;         // hover at the target after arrival [s]
};

struct ScheduledLeg {
  Plan plan;               // times relative to start_time
  double start_time = 0;   // [s] since the start of the schedule
  double dwell = 0;        // [s]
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

  void append(ScheduledLeg leg) { legs_.push_back(std::move(leg)); }

 private:
  std::vector<ScheduledLeg> legs_;
};

struct ScheduleResult {
  ReturnCode code = ReturnCode::Ok;
  std::size_t failed_leg = 0;  // index of the leg `code` refers to, when not Ok
  bool failed_in_dwell = false;  // DurationTooLong reached during that leg's dwell, not its move
  double failed_at = 0;          // with DurationTooLong: the time [s] the schedule would reach
  Schedule schedule;
  bool ok() const { return code == ReturnCode::Ok; }
};

ScheduleResult plan_schedule(const TimeOptimalPlanner& planner, const State& start,
                             std::span<const Leg> legs);

}  // namespace heave
