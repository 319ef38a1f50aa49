#pragma once
// The sinusoids of W lanes' disturbances advanced as phasors (heave/disturbance.hpp), stored component
// by lane so that one rotation of a component is one SIMD operation over the lanes. Per lane the
// arithmetic is DisturbanceModel's own, in the same order: the lanes' values do not depend on W.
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
      HEAVE_LANES(W) {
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

  // DisturbanceModel::advance(t) of every lane into `d`.
  void advance(double t, Lanes<W>& d) {
    const double smooth = smooth_.smooth(t);
    HEAVE_LANES(W) d[l] = smooth;
    for (int i = 0; i < count_; ++i) {
      Lanes<W>& c = cos_[i];
      Lanes<W>& s = sin_[i];
      const Lanes<W>& rc = rot_cos_[i];
      const Lanes<W>& rs = rot_sin_[i];
      const Lanes<W>& a = amplitude_[i];
      HEAVE_LANES(W) {
        const double c0 = c[l], s0 = s[l];
        c[l] = c0 * rc[l] - s0 * rs[l];
        s[l] = s0 * rc[l] + c0 * rs[l];
        d[l] += a[l] * s[l];
      }
    }
  }

 private:
  static constexpr int K = DisturbanceModel::kMaxComponents;
  const DisturbanceModel& smooth_;  // lane 0's: the constant and the ramp are every lane's
  int count_ = 0;
  std::array<Lanes<W>, K> amplitude_{}, omega_{}, phase_{}, cos_{}, sin_{}, rot_cos_{}, rot_sin_{};
};

}  // namespace heave
