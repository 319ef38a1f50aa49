#pragma once
// The sinusoids of W lanes' disturbances advanced by a recurrence over the stage times, one vector of
// lanes per component, so that one step of a component is one SIMD operation over the lanes. Every lane
// does the same operations in the same order: the values do not depend on W.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "heave/disturbance.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class DisturbanceLanes {
 public:
  // The lanes' models differ in their sinusoids' phases and frequencies only: the same number of
  // components, the same constant and ramp (a Monte-Carlo varies the phase and the random seed).
  // `nodes`: where the recurrence runs (nodes() below), the same for all lanes.
  DisturbanceLanes(const std::array<const DisturbanceModel*, W>& models, int nodes)
      : smooth_(*models[0]), nodes_(nodes) {
    count_ = models[0]->count_;
    for (int i = 0; i < count_; ++i) {
      for (int l = 0; l < W; ++l) {
        amplitude_[i][l] = models[l]->amplitude_[i];
        omega_[i][l] = models[l]->omega_[i];
        phase_[i][l] = models[l]->phase_[i];
      }
    }
  }

  // Whether the sinusoids' sum S may be taken between nodes `span` [s] apart from the cubic through its
  // values at the four nearest nodes: at a fraction x of the way from node k to node k + 1 the Lagrange
  // weights of S_{k-1} .. S_{k+2} are, at x = 1/2, (-1, 9, 9, -1)/16, at x = 1/4, (-7, 105, 35, -5)/128,
  // at x = 3/4, (-5, 35, 105, -7)/128. Its error is at most (3/128) span^4 max|S^(4)| <= (3/128) span^4
  // sum_i |A_i| w_i^4; with every random frequency taken as frequency_max (the draws lie below it) the
  // bound is a function of the configuration alone, the same for every run of a Monte-Carlo. Allowed
  // when it is at most 1e-10 of sum_i |A_i| (the sinusoids' bound): the force then differs from the
  // exact sum by less than 1e-10 of its scale, far inside RK4's own error, of the same order h^4.
  static bool interpolates(const DisturbanceModel::Config& c, double span) {
    const double two_pi = 2.0 * std::numbers::pi;
    double amplitudes = 0, fourth = 0;  // sum |A_i|, and a bound of sum |A_i| w_i^4
    if (c.sine.amplitude != 0) {
      const double ws = two_pi * c.sine.frequency;
      amplitudes += std::abs(c.sine.amplitude);
      fourth += std::abs(c.sine.amplitude) * ws * ws * ws * ws;
    }
    const DisturbanceModel::RandomBand& r = c.random;
    if (r.rms > 0 && r.components > 0) {
      const int m = std::min(r.components, kSimulationLimits.max_disturbance_components);
      const double total = m * (r.rms * std::sqrt(2.0 / m));
      const double wr = two_pi * r.frequency_max;
      amplitudes += total;
      fourth += total * wr * wr * wr * wr;
    }
    const double span4 = span * span * span * span;
    return amplitudes > 0 && 3.0 / 128.0 * span4 * fourth <= 1e-10 * amplitudes;
  }

  // Where the recurrence runs for plant steps of `step` [s]: 2, every other step end (the midpoints and
  // the odd ends interpolated), when interpolates(2 step); else 1, every step end (the midpoints
  // interpolated), when interpolates(step); else 0, at every stage time (nothing interpolated). Each
  // level halves the recurrence's points, the larger part of a Monte-Carlo step.
  static int nodes(const DisturbanceModel::Config& c, double step) {
    return interpolates(c, 2.0 * step) ? 2 : interpolates(c, step) ? 1 : 0;
  }

  bool oscillates() const { return count_ > 0; }
  int node_steps() const { return nodes_; }

  // Places every lane's sinusoids at time t, with `step` [s] the plant step that follows. Each component
  // is then advanced by Reinsch's form of the three-term recurrence y_{k+1} = 2 cos(delta) y_k - y_{k-1}
  // (delta = omega times the spacing: half a step, or nodes() steps): the difference
  // r_k = y_k - y_{k-1} is carried, r_{k+1} = r_k + lambda y_k, y_{k+1} = y_k + r_{k+1}, lambda = -4
  // sin^2(delta / 2). One multiplication and two additions per component and point (a phasor rotation
  // takes four and two), and for small delta its rounding error grows like k eps, not k eps / delta as
  // the plain recurrence's does.
  void anchor(double t, double step) {
    const double spacing = nodes_ > 0 ? nodes_ * step : 0.5 * step;
    if (spacing != spacing_) {  // lambda depends on the spacing only: once for the regular steps
      spacing_ = spacing;
      for (int i = 0; i < count_; ++i) {
        for (int l = 0; l < W; ++l) {
          sin_half_[i][l] = std::sin(0.5 * omega_[i][l] * spacing);
          lambda_[i][l] = -4.0 * sin_half_[i][l] * sin_half_[i][l];
        }
      }
    }
    // Interpolating, the recurrence starts a node before t and runs two nodes ahead: the window holds
    // the sums at t - spacing, t, t + spacing, t + 2 spacing.
    const double start = nodes_ > 0 ? t - spacing : t;
    for (int i = 0; i < count_; ++i) {
      for (int l = 0; l < W; ++l) {
        const double a = amplitude_[i][l], w = omega_[i][l];
        const double theta = w * start + phase_[i][l];
        value_[i][l] = a * std::sin(theta);
        // y_0 - y_{-1} = a (sin(theta) - sin(theta - delta)) = 2 a cos(theta - delta/2) sin(delta/2)
        difference_[i][l] = 2.0 * a * std::cos(theta - 0.5 * w * spacing) * sin_half_[i][l];
      }
    }
    if (nodes_ > 0) {
      window_[0] = sum_of_values();
      sums_ahead(3, &window_[1]);
      second_ = false;
    }
  }

  // The most plant steps advance_steps() takes at once.
  static constexpr int kMaxSteps = 16;

  // The disturbance of every lane at the next two stage times, t_mid and t_end (each half a step after
  // the one before).
  [[gnu::always_inline]] void advance_step(double t_mid, double t_end, Lanes<W>& at_mid, Lanes<W>& at_end) {
    advance_steps(1, &t_mid, &t_end, &at_mid, &at_end);
  }

  // advance_step() for m <= kMaxSteps plant steps in a row, their stage times t_mid[i] and t_end[i]. The
  // components are advanced over all m steps in blocks of 8, whose states stay in registers: the sum at
  // a point is the blocks' partial sums (each in component order) added in block order.
  [[gnu::always_inline]] void advance_steps(int m, const double* t_mid, const double* t_end, Lanes<W>* at_mid,
                                            Lanes<W>* at_end) {
    if (nodes_ == 2) {
      // A pair of steps spans nodes k to k + 1: the first's stages at x = 1/4 and 1/2, the second's at
      // 3/4 and at node k + 1 itself.
      Lanes<W> ahead[kMaxSteps]{};
      int used = 0;
      sums_ahead((m + (second_ ? 1 : 0)) / 2, ahead);
      const std::array<Lanes<W>, 4>& c = window_;
      for (int i = 0; i < m; ++i) {
        Lanes<W> mid, end;
        if (!second_) {
          mid = ((105.0 * c[1] + 35.0 * c[2]) - (7.0 * c[0] + 5.0 * c[3])) * 0.0078125;
          end = (9.0 * (c[1] + c[2]) - (c[0] + c[3])) * 0.0625;
        } else {
          mid = ((35.0 * c[1] + 105.0 * c[2]) - (5.0 * c[0] + 7.0 * c[3])) * 0.0078125;
          end = c[2];
          window_[0] = window_[1];
          window_[1] = window_[2];
          window_[2] = window_[3];
          window_[3] = ahead[used++];
        }
        second_ = !second_;
        at_mid[i] = broadcast<W>(smooth_.smooth(t_mid[i])) + mid;
        at_end[i] = broadcast<W>(smooth_.smooth(t_end[i])) + end;
      }
      return;
    }
    if (nodes_ == 1) {
      Lanes<W> ahead[kMaxSteps]{};
      sums_ahead(m, ahead);
      for (int i = 0; i < m; ++i) {
        const Lanes<W> mid = (9.0 * (window_[1] + window_[2]) - (window_[0] + window_[3])) * 0.0625;
        at_mid[i] = broadcast<W>(smooth_.smooth(t_mid[i])) + mid;
        at_end[i] = broadcast<W>(smooth_.smooth(t_end[i])) + window_[2];
        window_[0] = window_[1];
        window_[1] = window_[2];
        window_[2] = window_[3];
        window_[3] = ahead[i];
      }
      return;
    }
    Lanes<W> points[2 * kMaxSteps];
    sums_ahead(2 * m, points);
    for (int i = 0; i < m; ++i) {
      at_mid[i] = broadcast<W>(smooth_.smooth(t_mid[i])) + points[2 * i];
      at_end[i] = broadcast<W>(smooth_.smooth(t_end[i])) + points[2 * i + 1];
    }
  }

 private:
  static constexpr int kBlock = 8;

  // The components' sum at the recurrence's point (anchor), summed as sums_ahead() sums.
  Lanes<W> sum_of_values() const {
    Lanes<W> sum{};
    for (int b = 0; b < count_; b += kBlock) {
      Lanes<W> part = value_[b];
      for (int i = b + 1; i < std::min(b + kBlock, count_); ++i) part += value_[i];
      sum += part;
    }
    return sum;
  }

  // The sums at the recurrence's next p points.
  [[gnu::always_inline]] void sums_ahead(int p, Lanes<W>* out) {
    for (int k = 0; k < p; ++k) out[k] = Lanes<W>{};
    for (int b = 0; b < count_; b += kBlock) {
      switch (std::min(kBlock, count_ - b)) {
        case 8: block<8>(b, p, out); break;
        case 7: block<7>(b, p, out); break;
        case 6: block<6>(b, p, out); break;
        case 5: block<5>(b, p, out); break;
        case 4: block<4>(b, p, out); break;
        case 3: block<3>(b, p, out); break;
        case 2: block<2>(b, p, out); break;
        default: block<1>(b, p, out); break;
      }
    }
  }

  // Components b .. b + B - 1 over p points, their partial sum added to out[k].
  template <int B>
  [[gnu::always_inline]] void block(int b, int p, Lanes<W>* out) {
    Lanes<W> y[B], r[B], lambda[B];
    for (int i = 0; i < B; ++i) {
      y[i] = value_[b + i];
      r[i] = difference_[b + i];
      lambda[i] = lambda_[b + i];
    }
    for (int k = 0; k < p; ++k) {
      for (int i = 0; i < B; ++i) {
        r[i] += lambda[i] * y[i];
        y[i] += r[i];
      }
      Lanes<W> part = y[0];
      for (int i = 1; i < B; ++i) part += y[i];
      out[k] += part;
    }
    for (int i = 0; i < B; ++i) {
      value_[b + i] = y[i];
      difference_[b + i] = r[i];
    }
  }

  static constexpr int K = DisturbanceModel::kMaxComponents;
  const DisturbanceModel& smooth_;  // lane 0's: the constant and the ramp are every lane's
  int nodes_ = 0;
  bool second_ = false;  // nodes_ 2: the next step is the second of its pair
  int count_ = 0;
  std::array<Lanes<W>, K> amplitude_{}, omega_{}, phase_{}, value_{}, difference_{}, lambda_{};
  std::array<Lanes<W>, K> sin_half_{};
  double spacing_ = -1;  // of lambda_ and sin_half_ [s]
  std::array<Lanes<W>, 4> window_{};  // interpolating: the sums at nodes k - 1 .. k + 2
};

}  // namespace heave
