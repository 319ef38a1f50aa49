// References: evaluation, events, peaks and feedforward ranges; the derivations are in heave/reference.hpp.
#include "heave/reference.hpp"

#include <algorithm>
#include <cmath>

#include "extremum.hpp"
#include "heave/limits.hpp"
#include "reference_shapes.hpp"

namespace heave {
namespace {

using shapes::kFilterSpan;
using shapes::q0;
using shapes::q1;
using shapes::q2;

// Along the arcs of a plan, |z''| and z'^2 (and z'|z'|) are affine in the squared speed ratio, which is
// monotone over each arc: every extremum of a combination of them is at a phase end. `each` sees the
// (velocity, acceleration) pairs at both ends of every phase and the hover after the plan.
template <class F>
void plan_extremes(const Plan& plan, F&& each) {
  for (const Phase& p : plan.phases()) {
    double z, v, a;
    p.arc.evaluate(0.0, z, v, a);
    each(v, a);
    p.arc.evaluate(p.arc.duration, z, v, a);
    each(v, a);
  }
  each(0.0, 0.0);  // hover at the target
}

template <class F>
void reference_extremes(const Schedule& s, F&& each) {
  for (const ScheduledLeg& leg : s.legs()) plan_extremes(leg.plan, each);
  each(0.0, 0.0);
}

}  // namespace

std::string_view name(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::None: return "none";
    case ReferenceKind::Step: return "step";
    case ReferenceKind::Quintic: return "quintic";
    case ReferenceKind::FilteredStep: return "filtered_step";
    case ReferenceKind::Plan: return "plan";
    case ReferenceKind::Schedule: return "schedule";
  }
  return "unknown";
}

ReferencePoint QuinticReference::at(double t) const {
  const double d = target_depth - start_depth;
  if (!(duration > 0)) return {t < 0 ? start_depth : target_depth, 0.0, 0.0};
  if (t <= 0) return {start_depth, 0.0, 0.0};
  if (t >= duration) return {target_depth, 0.0, 0.0};
  const double s = t / duration;
  return {start_depth + d * q0(s), d / duration * q1(s), d / (duration * duration) * q2(s)};
}

ReferencePoint FilteredStepReference::at(double t) const {
  const double d = target_depth - start_depth;
  // At t = 0 itself the values just after the step (the acceleration jumps from 0 to D w^2 there), as
  // a plan gives its first phase's: the first tick's command carries the push.
  if (t < 0 || d == 0) return {t < 0 ? start_depth : target_depth, 0.0, 0.0};
  const double w = natural_frequency;
  const double x = w * t;
  const double e = std::exp(-x);
  // 1 - (1 + x) e^-x without cancellation for small x: -expm1(-x) - x e^-x.
  return {start_depth + d * (-std::expm1(-x) - x * e), d * w * x * e, d * w * w * (1.0 - x) * e};
}

double FilteredStepReference::settling_time(double step, double natural_frequency, double tolerance) {
  const double d = std::abs(step);
  if (d <= tolerance) return 0.0;
  // (1 + x) e^-x = r decreases from 1 at x = 0: bisection on ln form x - ln(1 + x) = -ln r, bracketed by
  // x - ln(1 + x) >= x/2 for x >= 2.52.
  const double target = -std::log(tolerance / d);
  double lo = 0.0, hi = std::max(3.0, 2.0 * target);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid - std::log1p(mid) < target) lo = mid; else hi = mid;
  }
  return hi / natural_frequency;
}

ReturnCode Reference::validate() const {
  const auto depths = [](double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return ReturnCode::NonFiniteInput;
    if (std::abs(a) > kValidRange.depth || std::abs(b) > kValidRange.depth) return ReturnCode::DepthOutOfRange;
    return ReturnCode::Ok;
  };
  switch (kind()) {
    case ReferenceKind::None: return ReturnCode::ReferenceInvalid;
    case ReferenceKind::Step: {
      const StepReference& s = *step();
      return depths(s.start_depth, s.target_depth);
    }
    case ReferenceKind::Quintic: {
      const QuinticReference& q = *quintic();
      if (const ReturnCode c = depths(q.start_depth, q.target_depth); c != ReturnCode::Ok) return c;
      if (!std::isfinite(q.duration)) return ReturnCode::NonFiniteInput;
      if (q.duration < 0 || q.duration > kValidRange.duration) return ReturnCode::ReferenceInvalid;
      if (q.duration == 0 && q.start_depth != q.target_depth) return ReturnCode::ReferenceInvalid;
      return ReturnCode::Ok;
    }
    case ReferenceKind::FilteredStep: {
      const FilteredStepReference& f = *filtered_step();
      if (const ReturnCode c = depths(f.start_depth, f.target_depth); c != ReturnCode::Ok) return c;
      if (!std::isfinite(f.natural_frequency) || !std::isfinite(f.duration)) return ReturnCode::NonFiniteInput;
      if (f.duration < 0 || f.natural_frequency < 0) return ReturnCode::ReferenceInvalid;
      if (f.natural_frequency == 0 && f.start_depth != f.target_depth) return ReturnCode::ReferenceInvalid;
      return ReturnCode::Ok;
    }
    case ReferenceKind::Plan:
    case ReferenceKind::Schedule: return ReturnCode::Ok;  // made by the planner, which validated them
  }
  return ReturnCode::ReferenceInvalid;
}

double Reference::start_depth() const {
  switch (kind()) {
    case ReferenceKind::Step: return step()->start_depth;
    case ReferenceKind::Quintic: return quintic()->start_depth;
    case ReferenceKind::FilteredStep: return filtered_step()->start_depth;
    case ReferenceKind::Plan: return plan()->start().depth;
    case ReferenceKind::Schedule:
      return schedule()->legs().empty() ? 0.0 : schedule()->legs().front().plan.start().depth;
    case ReferenceKind::None: break;
  }
  return 0.0;
}

double Reference::target_depth() const {
  switch (kind()) {
    case ReferenceKind::Step: return step()->target_depth;
    case ReferenceKind::Quintic: return quintic()->target_depth;
    case ReferenceKind::FilteredStep: return filtered_step()->target_depth;
    case ReferenceKind::Plan: return plan()->target_depth();
    case ReferenceKind::Schedule:
      return schedule()->legs().empty() ? 0.0 : schedule()->legs().back().plan.target_depth();
    case ReferenceKind::None: break;
  }
  return 0.0;
}

double Reference::duration() const {
  switch (kind()) {
    case ReferenceKind::Step: return 0.0;
    case ReferenceKind::Quintic: return quintic()->duration;
    case ReferenceKind::FilteredStep: return filtered_step()->duration;
    case ReferenceKind::Plan: return plan()->duration();
    case ReferenceKind::Schedule: {
      // Arrival at the last target: the end of the last leg's plan (its dwell is hover).
      const auto legs = schedule()->legs();
      return legs.empty() ? 0.0 : legs.back().arrival_time();
    }
    case ReferenceKind::None: break;
  }
  return 0.0;
}

void Reference::events(double horizon, std::vector<double>& out) const {
  const std::size_t first = out.size();
  const auto add = [&](double t) {
    if (t > 0 && t < horizon) out.push_back(t);
  };
  const auto add_plan = [&](const Plan& p, double offset) {
    for (const Phase& ph : p.phases()) {
      // The first instant at which the schedule evaluates the next phase: offset + end_time can round
      // to a time whose local time t - offset is an ulp short of end_time.
      double t = offset + ph.end_time;
      while (t - offset < ph.end_time) t = std::nextafter(t, kInfinity);
      add(t);
    }
  };
  switch (kind()) {
    case ReferenceKind::Quintic: add(quintic()->duration); break;
    case ReferenceKind::Plan: add_plan(*plan(), 0.0); break;
    case ReferenceKind::Schedule:
      for (const ScheduledLeg& leg : schedule()->legs()) {
        add(leg.start_time);
        add_plan(leg.plan, leg.start_time);
      }
      break;
    default: break;
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

double Reference::peak_of(double wa, double wv) const {
  switch (kind()) {
    case ReferenceKind::Plan:
    case ReferenceKind::Schedule: {
      double peak = 0;
      const auto each = [&](double v, double a) { peak = std::max(peak, wa * std::abs(a) + wv * v * v); };
      if (const Plan* p = plan()) plan_extremes(*p, each); else reference_extremes(*schedule(), each);
      return peak;
    }
    case ReferenceKind::Quintic: {
      const QuinticReference& q = *quintic();
      if (!(q.duration > 0)) return 0.0;
      const double d = std::abs(q.target_depth - q.start_depth), t = q.duration;
      return maximum([&](double s) { return wa * d / (t * t) * std::abs(q2(s)) + wv * d * d / (t * t) * q1(s) * q1(s); },
                     0.0, 1.0);
    }
    case ReferenceKind::FilteredStep: {
      const FilteredStepReference& f = *filtered_step();
      const double d = std::abs(f.target_depth - f.start_depth), w = f.natural_frequency;
      if (d == 0) return 0.0;
      return maximum(
          [&](double x) {
            const double e = std::exp(-x);
            return wa * d * w * w * std::abs(1.0 - x) * e + wv * d * d * w * w * x * x * e * e;
          },
          0.0, kFilterSpan);
    }
    default: return 0.0;  // a step: z_d' = z_d'' = 0 for t > 0
  }
}

double Reference::peak_speed() const { return std::sqrt(peak_of(0.0, 1.0)); }
double Reference::peak_acceleration() const { return peak_of(1.0, 0.0); }

ThrustLimits Reference::feedforward_range(const HeaveModel& m) const {
  const auto u = [&](double v, double a) { return m.inertia * a + m.drag * v * std::abs(v) + m.net_buoyancy; };
  switch (kind()) {
    case ReferenceKind::Plan:
    case ReferenceKind::Schedule: {
      ThrustLimits r{kInfinity, -kInfinity};
      const auto each = [&](double v, double a) {
        const double x = u(v, a);
        r.min = std::min(r.min, x);
        r.max = std::max(r.max, x);
      };
      if (const Plan* p = plan()) plan_extremes(*p, each); else reference_extremes(*schedule(), each);
      return r;
    }
    case ReferenceKind::Quintic: {
      const QuinticReference& q = *quintic();
      const double d = q.target_depth - q.start_depth, t = q.duration;
      if (!(t > 0) || d == 0) return {m.net_buoyancy, m.net_buoyancy};
      const auto g = [&](double s) { return m.inertia * d / (t * t) * q2(s) + m.drag * d * std::abs(d) / (t * t) * q1(s) * q1(s); };
      return {m.net_buoyancy + std::min(0.0, minimum(g, 0.0, 1.0)), m.net_buoyancy + std::max(0.0, maximum(g, 0.0, 1.0))};
    }
    case ReferenceKind::FilteredStep: {
      const FilteredStepReference& f = *filtered_step();
      const double d = f.target_depth - f.start_depth, w = f.natural_frequency;
      if (d == 0) return {m.net_buoyancy, m.net_buoyancy};
      const auto h = [&](double x) {
        const double e = std::exp(-x);
        return w * w * (m.inertia * d * (1.0 - x) * e + m.drag * d * std::abs(d) * x * x * e * e);
      };
      return {m.net_buoyancy + std::min(0.0, minimum(h, 0.0, kFilterSpan)),
              m.net_buoyancy + std::max(0.0, maximum(h, 0.0, kFilterSpan))};
    }
    default: return {m.net_buoyancy, m.net_buoyancy};
  }
}

}  // namespace heave
