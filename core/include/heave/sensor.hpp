#pragma once
// What the controller knows of the vehicle: a depth sensor and a velocity estimate built from it. The
// controller never reads the true velocity unless VelocityEstimator::Kind::TrueVelocity is chosen, which
// exists for verification only (the "perfect sensing" of the conservation tests).
//
// Depth sensor: y_k = z(t_k) + bias + noise_k, noise white Gaussian with standard deviation `noise`,
// sampled every `ticks` controller ticks (the controller rate divided by the sensor rate); between
// samples the last one is held.
//
// Velocity estimators (the controller runs them at every tick; h the time since the previous tick,
// T_s the sensor period):
//   - Observer (default): a Luenberger observer on the nominal model with the thrust the controller
//     commanded (after saturation), so it knows the dynamics but not the truth:
//         predict  a_h = (u - b_h v|v| - N_h)/a_h,  z += h v + h^2 a_h/2,  v += h a_h   (every tick)
//         correct  r = y - z,  z += l1 r,  v += (l2/T_s) r                               (every sample)
//     The gains place both eigenvalues of the error map (I - L C) A, A = [1 T_s; 0 1], at
//     p = exp(-bandwidth T_s): its characteristic polynomial is x^2 - (2 - l1 - l2) x + (1 - l1), so
//     l1 = 1 - p^2 and l2 = (1 - p)^2. Stable for every bandwidth and sample rate.
//   - DifferenceFilter: v = low-pass of (y_k - y_{k-1})/T_s, first order with cutoff `bandwidth` [rad/s]
//     (alpha = 1 - exp(-bandwidth T_s)); depth = the last sample. Model-free, lags by about 1/bandwidth.
//   - TrueVelocity: depth = the last sample, velocity = the plant's, exactly.
// Both estimators start from the first sample and the reference's initial velocity.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "heave/model.hpp"
#include "heave/random.hpp"

namespace heave {

class DepthSensor {
 public:
  struct Config {
    double rate = 0;         // samples per second [Hz]; 0: one at every controller tick
    double noise = 0;        // standard deviation [m]
    double bias = 0;         // [m]
    std::uint64_t seed = 1;  // of the noise sequence
  };

  DepthSensor() : rng_(1) {}
  explicit DepthSensor(const Config& c) : config_(c), rng_(c.seed) {}
  const Config& config() const { return config_; }
  bool exact() const { return config_.noise == 0 && config_.bias == 0; }

  double sample(double true_depth) {
    return true_depth + config_.bias + (config_.noise > 0 ? config_.noise * rng_.normal() : 0.0);
  }

 private:
  Config config_;
  Random rng_;
};

class VelocityEstimator {
 public:
  enum class Kind : unsigned char { Observer, DifferenceFilter, TrueVelocity };
  struct Config {
    Kind kind = Kind::Observer;
    double bandwidth = 10;  // [rad/s]: the observer's double pole, or the filter's cutoff
  };

  VelocityEstimator() = default;
  // `sample_period` T_s [s] of the depth sensor; `nominal` the controller's model.
  VelocityEstimator(const Config& c, const HeaveModel& nominal, double sample_period);

  void start(double first_sample, double velocity_guess) {
    depth_ = first_sample;
    velocity_ = velocity_guess;
    last_sample_ = first_sample;
  }

  // Propagates over h [s] under the held command u [N] (Observer only).
  void predict(double h, double u) {
    if (config_.kind != Kind::Observer) return;
    const double damping = h * drag_ * std::abs(velocity_) * inv_inertia_;
    if (damping < 0.5) {
      const double acc = (u - drag_ * velocity_ * std::abs(velocity_) - buoyancy_) * inv_inertia_;
      depth_ += h * (velocity_ + 0.5 * h * acc);
      velocity_ += h * acc;
    } else {
      // The explicit step is unstable once h b |v| / a passes 1, which a noisy depth can push the
      // estimate to; linearly implicit in the drag, the prediction stays bounded at any speed.
      const double v = (velocity_ + h * (u - buoyancy_) * inv_inertia_) / (1 + damping);
      depth_ += 0.5 * h * (velocity_ + v);
      velocity_ = v;
    }
  }

  // A new depth sample y [m], `elapsed` [s] after the previous one: the sensor period, except for the
  // extra samples of reference-synchronised ticks, for which the gains are recomputed. An interval within
  // 1e-9 relative of the period is the period (a simulator's tick times differ from multiples of it by
  // an ulp or so; the gains would be recomputed, an expm1, at every sample).
  void correct(double y, double elapsed) {
    if (std::abs(elapsed - period_) <= 1e-9 * period_) elapsed = period_;
    switch (config_.kind) {
      case Kind::Observer: {
        double l1, l2;
        observer_gains(elapsed, l1, l2);
        const double r = y - depth_;
        depth_ += l1 * r;
        velocity_ += l2 * r;
        break;
      }
      case Kind::DifferenceFilter: {
        const double alpha = elapsed == period_ ? alpha_ : -std::expm1(-config_.bandwidth * elapsed);
        velocity_ += alpha * ((y - last_sample_) / elapsed - velocity_);
        depth_ = y;
        break;
      }
      case Kind::TrueVelocity: depth_ = y; break;
    }
    last_sample_ = y;
  }

  // The observer's gains l1 and l2/T for a sample interval `elapsed` [s]: the precomputed ones within
  // 1e-9 relative of the period, as correct() uses them.
  void observer_gains(double elapsed, double& l1, double& l2_over_period) const {
    if (std::abs(elapsed - period_) <= 1e-9 * period_) {
      l1 = l1_;
      l2_over_period = l2_over_period_;
    } else {
      gains(elapsed, l1, l2_over_period);
    }
  }

  // TrueVelocity only: the plant's velocity at this tick.
  void set_true_velocity(double v) {
    if (config_.kind == Kind::TrueVelocity) velocity_ = v;
  }

  double depth() const { return depth_; }        // [m]
  double velocity() const { return velocity_; }  // [m/s]
  const Config& config() const { return config_; }

 private:
  Config config_;
  double inv_inertia_ = 0, drag_ = 0, buoyancy_ = 0;
  // Observer gains l1 and l2/T for a sample interval T [s] (derivation above).
  void gains(double period, double& l1, double& l2_over_period) const;

  double period_ = 0;  // T_s [s]
  double l1_ = 0, l2_over_period_ = 0, alpha_ = 0;
  double depth_ = 0, velocity_ = 0, last_sample_ = 0;
};

std::string_view name(VelocityEstimator::Kind kind);  // "observer", "difference_filter", "true_velocity"

}  // namespace heave
