#pragma once
// The sinusoids of W lanes' disturbances advanced as phasors (heave/disturbance.hpp), one vector of
// lanes per component, so that one rotation of a component is one SIMD operation over the lanes. Per
// lane the arithmetic is DisturbanceModel's own, in the same order: the values do not depend on W.
#include <array>
#include <cmath>

#include "heave/disturbance.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class DisturbanceLanes {
 public:
  // The lanes' models differ in their sinusoids' phases and frequencies only: the same number of
  // components, the same constant and ramp (a Monte-Carlo varies the phase and the random seed).
  explicit DisturbanceLanes(const std::array<const DisturbanceModel*, W>& models) : smooth_(*models[0]) {
    count_ = models[0]->count_;
    for (int i = 0; i < count_; ++i) {
      for (int l = 0; l < W; ++l) {
        amplitude_[i][l] = models[l]->amplitude_[i];
        omega_[i][l] = models[l]->omega_[i];
        phase_[i][l] = models[l]->phase_[i];
      }
    }
  }

  bool oscillates() const { return count_ > 0; }

  // DisturbanceModel::anchor, lane by lane.
  void anchor(double t, double half_step) {
    for (int i = 0; i < count_; ++i) {
      for (int l = 0; l < W; ++l) {
        const double theta = omega_[i][l] * t + phase_[i][l];
        cos_[i][l] = std::cos(theta);
        sin_[i][l] = std::sin(theta);
        rot_cos_[i][l] = std::cos(omega_[i][l] * half_step);
        rot_sin_[i][l] = std::sin(omega_[i][l] * half_step);
      }
    }
  }

  // DisturbanceModel::advance(t) of every lane.
  [[gnu::always_inline]] Lanes<W> advance(double t) {
    Lanes<W> d = broadcast<W>(smooth_.smooth(t));
    for (int i = 0; i < count_; ++i) {
      const Lanes<W> c = cos_[i], s = sin_[i];
      cos_[i] = c * rot_cos_[i] - s * rot_sin_[i];
      sin_[i] = s * rot_cos_[i] + c * rot_sin_[i];
      d += amplitude_[i] * sin_[i];
    }
    return d;
  }

 private:
  static constexpr int K = DisturbanceModel::kMaxComponents;
  const DisturbanceModel& smooth_;  // lane 0's: the constant and the ramp are every lane's
  int count_ = 0;
  std::array<Lanes<W>, K> amplitude_{}, omega_{}, phase_{}, cos_{}, sin_{}, rot_cos_{}, rot_sin_{};
};

}  // namespace heave
