// The three references of one depth change through the same closed loop (heave/simulation.hpp).
#include "heave/planner.hpp"
#include "heave/simulation.hpp"

namespace heave {

TrackingComparison compare_tracking(const ThrustLimits& designed, double start_depth, double target_depth,
                                    const SimulationConfig& config) {
  TrackingComparison out;
  const auto fail = [&](ReturnCode code, std::string_view field) {
    out.code = code;
    out.field = field;
    return out;
  };
  if (const ReturnCode c = validate(config.nominal, designed); c != ReturnCode::Ok) {
    return fail(c, "designed");
  }
  const PlanResult plan = TimeOptimalPlanner(config.nominal, Constraints{designed}).plan({start_depth, 0.0}, target_depth);
  const QuinticDesign q = fastest_quintic(config.nominal, designed, start_depth, target_depth);
  const FilteredStepDesign f = fastest_filtered_step(config.nominal, designed, start_depth, target_depth,
                                                     config.metrics.arrival_tolerance);
  for (const ReturnCode c : {plan.code, q.code, f.code}) {
    if (c != ReturnCode::Ok) return fail(c, "reference");
  }
  return track_references(Reference(plan.plan), Reference(q.reference), Reference(f.reference), config);
}

TrackingComparison track_references(const Reference& time_optimal, const Reference& quintic,
                                    const Reference& filtered_step, const SimulationConfig& config) {
  TrackingComparison out;
  out.durations = {{}, time_optimal.duration(), quintic.duration(), filtered_step.duration()};
  out.time_optimal = simulate(time_optimal, config);
  out.quintic = simulate(quintic, config);
  out.filtered_step = simulate(filtered_step, config);
  for (const SimulationResult* r : {&out.time_optimal, &out.quintic, &out.filtered_step}) {
    if (!r->ok()) {
      out.code = r->code;
      out.field = r->field;
      return out;
    }
  }
  return out;
}

}  // namespace heave
