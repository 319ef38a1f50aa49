#pragma once
// The sliding-mode law (heave/controllers.hpp, SlidingModeController::update) for W lanes at once
// (lanes.hpp): the lanes of a Monte-Carlo batch share the controller's settings and the reference and
// differ in their estimates. Per lane every operation is update()'s, in the same order, with its
// branches as lane-wise selects: lane l's numbers are update()'s bit for bit, whatever W.
#include "heave/controllers.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class SlidingModeLanes {
 public:
  using V = Lanes<W>;
  using Bits = typename LaneVector<W>::bits;

  SlidingModeLanes(const SlidingModeController& controller, const HeaveModel& nominal)
      : config_(controller.config()), nominal_(nominal), inertia_max_(controller.inertia_max()) {
    inv_layer_ = config_.boundary_layer > 0 ? 1.0 / config_.boundary_layer : 0.0;
  }

  struct Output {
    V thrust, sliding, gain;
  };

  // One tick: estimates (depth, velocity) of every lane, the reference there, the tick's dt and which
  // lanes' previous command the actuator clipped (all bits set: clipped).
  [[gnu::always_inline]] Output update(const V& depth, const V& velocity, const ReferencePoint& r, double dt,
                                       const Bits& saturated) {
    using C = SlidingModeController;
    const double lambda = config_.lambda;
    const V e = depth - r.depth;
    const V ed = velocity - r.velocity;
    V s, zr;
    if (config_.surface == C::Surface::Integral) {
      if (started_) integral_ = saturated ? integral_ : integral_ + 0.5 * (e + last_error_) * dt;
      s = ed + 2.0 * lambda * e + lambda * lambda * integral_;
      zr = r.acceleration - 2.0 * lambda * ed - lambda * lambda * e;
    } else {
      s = ed + lambda * e;
      zr = r.acceleration - lambda * ed;
    }
    last_error_ = e;
    started_ = true;
    V k;
    if (config_.gain_mode == C::GainMode::Fixed) {
      k = broadcast<W>(config_.gain);
    } else {  // gain_from_bounds(zr, velocity)
      const Uncertainty& u = config_.uncertainty;
      k = u.inertia * magnitude<W>(zr) + u.drag * velocity * velocity + u.net_buoyancy + u.disturbance +
          inertia_max_ * u.eta;
    }
    V sw;
    if (config_.switching == C::Switching::Sign) {
      const V zero{};
      sw = s > zero ? broadcast<W>(1.0) : s < zero ? broadcast<W>(-1.0) : zero;
    } else {  // std::clamp(x, -1, 1), that is min(max(x, -1), 1)
      const V x = s * inv_layer_;
      sw = smaller<W>(larger<W>(x, broadcast<W>(-1.0)), broadcast<W>(1.0));
    }
    const V thrust = nominal_.inertia * zr + nominal_.drag * velocity * magnitude<W>(velocity) +
                     nominal_.net_buoyancy - k * sw;
    return {thrust, s, k};
  }

 private:
  SlidingModeController::Config config_;
  HeaveModel nominal_;
  double inertia_max_ = 0, inv_layer_ = 0;
  V integral_{}, last_error_{};
  bool started_ = false;
};

}  // namespace heave
