#include "heave/disturbance.hpp"

#include <algorithm>
#include <numbers>

#include "heave/random.hpp"

namespace heave {

DisturbanceModel::DisturbanceModel(const Config& config) : config_(config) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (config.sine.amplitude != 0) {
    amplitude_[0] = config.sine.amplitude;
    omega_[0] = kTwoPi * config.sine.frequency;
    phase_[0] = config.sine.phase;
    count_ = 1;
  }
  const RandomBand& r = config.random;
  if (r.rms > 0 && r.components > 0) {
    const int m = std::min(r.components, kSimulationLimits.max_disturbance_components);
    const double a = r.rms * std::sqrt(2.0 / m);
    const double width = (r.frequency_max - r.frequency_min) / m;
    Random rng(r.seed);
    for (int i = 0; i < m; ++i) {
      amplitude_[count_] = a;
      omega_[count_] = kTwoPi * (r.frequency_min + width * (i + rng.uniform()));
      phase_[count_] = kTwoPi * rng.uniform();
      ++count_;
    }
  }
}

double DisturbanceModel::bound() const {
  // The smooth part lies between constant and constant + buoyancy_loss.
  double b = std::max(std::abs(config_.constant), std::abs(config_.constant + config_.buoyancy_loss));
  for (int i = 0; i < count_; ++i) b += std::abs(amplitude_[i]);
  return b;
}

double DisturbanceModel::oscillation(double t) const {
  double sum = 0;
  for (int i = 0; i < count_; ++i) sum += amplitude_[i] * std::sin(omega_[i] * t + phase_[i]);
  return sum;
}

void DisturbanceModel::anchor(double t, double half_step) {
  for (int i = 0; i < count_; ++i) {
    const double theta = omega_[i] * t + phase_[i];
    cos_[i] = std::cos(theta);
    sin_[i] = std::sin(theta);
    rot_cos_[i] = std::cos(omega_[i] * half_step);
    rot_sin_[i] = std::sin(omega_[i] * half_step);
  }
}

}  // namespace heave
