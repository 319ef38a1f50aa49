#include "heave/model.hpp"

#include <algorithm>
#include <cmath>

#include "heave/limits.hpp"

namespace heave {
namespace {

bool finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

ReturnCode validate(const PhysicalParameters& p) {
  const ValidRange& r = kValidRange;
  if (!finite({p.mass, p.added_mass, p.drag, p.weight, p.buoyancy})) return ReturnCode::NonFiniteInput;
  if (!(p.mass > 0 && p.mass <= r.mass) || !(p.added_mass >= 0 && p.added_mass <= r.mass) ||
      !(p.weight >= 0 && p.weight <= r.force) || !(p.buoyancy >= 0 && p.buoyancy <= r.force)) {
    return ReturnCode::MassOutOfRange;
  }
  return HeaveModel::from_physical(p).validate();
}

ReturnCode HeaveModel::validate() const {
  const ValidRange& r = kValidRange;
  if (!finite({inertia, drag, net_buoyancy})) return ReturnCode::NonFiniteInput;
  if (!(inertia >= r.inertia_min && inertia <= r.inertia_max)) return ReturnCode::InertiaOutOfRange;
  if (!(drag >= r.drag_min && drag <= r.drag_max)) return ReturnCode::DragOutOfRange;
  if (!(std::abs(net_buoyancy) <= r.force)) return ReturnCode::ForceOutOfRange;
  return ReturnCode::Ok;
}

ReturnCode validate(const HeaveModel& model, const ThrustLimits& thrust) {
  if (const ReturnCode c = model.validate(); c != ReturnCode::Ok) return c;
  const ValidRange& r = kValidRange;
  if (!finite({thrust.min, thrust.max})) return ReturnCode::NonFiniteInput;
  if (std::abs(thrust.min) > r.force || std::abs(thrust.max) > r.force) return ReturnCode::ForceOutOfRange;
  if (!(thrust.min < thrust.max)) return ReturnCode::ThrustBoundsInverted;
  const double n = model.net_buoyancy;
  if (!(thrust.min < n && n < thrust.max)) return ReturnCode::HoverImpossible;
  const double scale = std::max({std::abs(thrust.min), std::abs(thrust.max), std::abs(n)});
  if (std::min(thrust.max - n, n - thrust.min) < r.min_net_force_ratio * scale) {
    return ReturnCode::NetForceTooSmall;
  }
  return ReturnCode::Ok;
}

}  // namespace heave
