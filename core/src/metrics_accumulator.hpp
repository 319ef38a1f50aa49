#pragma once
// The metrics of a run (docs/simulation.md section 4), accumulated as the loop goes, for W lanes at
// once (lanes.hpp): sampled at t = 0 and at the end of every plant step (observe), at the ticks (tick)
// and over the holds (saturated_for, thrust). Per lane the arithmetic is that of a single run.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "heave/limits.hpp"
#include "heave/metrics.hpp"
#include "heave/power.hpp"
#include "heave/reference.hpp"
#include "heave/simulation.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class MetricsAccumulator {
 public:
  MetricsAccumulator(const Reference& reference, const SimulationConfig& config, const SimulationGrid& grid)
      : target_(reference.target_depth()) {
    // Overshoot is past the target of the leg being flown, in its direction of travel: a schedule's
    // legs each count from their start to the next leg's start.
    const auto direction = [](double travel) { return travel > 0 ? 1.0 : travel < 0 ? -1.0 : 0.0; };
    if (const Schedule* schedule = reference.schedule(); schedule && !schedule->legs().empty()) {
      const auto& legs = schedule->legs();
      for (std::size_t i = 0; i < legs.size(); ++i) {
        const Plan& p = legs[i].plan;
        const double until = i + 1 < legs.size() ? legs[i + 1].start_time : kInfinity;
        legs_.push_back({until, p.target_depth(), direction(p.target_depth() - p.start().depth)});
      }
    } else {
      legs_.push_back({kInfinity, target_, direction(target_ - reference.start_depth())});
    }
    steady_from_ = grid.horizon - config.metrics.steady_window;
    tolerance_ = config.metrics.arrival_tolerance;
    inside_since_ = broadcast<W>(-1.0);
    shallowest_ = broadcast<W>(kInfinity);
    deepest_ = broadcast<W>(-kInfinity);
    power_ = config.power;
  }

  // What observe() accumulates, which a loop may keep in locals (registers) over a hold.
  struct Running {
    Lanes<W> max_error, error_squared, shallowest, deepest, overshoot, inside_since, steady_sum;
    double steady_time;
  };
  Running running() const {
    return {max_error_, error_squared_, shallowest_, deepest_, overshoot_, inside_since_, steady_sum_, steady_time_};
  }
  void set_running(const Running& a) {
    max_error_ = a.max_error;
    error_squared_ = a.error_squared;
    shallowest_ = a.shallowest;
    deepest_ = a.deepest;
    overshoot_ = a.overshoot;
    inside_since_ = a.inside_since;
    steady_sum_ = a.steady_sum;
    steady_time_ = a.steady_time;
  }

  // The sample at time t, the end of a plant step of length h (0 at the start), true depths z, the
  // reference depth zd.
  void observe(double t, double h, const Lanes<W>& z, double zd) {
    Running a = running();
    observe(a, t, h, z, zd);
    set_running(a);
  }
  [[gnu::always_inline]] void observe(Running& a, double t, double h, const Lanes<W>& z, double zd) {
    const Lanes<W> e = z - zd;
    a.max_error = larger<W>(a.max_error, magnitude<W>(e));
    a.error_squared += e * e * h;
    a.shallowest = smaller<W>(a.shallowest, z);
    a.deepest = larger<W>(a.deepest, z);
    while (t > legs_[leg_].until) ++leg_;
    const LegSpan& leg = legs_[leg_];
    const Lanes<W> past = z - leg.target;
    a.overshoot = larger<W>(a.overshoot, leg.sigma != 0 ? leg.sigma * past : magnitude<W>(past));
    const Lanes<W> dz = z - target_;
    const Lanes<W> since = a.inside_since < broadcast<W>(0.0) ? broadcast<W>(t) : a.inside_since;
    a.inside_since = magnitude<W>(dz) > broadcast<W>(tolerance_) ? broadcast<W>(-1.0) : since;
    if (t > steady_from_) {
      a.steady_sum += dz * h;
      a.steady_time += h;
    }
  }

  // At a tick of lane l: the surface value, the clipped command's change since the last tick (0 at the
  // first) and the velocity estimate's error.
  void tick(int l, double sliding, double command_change, double velocity_error) {
    max_sliding_[l] = std::max(max_sliding_[l], std::abs(sliding));
    variation_[l] += command_change;
    max_velocity_error_[l] = std::max(max_velocity_error_[l], velocity_error);
  }
  // tick() for every lane at once.
  [[gnu::always_inline]] void tick_lanes(const Lanes<W>& sliding, const Lanes<W>& command_change,
                                         const Lanes<W>& velocity_error) {
    max_sliding_ = larger<W>(max_sliding_, magnitude<W>(sliding));
    variation_ += command_change;
    max_velocity_error_ = larger<W>(max_velocity_error_, velocity_error);
  }
  // A hold of `duration` [s] whose command lane l clipped.
  void saturated_for(int l, double duration) { time_saturated_[l] += duration; }
  // The applied thrust's integrals over a part of a hold, every lane: int |T| dt and int T^2 dt.
  [[gnu::always_inline]] void thrust(const Lanes<W>& impulse, const Lanes<W>& squared) {
    impulse_ += impulse;
    squared_ += squared;
  }

  bool has_power() const { return power_.has_value(); }
  // With a power model, every lane: the applied thrust's electrical energy over a plant step of
  // h = 6 h6 with stage thrusts t0, tm, t1 (Simpson's rule), or over `duration` at a constant thrust t.
  // P(u) is a table look-up or a power 1.5, so it is evaluated lane by lane.
  void power_step(double h6, const Lanes<W>& t0, const Lanes<W>& tm, const Lanes<W>& t1) {
    for (int l = 0; l < W; ++l) {
      thruster_energy_[l] +=
          h6 * (power_->thruster_power(t0[l]) + 4.0 * power_->thruster_power(tm[l]) + power_->thruster_power(t1[l]));
    }
  }
  void power_hold(double duration, const Lanes<W>& t) {
    for (int l = 0; l < W; ++l) thruster_energy_[l] += duration * power_->thruster_power(t[l]);
  }

  // The metrics of lane l's run of `horizon` [s] ending at true depth z_end.
  void finish(int l, const Reference& reference, double horizon, double z_end, Metrics& m) const {
    m.arrived = inside_since_[l] >= 0;
    m.arrival_time = m.arrived ? inside_since_[l] : kInfinity;
    m.reference_duration = reference.duration();
    m.overshoot = std::max(0.0, overshoot_[l]);
    m.max_error = max_error_[l];
    m.rms_error = std::sqrt(error_squared_[l] / horizon);
    m.steady_state_error = steady_time_ > 0 ? steady_sum_[l] / steady_time_ : z_end - target_;
    m.max_sliding = max_sliding_[l];
    m.time_saturated = time_saturated_[l];
    m.chattering = variation_[l] / horizon;
    m.thrust_impulse = impulse_[l];
    m.thrust_squared = squared_[l];
    m.max_velocity_estimate_error = max_velocity_error_[l];
    m.shallowest_depth = shallowest_[l];
    m.deepest_depth = deepest_[l];
    if (power_) m.energy_wh = (power_->hotel * horizon + thruster_energy_[l]) / kJoulesPerWattHour;
  }

 private:
  struct LegSpan {
    double until;   // [s] the leg is flown up to this time
    double target;  // [m]
    double sigma;   // direction of travel: +1 down, -1 up, 0 none
  };
  std::vector<LegSpan> legs_;
  std::size_t leg_ = 0;
  const double target_;
  double steady_from_ = 0, tolerance_ = 0, steady_time_ = 0;
  Lanes<W> max_error_{}, error_squared_{}, overshoot_{}, inside_since_{}, steady_sum_{};
  Lanes<W> max_sliding_{}, time_saturated_{}, variation_{}, impulse_{}, squared_{}, max_velocity_error_{};
  Lanes<W> shallowest_{}, deepest_{};  // true depth extremes [m]
  std::optional<PowerModel> power_;
  Lanes<W> thruster_energy_{};         // [J]
};

}  // namespace heave
