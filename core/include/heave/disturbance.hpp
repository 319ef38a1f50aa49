#pragma once
// The external force d(t) of the true plant a z'' + b z'|z'| + N = u + d(t) [N, down positive]:
//
//     d(t) = constant + ramp(t) + A sin(2 pi f t + phase) + sum_i A_r sin(2 pi f_i t + phase_i)
//
//   - constant: a steady force, e.g. the drag change a steady vertical current causes, or a ballast error.
//   - ramp: a change of buoyancy during the dive (hull compression, a pumped ballast): d goes linearly from
//     0 at `ramp_start` to `buoyancy_loss` at `ramp_end` and stays there (a step when they are equal). A loss
//     of buoyancy pushes down: positive.
//   - sine: the wave-induced heave force near the surface.
//   - random: seeded band-limited noise, a sum of M sinusoids with frequencies drawn one per sub-band of
//     [frequency_min, frequency_max] (stratified) and uniform phases, all of amplitude A_r = rms sqrt(2/M):
//     its spectrum lies in the band, its mean square is rms^2, and it is bounded by M A_r = rms sqrt(2 M).
// Every term is smooth in t and evaluated at the RK4 stage times, not held over a step.
//
// bound() is a sure bound of |d(t)| over all t: the D the sliding-mode gain needs to cover.
//
// For the simulator's inner loop the sinusoids are advanced as phasors rotated by a fixed half step (one
// complex multiplication per component and stage instead of a sine) and re-anchored exactly every
// kReanchorTicks controller ticks, which keeps the rounding drift below 1e-13 of the amplitude.
#include <array>
#include <cmath>
#include <cstdint>

#include "heave/simulation_limits.hpp"

namespace heave {

class DisturbanceModel {
 public:
  struct Sine {
    double amplitude = 0;  // A [N]
    double frequency = 0;  // f [Hz]
    double phase = 0;      // [rad]
  };
  struct RandomBand {
    double rms = 0;              // [N]; 0: off
    double frequency_min = 0.05; // [Hz]
    double frequency_max = 0.5;  // [Hz]
    int components = 16;         // M, 1..max_disturbance_components
    std::uint64_t seed = 1;      // draws frequencies and phases
  };
  struct Config {
    double constant = 0;       // [N]
    double buoyancy_loss = 0;  // final value of the ramp [N]
    double ramp_start = 0;     // [s]
    double ramp_end = 0;       // [s]
    Sine sine;
    RandomBand random;
  };

  static constexpr int kMaxComponents = kSimulationLimits.max_disturbance_components + 1;  // + the sine
  static constexpr int kReanchorTicks = 256;

  DisturbanceModel() = default;
  explicit DisturbanceModel(const Config& config);

  const Config& config() const { return config_; }

  // sup over t of |d(t)| [N].
  double bound() const;

  // d(t), evaluated directly (one sine per component).
  double at(double t) const { return smooth(t) + oscillation(t); }

  // --- sequential evaluation for the simulator ---
  // Places the phasors at time t, with `half_step` [s] the stage spacing of regular plant steps.
  void anchor(double t, double half_step);
  // d at the current phasor time + half_step, moving the phasors there. `t` is that time (for the
  // constant and ramp terms).
  double advance(double t) {
    double sum = smooth(t);
    for (int i = 0; i < count_; ++i) {
      const double c = cos_[i], s = sin_[i];
      cos_[i] = c * rot_cos_[i] - s * rot_sin_[i];
      sin_[i] = s * rot_cos_[i] + c * rot_sin_[i];
      sum += amplitude_[i] * sin_[i];
    }
    return sum;
  }
  bool oscillates() const { return count_ > 0; }

 private:
  template <int W>
  friend class DisturbanceLanes;  // the simulator's lanes (core/src/disturbance_lanes.hpp)

  double smooth(double t) const {
    if (config_.buoyancy_loss == 0) return config_.constant;
    double ramp;
    if (t >= config_.ramp_end) ramp = 1.0;
    else if (t <= config_.ramp_start) ramp = 0.0;
    else ramp = (t - config_.ramp_start) / (config_.ramp_end - config_.ramp_start);
    return config_.constant + config_.buoyancy_loss * ramp;
  }
  double oscillation(double t) const;

  Config config_;
  int count_ = 0;
  std::array<double, kMaxComponents> amplitude_{}, omega_{}, phase_{};  // [N], [rad/s], [rad]
  std::array<double, kMaxComponents> cos_{}, sin_{}, rot_cos_{}, rot_sin_{};
};

}  // namespace heave
