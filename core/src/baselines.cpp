// The fastest baselines within designed thrust bounds, and their durations against the time-optimal
// plan; the derivations are in heave/reference.hpp.
#include <cmath>

#include "extremum.hpp"
#include "heave/limits.hpp"
#include "heave/planner.hpp"
#include "heave/reference.hpp"
#include "reference_shapes.hpp"

namespace heave {
namespace {

using shapes::kFilterSpan;
using shapes::q1;
using shapes::q2;

// Net forces of a rest-to-rest travel of sign `dir`: along it and against it [N].
struct Forces {
  double accelerate, brake;
};
Forces forces(const HeaveModel& m, const ThrustLimits& t, double dir) {
  const double f2 = t.max - m.net_buoyancy, f1 = m.net_buoyancy - t.min;
  return dir > 0 ? Forces{f2, f1} : Forces{f1, f2};
}

ReturnCode check_design(const HeaveModel& model, const ThrustLimits& thrust, double z0, double ze) {
  if (const ReturnCode c = validate(model, thrust); c != ReturnCode::Ok) return c;
  if (!std::isfinite(z0) || !std::isfinite(ze)) return ReturnCode::NonFiniteInput;
  if (std::abs(z0) > kValidRange.depth || std::abs(ze) > kValidRange.depth) return ReturnCode::DepthOutOfRange;
  return ReturnCode::Ok;
}

}  // namespace

QuinticDesign fastest_quintic(const HeaveModel& model, const ThrustLimits& thrust, double z0, double ze) {
  QuinticDesign out;
  out.code = check_design(model, thrust, z0, ze);
  if (out.code != ReturnCode::Ok) return out;
  out.reference = {z0, ze, 0.0};
  const double d = std::abs(ze - z0);
  if (d == 0) return out;
  const Forces f = forces(model, thrust, ze > z0 ? 1.0 : -1.0);
  // Along the travel: g > 0 accelerates (needs f.accelerate), g < 0 brakes (needs f.brake).
  const auto g = [&](double s) { return model.inertia * q2(s) + model.drag * d * q1(s) * q1(s); };
  const double g_max = maximum(g, 0.0, 1.0), g_min = minimum(g, 0.0, 1.0);
  out.reference.duration = std::sqrt(d * std::max(g_max / f.accelerate, -g_min / f.brake));
  if (!(out.reference.duration <= kValidRange.duration)) out.code = ReturnCode::DurationTooLong;
  return out;
}

FilteredStepDesign fastest_filtered_step(const HeaveModel& model, const ThrustLimits& thrust, double z0, double ze,
                                         double tolerance) {
  FilteredStepDesign out;
  out.code = check_design(model, thrust, z0, ze);
  if (out.code != ReturnCode::Ok) return out;
  if (!std::isfinite(tolerance)) {
    out.code = ReturnCode::NonFiniteInput;
    return out;
  }
  if (!(tolerance > 0 && tolerance <= kValidRange.depth)) {
    out.code = ReturnCode::ToleranceOutOfRange;
    return out;
  }
  out.reference = {z0, ze, 0.0, 0.0};
  const double d = std::abs(ze - z0);
  if (d == 0) return out;
  const Forces f = forces(model, thrust, ze > z0 ? 1.0 : -1.0);
  const auto h = [&](double x) {
    const double e = std::exp(-x);
    return model.inertia * (1.0 - x) * e + model.drag * d * x * x * e * e;
  };
  const double h_max = maximum(h, 0.0, kFilterSpan), h_min = minimum(h, 0.0, kFilterSpan);
  const double w2 = std::min(f.accelerate / (d * h_max), f.brake / (d * -h_min));
  out.reference.natural_frequency = std::sqrt(w2);
  out.reference.duration = FilteredStepReference::settling_time(d, out.reference.natural_frequency, tolerance);
  if (!(out.reference.duration <= kValidRange.duration)) out.code = ReturnCode::DurationTooLong;
  return out;
}

BaselineComparison compare_baselines(const HeaveModel& model, const ThrustLimits& thrust, double z0, double ze,
                                     double tolerance) {
  BaselineComparison out;
  const PlanResult plan = TimeOptimalPlanner(model, Constraints{thrust}).plan({z0, 0.0}, ze);
  const QuinticDesign q = fastest_quintic(model, thrust, z0, ze);
  const FilteredStepDesign f = fastest_filtered_step(model, thrust, z0, ze, tolerance);
  for (const ReturnCode c : {plan.code, q.code, f.code}) {
    if (c != ReturnCode::Ok) {
      out.code = c;
      return out;
    }
  }
  out.time_optimal = plan.plan.duration();
  out.quintic = q.reference.duration;
  out.filtered_step = f.reference.duration;
  return out;
}

}  // namespace heave
