#pragma once
// The thruster between the controller's command and the force on the vehicle:
//
//     c = clamp(command, min, max)                 saturation at the actuator's real limits, which may
//                                                  be wider than the designed u1, u2 of the trajectory
//     T' = clamp((c - T)/tau, -R, R)               first-order lag tau, optional rate limit R
//
// with the command held between controller ticks (zero-order hold). The applied thrust T(t) is solved in
// closed form over a hold rather than integrated, so the plant's RK4 sees it exactly at its stage times:
//   - tau = 0, no rate limit: T = c at once;
//   - tau = 0, rate limit:    T ramps at R until it reaches c;
//   - tau > 0, no rate limit: T = c + (T0 - c) e^{-t/tau};
//   - tau > 0, rate limit:    while |c - T| > R tau the lag asks for more than R, so T ramps at R; from
//     |c - T| = R tau on it is the exponential (whose rate only falls from there).
// The composition of two advances is the advance over the sum (the flow property), so stepping stage by
// stage is exact.
#include <algorithm>
#include <cmath>

namespace heave {

class ThrusterModel {
 public:
  struct Config {
    double min = -40;          // [N]
    double max = 40;           // [N]
    double time_constant = 0;  // tau [s]; 0: no lag
    double rate_limit = 0;     // R [N/s]; 0: none
  };

  ThrusterModel() = default;
  explicit ThrusterModel(const Config& c) : config_(c) {}
  const Config& config() const { return config_; }

  double saturate(double command) const { return std::clamp(command, config_.min, config_.max); }
  bool ideal() const { return config_.time_constant == 0 && config_.rate_limit == 0; }

  // e^{-dt/tau} for an advance of dt [s] (1 without lag): precomputed once per step length.
  double decay(double dt) const { return config_.time_constant > 0 ? std::exp(-dt / config_.time_constant) : 0.0; }

  // The thrust at the start of a hold of command c [N], from `thrust` [N] just before: the command itself
  // for an ideal thruster, continuous otherwise.
  double start(double thrust, double c) const { return ideal() ? c : thrust; }

  // The thrust dt [s] after it was `thrust` [N], under the held (saturated) command c [N]; `decay` is
  // decay(dt).
  double advance(double thrust, double c, double dt, double decay_dt) const {
    const double tau = config_.time_constant, rate = config_.rate_limit;
    const double gap = c - thrust;
    if (rate > 0) {
      const double ramp_gap = rate * tau;  // |c - T| below which the lag is slower than the rate limit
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

}  // namespace heave
