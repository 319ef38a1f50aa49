// One run: validation, the grid and the loop per controller; the loop is closed_loop.hpp, the
// guarantee report guarantee_report.cpp.
#include "heave/simulation.hpp"

#include <algorithm>
#include <type_traits>

#include "closed_loop.hpp"
#include "guarantee_report.hpp"

namespace heave {

std::int64_t series_size(const SimulationGrid& grid, std::int64_t series_points) {
  if (series_points < 2) return std::max<std::int64_t>(series_points, 0);
  return std::min(series_points - 1, grid.controller_ticks) + 1;
}

SimulationResult simulate(const Reference& reference, const SimulationConfig& config) {
  SimulationResult out;
  const ConfigCheck check = validate(reference, config);
  if (!check.ok()) {
    out.code = check.code;
    out.field = check.field;
    return out;
  }
  out.grid = grid(reference, config);
  const ReferenceTable none;
  const auto fly = [&](auto& controller) {
    Loop<std::remove_reference_t<decltype(controller)>, 1> loop(reference, {&config}, out.grid, {&controller}, {&out},
                                                                none);
    loop.run();
    return loop.facts(0);
  };
  switch (config.controller) {
    case ControllerKind::SlidingMode: {
      SlidingModeController c(config.sliding_mode, config.nominal);
      const LoopFacts facts = fly(c);
      report_guarantee(reference, config, c, facts, out);
      break;
    }
    case ControllerKind::Pid: {
      PidController c(config.pid, config.nominal, config.actuator.min, config.actuator.max);
      fly(c);
      break;
    }
    case ControllerKind::Feedforward: {
      FeedforwardController c(config.nominal);
      fly(c);
      break;
    }
  }
  return out;
}

}  // namespace heave
