#pragma once
// The sinusoids of W lanes' disturbances advanced by a recurrence over the stage times, one vector of
// lanes per component, so that one step of a component is one SIMD operation over the lanes. Every lane
// does the same operations in the same order: the values do not depend on W.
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

  // Places every lane's sinusoids at time t, with `half_step` [s] the stage spacing that follows. Each
  // component is then advanced by Reinsch's form of the three-term recurrence y_{k+1} = 2 cos(delta) y_k
  // - y_{k-1} (delta = omega half_step): the difference r_k = y_k - y_{k-1} is carried, r_{k+1} = r_k +
  // lambda y_k, y_{k+1} = y_k + r_{k+1}, lambda = -4 sin^2(delta / 2). One multiplication and two
  // additions per component and stage (a phasor rotation takes four and two), and for small delta its
  // rounding error grows like k eps, not k eps / delta as the plain recurrence's does.
  void anchor(double t, double half_step) {
    for (int i = 0; i < count_; ++i) {
      for (int l = 0; l < W; ++l) {
        const double a = amplitude_[i][l], w = omega_[i][l];
        const double theta = w * t + phase_[i][l];
        const double sin_half = std::sin(0.5 * w * half_step);
        value_[i][l] = a * std::sin(theta);
        // y_0 - y_{-1} = a (sin(theta) - sin(theta - delta)) = 2 a cos(theta - delta/2) sin(delta/2)
        difference_[i][l] = 2.0 * a * std::cos(theta - 0.5 * w * half_step) * sin_half;
        lambda_[i][l] = -4.0 * sin_half * sin_half;
      }
    }
  }

  // The disturbance of every lane at the next two stage times, t_mid and t_end (each half_step after
  // the one before), in one pass over the components: a component's state is loaded and stored once
  // per plant step. Two partial sums per stage, so that the additions are not one serial chain.
  [[gnu::always_inline]] void advance_step(double t_mid, double t_end, Lanes<W>& at_mid, Lanes<W>& at_end) {
    Lanes<W> mid_even{}, mid_odd{}, end_even{}, end_odd{};
    int i = 0;
    const auto two_stages = [&](int c, Lanes<W>& mid_sum, Lanes<W>& end_sum) {
      Lanes<W> y = value_[c], r = difference_[c];
      const Lanes<W> lambda = lambda_[c];
      r += lambda * y;
      y += r;
      mid_sum += y;
      r += lambda * y;
      y += r;
      end_sum += y;
      value_[c] = y;
      difference_[c] = r;
    };
    for (; i + 1 < count_; i += 2) {
      two_stages(i, mid_even, end_even);
      two_stages(i + 1, mid_odd, end_odd);
    }
    if (i < count_) two_stages(i, mid_even, end_even);
    at_mid = broadcast<W>(smooth_.smooth(t_mid)) + (mid_even + mid_odd);
    at_end = broadcast<W>(smooth_.smooth(t_end)) + (end_even + end_odd);
  }

 private:
  static constexpr int K = DisturbanceModel::kMaxComponents;
  const DisturbanceModel& smooth_;  // lane 0's: the constant and the ramp are every lane's
  int count_ = 0;
  std::array<Lanes<W>, K> amplitude_{}, omega_{}, phase_{}, value_{}, difference_{}, lambda_{};
};

}  // namespace heave
