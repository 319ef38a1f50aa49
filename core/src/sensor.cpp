#include "heave/sensor.hpp"

#include <cmath>

namespace heave {

VelocityEstimator::VelocityEstimator(const Config& c, const HeaveModel& nominal, double sample_period)
    : config_(c),
      inv_inertia_(1.0 / nominal.inertia),
      drag_(nominal.drag),
      buoyancy_(nominal.net_buoyancy),
      period_(sample_period) {
  gains(sample_period, l1_, l2_over_period_);
  alpha_ = -std::expm1(-c.bandwidth * sample_period);
}

void VelocityEstimator::gains(double period, double& l1, double& l2_over_period) const {
  // Both eigenvalues of (I - L C) A at p = exp(-bandwidth T): l1 = 1 - p^2, l2 = (1 - p)^2, written with
  // expm1 so that a small bandwidth T keeps its digits (1 - p = -expm1(-bandwidth T)).
  const double one_minus_p = -std::expm1(-config_.bandwidth * period);
  l1 = one_minus_p * (2.0 - one_minus_p);
  l2_over_period = one_minus_p * one_minus_p / period;
}

std::string_view name(VelocityEstimator::Kind kind) {
  switch (kind) {
    case VelocityEstimator::Kind::Observer: return "observer";
    case VelocityEstimator::Kind::DifferenceFilter: return "difference_filter";
    case VelocityEstimator::Kind::TrueVelocity: return "true_velocity";
  }
  return "unknown";
}

}  // namespace heave
