#pragma once
// The regular grid's step times, and the reference tabulated on them for a Monte-Carlo's runs.
#include <cmath>
#include <cstdint>
#include <vector>

#include "heave/reference.hpp"
#include "heave/simulation.hpp"

namespace heave {

// The end of plant step i of the regular grid [s]. With whole rates, i / (steps per second): the
// double nearest the exact time (a 1 ms step reads 33.922 s, not 33.922000000000004 as i h does).
class StepClock {
 public:
  StepClock(const SimulationConfig& config, const SimulationGrid& grid) : plant_step_(grid.plant_step) {
    const double per_second = config.controller_rate * static_cast<double>(grid.steps_per_tick);
    exact_ = config.controller_rate == std::floor(config.controller_rate) && per_second <= 0x1p53;
    per_second_ = per_second;
  }
  double operator()(std::int64_t i) const {
    return exact_ ? static_cast<double>(i) / per_second_ : static_cast<double>(i) * plant_step_;
  }

 private:
  double plant_step_;
  bool exact_ = false;      // whole rates: step times as i / per_second_
  double per_second_ = 0;   // controller rate x plant steps per tick, a whole number
};

// The reference at the end of every regular plant step, t = StepClock(i) for i = 0 .. plant_steps:
// what Reference::at gives there, computed once for all the runs of a Monte-Carlo.
struct ReferenceTable {
  std::vector<ReferencePoint> points;
  ReferenceTable() = default;
  ReferenceTable(const Reference& reference, const SimulationConfig& config, const SimulationGrid& grid) {
    const StepClock clock(config, grid);
    points.resize(static_cast<std::size_t>(grid.plant_steps) + 1);
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = reference.at(clock(static_cast<std::int64_t>(i)));
  }
  bool empty() const { return points.empty(); }
};

}  // namespace heave
