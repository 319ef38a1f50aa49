#pragma once
// The models the Monte-Carlo benchmark's reference loop (bench/reference_campaign.hpp) calls per step,
// frozen as they were on main at 80aabce (2026-12-18): the random generator, the depth sensor, the
// velocity estimator, the disturbance (phasor form), the thruster and the three controllers. Copies,
// not the shared classes, so that speeding up the shared code cannot speed up the reference too and
// shrink the measured ratio (as bench/reference/v1 does for the planner). They read the shared
// configuration structs (heave::X::Config) and nothing else of core per step; the reference trajectory
// (Reference::at, the plan's closed form) and the per-run set-up (validate, grid, run_config) are still
// core's, unchanged by issue 16.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "heave/actuator.hpp"
#include "heave/controllers.hpp"
#include "heave/disturbance.hpp"
#include "heave/random.hpp"
#include "heave/sensor.hpp"

namespace heave::reference_loop {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    const std::uint64_t out = heave::splitmix64(state_);
    state_ += 0x9E3779B97F4A7C15ull;
    return out;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double theta = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(theta);
    has_spare_ = true;
    return r * std::cos(theta);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0;
  bool has_spare_ = false;
};

class DepthSensor {
 public:
  using Config = heave::DepthSensor::Config;
  explicit DepthSensor(const Config& c) : config_(c), rng_(c.seed) {}
  double sample(double true_depth) {
    return true_depth + config_.bias + (config_.noise > 0 ? config_.noise * rng_.normal() : 0.0);
  }

 private:
  Config config_;
  Random rng_;
};

class VelocityEstimator {
 public:
  using Kind = heave::VelocityEstimator::Kind;
  using Config = heave::VelocityEstimator::Config;
  VelocityEstimator(const Config& c, const HeaveModel& nominal, double sample_period)
      : config_(c),
        inv_inertia_(1.0 / nominal.inertia),
        drag_(nominal.drag),
        buoyancy_(nominal.net_buoyancy),
        period_(sample_period) {
    gains(sample_period, l1_, l2_over_period_);
    alpha_ = -std::expm1(-c.bandwidth * sample_period);
  }
  void start(double first_sample, double velocity_guess) {
    depth_ = first_sample;
    velocity_ = velocity_guess;
    last_sample_ = first_sample;
  }
  void predict(double h, double u) {
    if (config_.kind != Kind::Observer) return;
    const double damping = h * drag_ * std::abs(velocity_) * inv_inertia_;
    if (damping < 0.5) {
      const double acc = (u - drag_ * velocity_ * std::abs(velocity_) - buoyancy_) * inv_inertia_;
      depth_ += h * (velocity_ + 0.5 * h * acc);
      velocity_ += h * acc;
    } else {
      const double v = (velocity_ + h * (u - buoyancy_) * inv_inertia_) / (1 + damping);
      depth_ += 0.5 * h * (velocity_ + v);
      velocity_ = v;
    }
  }
  void correct(double y, double elapsed) {
    switch (config_.kind) {
      case Kind::Observer: {
        double l1 = l1_, l2 = l2_over_period_;
        if (elapsed != period_) gains(elapsed, l1, l2);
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
  void set_true_velocity(double v) {
    if (config_.kind == Kind::TrueVelocity) velocity_ = v;
  }
  double depth() const { return depth_; }
  double velocity() const { return velocity_; }

 private:
  void gains(double period, double& l1, double& l2_over_period) const {
    const double one_minus_p = -std::expm1(-config_.bandwidth * period);
    l1 = one_minus_p * (2.0 - one_minus_p);
    l2_over_period = one_minus_p * one_minus_p / period;
  }
  Config config_;
  double inv_inertia_ = 0, drag_ = 0, buoyancy_ = 0;
  double period_ = 0;
  double l1_ = 0, l2_over_period_ = 0, alpha_ = 0;
  double depth_ = 0, velocity_ = 0, last_sample_ = 0;
};

class DisturbanceModel {
 public:
  using Config = heave::DisturbanceModel::Config;
  static constexpr int kMaxComponents = heave::DisturbanceModel::kMaxComponents;
  static constexpr int kReanchorTicks = 256;

  explicit DisturbanceModel(const Config& config) : config_(config) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    if (config.sine.amplitude != 0) {
      amplitude_[0] = config.sine.amplitude;
      omega_[0] = kTwoPi * config.sine.frequency;
      phase_[0] = config.sine.phase;
      count_ = 1;
    }
    const auto& r = config.random;
    if (r.rms > 0 && r.components > 0) {
      const int m = std::min(r.components, kMaxComponents - 1);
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
  double bound() const {
    double b = std::max(std::abs(config_.constant), std::abs(config_.constant + config_.buoyancy_loss));
    for (int i = 0; i < count_; ++i) b += std::abs(amplitude_[i]);
    return b;
  }
  double at(double t) const {
    double sum = 0;
    for (int i = 0; i < count_; ++i) sum += amplitude_[i] * std::sin(omega_[i] * t + phase_[i]);
    return smooth(t) + sum;
  }
  void anchor(double t, double half_step) {
    for (int i = 0; i < count_; ++i) {
      const double theta = omega_[i] * t + phase_[i];
      cos_[i] = std::cos(theta);
      sin_[i] = std::sin(theta);
      rot_cos_[i] = std::cos(omega_[i] * half_step);
      rot_sin_[i] = std::sin(omega_[i] * half_step);
    }
  }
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
  double smooth(double t) const {
    if (config_.buoyancy_loss == 0) return config_.constant;
    double ramp;
    if (t >= config_.ramp_end) ramp = 1.0;
    else if (t <= config_.ramp_start) ramp = 0.0;
    else ramp = (t - config_.ramp_start) / (config_.ramp_end - config_.ramp_start);
    return config_.constant + config_.buoyancy_loss * ramp;
  }
  Config config_;
  int count_ = 0;
  std::array<double, kMaxComponents> amplitude_{}, omega_{}, phase_{};
  std::array<double, kMaxComponents> cos_{}, sin_{}, rot_cos_{}, rot_sin_{};
};

class ThrusterModel {
 public:
  using Config = heave::ThrusterModel::Config;
  explicit ThrusterModel(const Config& c) : config_(c) {}
  double saturate(double command) const { return std::clamp(command, config_.min, config_.max); }
  bool ideal() const { return config_.time_constant == 0 && config_.rate_limit == 0; }
  double decay(double dt) const { return config_.time_constant > 0 ? std::exp(-dt / config_.time_constant) : 0.0; }
  double start(double thrust, double c) const { return ideal() ? c : thrust; }
  double advance(double thrust, double c, double dt, double decay_dt) const {
    const double tau = config_.time_constant, rate = config_.rate_limit;
    const double gap = c - thrust;
    if (rate > 0) {
      const double ramp_gap = rate * tau;
      const double excess = std::abs(gap) - ramp_gap;
      if (excess > 0) {
        const double ramp_time = excess / rate;
        const double dir = gap > 0 ? 1.0 : -1.0;
        if (dt <= ramp_time) return thrust + dir * rate * dt;
        if (tau == 0) return c;
        return c - dir * ramp_gap * std::exp(-(dt - ramp_time) / tau);
      }
      if (tau == 0) return c;
    } else if (tau == 0) {
      return c;
    }
    return c - gap * decay_dt;
  }

 private:
  Config config_;
};

class SlidingModeController {
 public:
  using Surface = heave::SlidingModeController::Surface;
  using Switching = heave::SlidingModeController::Switching;
  using GainMode = heave::SlidingModeController::GainMode;
  using Config = heave::SlidingModeController::Config;

  SlidingModeController(const Config& config, const HeaveModel& nominal) : config_(config), nominal_(nominal) {
    const Uncertainty& u = config.uncertainty;
    inertia_max_ = u.inertia_max > 0 ? u.inertia_max : nominal.inertia + u.inertia;
    inv_layer_ = config.boundary_layer > 0 ? 1.0 / config.boundary_layer : 0.0;
  }
  ControlOutput update(const ControlInput& in) {
    const ReferencePoint& r = in.reference;
    const double lambda = config_.lambda;
    const double e = in.depth - r.depth;
    const double ed = in.velocity - r.velocity;
    double s, zr;
    if (config_.surface == Surface::Integral) {
      if (started_ && !in.saturated) integral_ += 0.5 * (e + last_error_) * in.dt;
      s = ed + 2.0 * lambda * e + lambda * lambda * integral_;
      zr = r.acceleration - 2.0 * lambda * ed - lambda * lambda * e;
    } else {
      s = ed + lambda * e;
      zr = r.acceleration - lambda * ed;
    }
    last_error_ = e;
    started_ = true;
    const double k = config_.gain_mode == GainMode::Fixed ? config_.gain : gain_from_bounds(zr, in.velocity);
    double sw;
    if (config_.switching == Switching::Sign) {
      sw = s > 0 ? 1.0 : s < 0 ? -1.0 : 0.0;
    } else {
      sw = std::clamp(s * inv_layer_, -1.0, 1.0);
    }
    const double u = nominal_.inertia * zr + nominal_.drag * in.velocity * std::abs(in.velocity) +
                     nominal_.net_buoyancy - k * sw;
    return {u, s, k};
  }
  double gain_from_bounds(double reference_acceleration, double velocity) const {
    const Uncertainty& u = config_.uncertainty;
    return u.inertia * std::abs(reference_acceleration) + u.drag * velocity * velocity + u.net_buoyancy +
           u.disturbance + inertia_max_ * u.eta;
  }
  double error_bound() const {
    if (config_.switching == Switching::Sign) return 0.0;
    const double phi_over_lambda = config_.boundary_layer / config_.lambda;
    return config_.surface == Surface::Integral ? 2.0 * phi_over_lambda / std::numbers::e : phi_over_lambda;
  }
  double inertia_max() const { return inertia_max_; }
  const Config& config() const { return config_; }

 private:
  Config config_;
  HeaveModel nominal_;
  double inertia_max_ = 0;
  double inv_layer_ = 0;
  double integral_ = 0;
  double last_error_ = 0;
  bool started_ = false;
};

class PidController {
 public:
  using AntiWindup = heave::PidController::AntiWindup;
  using Config = heave::PidController::Config;
  PidController(const Config& config, const HeaveModel& nominal, double output_min, double output_max)
      : config_(config), nominal_(nominal), min_(output_min), max_(output_max) {
    if (config.tracking_gain > 0) {
      tracking_gain_ = config.tracking_gain;
    } else if (config.kd > 0 && config.ki > 0) {
      tracking_gain_ = std::sqrt(config.ki / config.kd);
    } else if (config.kp > 0) {
      tracking_gain_ = config.ki / config.kp;
    }
  }
  ControlOutput update(const ControlInput& in) {
    const ReferencePoint& r = in.reference;
    const double error = r.depth - in.depth;
    if (started_) {
      double rate = config_.ki * last_error_;
      switch (config_.anti_windup) {
        case AntiWindup::None: break;
        case AntiWindup::Clamping:
          if ((last_raw_ > max_ && last_error_ > 0) || (last_raw_ < min_ && last_error_ < 0)) rate = 0;
          break;
        case AntiWindup::BackCalculation: rate += tracking_gain_ * (last_output_ - last_raw_); break;
      }
      integral_ += rate * in.dt;
    }
    double u = config_.kp * error + integral_ + config_.kd * (r.velocity - in.velocity);
    if (config_.hover_feedforward) u += nominal_.net_buoyancy;
    if (config_.trajectory_feedforward) {
      u += nominal_.inertia * r.acceleration + nominal_.drag * r.velocity * std::abs(r.velocity);
    }
    last_error_ = error;
    last_raw_ = u;
    last_output_ = std::clamp(u, min_, max_);
    started_ = true;
    return {u, 0.0, 0.0};
  }

 private:
  Config config_;
  HeaveModel nominal_;
  double min_, max_;
  double tracking_gain_ = 0;
  double integral_ = 0;
  double last_error_ = 0, last_raw_ = 0, last_output_ = 0;
  bool started_ = false;
};

class FeedforwardController {
 public:
  explicit FeedforwardController(const HeaveModel& nominal) : nominal_(nominal) {}
  ControlOutput update(const ControlInput& in) const {
    const ReferencePoint& r = in.reference;
    return {nominal_.inertia * r.acceleration + nominal_.drag * r.velocity * std::abs(r.velocity) +
                nominal_.net_buoyancy,
            0.0, 0.0};
  }

 private:
  HeaveModel nominal_;
};

}  // namespace heave::reference_loop
