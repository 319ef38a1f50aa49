#pragma once
// The Luenberger velocity observer (heave/sensor.hpp, VelocityEstimator::Kind::Observer) for W lanes
// at once (lanes.hpp): the lanes share the nominal model and the sample period. Per lane every operation
// is VelocityEstimator's, in the same order, its branch (explicit or linearly implicit prediction) a
// lane-wise select of both: lane l's numbers are the estimator's bit for bit, whatever W.
#include "heave/model.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class ObserverLanes {
 public:
  using V = Lanes<W>;

  explicit ObserverLanes(const HeaveModel& nominal)
      : inv_inertia_(1.0 / nominal.inertia), drag_(nominal.drag), buoyancy_(nominal.net_buoyancy) {}

  void start(const V& first_sample, double velocity_guess) {
    depth_ = first_sample;
    velocity_ = broadcast<W>(velocity_guess);
  }

  // VelocityEstimator::predict over h [s] under the held commands u [N].
  [[gnu::always_inline]] void predict(double h, const V& u) {
    const V speed = magnitude<W>(velocity_);
    const V damping = h * drag_ * speed * inv_inertia_;
    const V acc = (u - drag_ * velocity_ * speed - buoyancy_) * inv_inertia_;
    const V explicit_depth = depth_ + h * (velocity_ + 0.5 * h * acc);
    const V explicit_velocity = velocity_ + h * acc;
    const V implicit_velocity = (velocity_ + h * (u - buoyancy_) * inv_inertia_) / (1 + damping);
    const V implicit_depth = depth_ + 0.5 * h * (velocity_ + implicit_velocity);
    const auto stable = damping < broadcast<W>(0.5);
    depth_ = stable ? explicit_depth : implicit_depth;
    velocity_ = stable ? explicit_velocity : implicit_velocity;
  }

  // VelocityEstimator::correct with the gains l1, l2/T of the sample interval (the same for every lane).
  [[gnu::always_inline]] void correct(const V& y, double l1, double l2_over_period) {
    const V r = y - depth_;
    depth_ += l1 * r;
    velocity_ += l2_over_period * r;
  }

  const V& depth() const { return depth_; }
  const V& velocity() const { return velocity_; }

 private:
  double inv_inertia_, drag_, buoyancy_;
  V depth_{}, velocity_{};
};

}  // namespace heave
