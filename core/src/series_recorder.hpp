#pragma once
// The decimated time series of a run (heave/metrics.hpp TimeSeries): P = series_points samples at the
// regular ticks floor(j N / (P - 1)), j = 0 .. P - 2, and the end, decided by one integer compare per
// tick (the same ticks for every lane), the columns reserved once.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "heave/metrics.hpp"
#include "heave/simulation.hpp"

namespace heave {

// One row of the series: the state just after a tick (or at the end).
struct SeriesRow {
  double time, depth, reference_depth, velocity, reference_velocity, thrust_command, thrust_applied, error,
      sliding, measured_depth, estimated_velocity;
};

class SeriesRecorder {
 public:
  SeriesRecorder(const SimulationGrid& grid, std::int64_t points) : ticks_(grid.controller_ticks) {
    if (points > 0) {
      slots_ = points == 1 ? 1 : std::min(points - 1, grid.controller_ticks);
      next_ = 0;
      size_ = static_cast<std::size_t>(series_size(grid, points));
    }
  }

  // Whether regular tick k is recorded; advances to the next recorded tick when it is.
  bool due(std::int64_t k) {
    if (k != next_) return false;
    ++records_;
    next_ = records_ < slots_ ? records_ * ticks_ / slots_ : -1;
    return true;
  }

  void reserve(TimeSeries& s) const {
    for (std::vector<double>* c : columns(s)) c->reserve(size_);
  }

  static void add(TimeSeries& s, const SeriesRow& r) {
    const double values[] = {r.time,           r.depth,          r.reference_depth, r.velocity,
                             r.reference_velocity, r.thrust_command, r.thrust_applied, r.error,
                             r.sliding,        r.measured_depth, r.estimated_velocity};
    const auto c = columns(s);
    for (std::size_t i = 0; i < c.size(); ++i) c[i]->push_back(values[i]);
  }

 private:
  static std::array<std::vector<double>*, 11> columns(TimeSeries& s) {
    return {&s.time,     &s.depth, &s.reference_depth, &s.velocity,     &s.reference_velocity, &s.thrust_command,
            &s.thrust_applied, &s.error, &s.sliding,         &s.measured_depth, &s.estimated_velocity};
  }

  std::int64_t ticks_ = 0, slots_ = 0, records_ = 0, next_ = -1;
  std::size_t size_ = 0;
};

}  // namespace heave
