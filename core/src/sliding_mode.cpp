// The sliding-mode tracking controller; the derivation is in heave/controllers.hpp.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "heave/controllers.hpp"

namespace heave {

SlidingModeController::SlidingModeController(const Config& config, const HeaveModel& nominal)
    : config_(config), nominal_(nominal) {
  const Uncertainty& u = config.uncertainty;
  inertia_max_ = u.inertia_max > 0 ? u.inertia_max : nominal.inertia + u.inertia;
  inv_layer_ = config.boundary_layer > 0 ? 1.0 / config.boundary_layer : 0.0;
}

double SlidingModeController::error_bound() const {
  if (config_.switching == Switching::Sign) return 0.0;
  const double phi_over_lambda = config_.boundary_layer / config_.lambda;
  return config_.surface == Surface::Integral ? 2.0 * phi_over_lambda / std::numbers::e : phi_over_lambda;
}

std::string_view name(SlidingModeController::Surface s) {
  switch (s) {
    case SlidingModeController::Surface::Proportional: return "proportional";
    case SlidingModeController::Surface::Integral: return "integral";
  }
  return "unknown";
}

std::string_view name(SlidingModeController::Switching s) {
  switch (s) {
    case SlidingModeController::Switching::BoundaryLayer: return "boundary_layer";
    case SlidingModeController::Switching::Sign: return "sign";
  }
  return "unknown";
}

std::string_view name(SlidingModeController::GainMode g) {
  switch (g) {
    case SlidingModeController::GainMode::FromBounds: return "from_bounds";
    case SlidingModeController::GainMode::Fixed: return "fixed";
  }
  return "unknown";
}

std::string_view name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::SlidingMode: return "sliding_mode";
    case ControllerKind::Pid: return "pid";
    case ControllerKind::Feedforward: return "feedforward";
  }
  return "unknown";
}

}  // namespace heave
