#pragma once
// The closed loop: the controller's ticks and the plant's integration over the holds, for W runs in
// lock-step (lanes.hpp); simulate() is W = 1, a Monte-Carlo batch W > 1. The model and the order of
// events are in heave/simulation.hpp; the metrics and the series it feeds are metrics_accumulator.hpp
// and series_recorder.hpp.
//
// The lanes share what a Monte-Carlo does not vary: the reference, the grid, the controller's, the
// thruster's, the estimator's and the metrics' settings, the disturbance's constant and ramp. They
// differ in the truth (a, b, N), the sinusoids' phases and frequencies and the noise seed. Per lane every
// operation is the single run's, in the same order (no fused multiply-add: the project compiles in ISO
// mode, -ffp-contract=off), so lane l's numbers are bit for bit those of simulate() on its config.
//
// A Monte-Carlo also shares the reference's values on the plant-step grid between all its runs
// (ReferenceTable): a plan costs a tanh, an expm1 and a log per step, which every run would repeat.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "disturbance_lanes.hpp"
#include "guarantee_report.hpp"
#include "heave/simulation.hpp"
#include "lanes.hpp"
#include "metrics_accumulator.hpp"
#include "noise_lanes.hpp"
#include "observer_lanes.hpp"
#include "reference_table.hpp"
#include "rk4.hpp"
#include "series_recorder.hpp"
#include "sliding_mode_lanes.hpp"

namespace heave {

template <class Controller, int W>
class Loop {
 public:
  // `configs[l]` lane l's configuration (equal to configs[0] outside what a Monte-Carlo varies),
  // `controllers[l]` its controller, `out[l]` its result (grid set); `table` empty or the reference
  // on this grid.
  Loop(const Reference& reference, const std::array<const SimulationConfig*, W>& configs, const SimulationGrid& grid,
       const std::array<Controller*, W>& controllers, const std::array<SimulationResult*, W>& out,
       const ReferenceTable& table)
      : ref_(reference),
        cfg_(*configs[0]),
        grid_(grid),
        ctl_(controllers),
        out_(out),
        table_(table),
        clock_(cfg_, grid),
        metrics_(reference, cfg_, grid),
        series_(grid, cfg_.series_points),
        thruster_(cfg_.actuator),
        models_(make_models(configs)),
        disturbance_(pointers(models_), DisturbanceLanes<W>::nodes(cfg_.disturbance, cfg_.plant_step)),
        observer_(cfg_.nominal),
        noise_(cfg_.sensor, seeds(configs)) {
    for (int l = 0; l < W; ++l) {
      const SimulationConfig& c = *configs[l];
      sensor_[l] = DepthSensor(c.sensor);
      estimator_[l] = VelocityEstimator(c.estimator, c.nominal,
                                        grid.controller_period * static_cast<double>(grid.ticks_per_sample));
      inv_a_[l] = 1.0 / c.plant.inertia;
      b_[l] = c.plant.drag;
      n_[l] = c.plant.net_buoyancy;
      series_.reserve(out[l]->series);
    }
    if constexpr (std::is_same_v<Controller, SlidingModeController>) {
      // The sliding mode on the observer (a Monte-Carlo's usual loop): the whole tick lane-wise.
      if (cfg_.estimator.kind == VelocityEstimator::Kind::Observer) law_.emplace(*controllers[0], cfg_.nominal);
    }
    half_ = 0.5 * grid.plant_step;
    decay_half_ = thruster_.decay(half_);
    saturation_tolerance_ = 1e-9 * std::max(std::abs(cfg_.actuator.min), std::abs(cfg_.actuator.max));
    constant_force_ = thruster_.ideal() && !disturbance_.oscillates() && cfg_.disturbance.buoyancy_loss == 0;
    if (cfg_.sync_to_reference) reference.events(grid.horizon, events_);
  }

  void run() {
    const SimulationGrid& g = grid_;
    for (int l = 0; l < W; ++l) {
      const SimulationConfig& c = cfg_;
      if (c.start_at_reference) {
        // Where the reference starts from (a step's z_d is already at its target at t = 0).
        z_[l] = ref_.start_depth();
        v_[l] = ref_.at(0.0).velocity;
      } else {
        z_[l] = c.initial.depth;
        v_[l] = c.initial.velocity;
      }
      thrust_[l] = c.initial_thrust;
      d_[l] = models_[l].at(0.0);
    }
    ref_now_ = observe(0.0, 0.0, z_, table_.empty() ? ref_.at(0.0) : table_.points[0]);

    const double period = g.controller_period;
    const double eps = 1e-9 * period;
    std::size_t next_event = 0;
    for (std::int64_t k = 0; k < g.controller_ticks; ++k) {
      const double t0 = clock_(k * g.steps_per_tick);
      const bool last = k + 1 == g.controller_ticks;
      const double t1 = last ? g.horizon : clock_((k + 1) * g.steps_per_tick);
      if (k % DisturbanceModel::kReanchorTicks == 0) disturbance_.anchor(t0, grid_.plant_step);
      const bool record_now = series_.due(k);
      // A countdown rather than k % ticks_per_sample: no integer division per tick.
      const bool sample_now = --until_sample_ == 0;
      if (sample_now) until_sample_ = g.ticks_per_sample;
      tick(t0, sample_now, record_now);
      double start = t0;
      bool split = false;
      while (next_event < events_.size() && events_[next_event] < t1 - eps) {
        const double te = events_[next_event++];
        if (te <= start + eps) continue;
        hold(start, te, false);
        start = te;
        split = true;
        tick(start, g.ticks_per_sample == 1, false);
      }
      const bool regular = !split && std::abs((t1 - t0) - period) <= eps;
      hold(start, t1, regular, k * g.steps_per_tick, last);
    }
    if (cfg_.series_points >= 2) record(g.horizon);
    finish();
  }

  // For the sliding-mode report of lane l.
  LoopFacts facts(int l) const {
    return {first_sliding_[l], first_error_[l], gain_max_[l], any_saturated_[l], grid_.ticks_per_sample};
  }

 private:
  static std::array<DisturbanceModel, W> make_models(const std::array<const SimulationConfig*, W>& configs) {
    std::array<DisturbanceModel, W> m;
    for (int l = 0; l < W; ++l) m[l] = DisturbanceModel(configs[l]->disturbance);
    return m;
  }
  static std::array<std::uint64_t, W> seeds(const std::array<const SimulationConfig*, W>& configs) {
    std::array<std::uint64_t, W> s;
    for (int l = 0; l < W; ++l) s[l] = configs[l]->sensor.seed;
    return s;
  }
  static std::array<const DisturbanceModel*, W> pointers(const std::array<DisturbanceModel, W>& models) {
    std::array<const DisturbanceModel*, W> p;
    for (int l = 0; l < W; ++l) p[l] = &models[l];
    return p;
  }

  // The controllers' tick at time t: estimate, control, saturate. `sample`: a depth sample is due.
  void tick(double t, bool sample, bool record_it) {
    if (law_) return tick_lanes(t, sample, record_it);
    const bool first = ticks_ == 0;
    const double dt = first ? 0.0 : t - last_tick_;
    for (int l = 0; l < W; ++l) {
      VelocityEstimator& est = estimator_[l];
      if (!first) est.predict(dt, command_[l]);
      if (sample) {
        measured_[l] = sensor_[l].sample(z_[l]);
        if (first) {
          est.start(measured_[l], ref_now_.velocity);
        } else {
          est.correct(measured_[l], t - last_sample_);
        }
      }
      est.set_true_velocity(v_[l]);

      ControlInput in;
      in.time = t;
      in.dt = dt;
      in.depth = est.depth();
      in.velocity = est.velocity();
      in.reference = ref_now_;
      in.saturated = saturated_[l];
      const ControlOutput o = ctl_[l]->update(in);
      raw_[l] = o.thrust;
      // Divergence is found here, once per tick: a non-finite plant state or command (NaN compares false).
      if (!(std::abs(z_[l]) <= kDivergedBeyond && std::abs(v_[l]) <= kDivergedBeyond && std::abs(raw_[l]) <= kDivergedBeyond)) {
        diverged_[l] = true;
      }
      const double c = thruster_.saturate(raw_[l]);
      // Clipped by more than rounding: a command designed at the limit itself is not "saturated".
      saturated_[l] = std::abs(raw_[l] - c) > saturation_tolerance_;
      any_saturated_[l] = any_saturated_[l] || saturated_[l];
      metrics_.tick(l, o.sliding, first ? 0.0 : std::abs(c - command_[l]), std::abs(est.velocity() - v_[l]));
      command_[l] = c;
      if (first && cfg_.hold_first_command) thrust_[l] = c;
      sliding_[l] = o.sliding;
      if (first) {
        first_sliding_[l] = o.sliding;
        first_error_[l] = z_[l] - ref_now_.depth;
      }
      gain_max_[l] = std::max(gain_max_[l], o.gain);
    }
    if (sample) last_sample_ = t;
    if (record_it) record(t);
    last_tick_ = t;
    ++ticks_;
  }

  // tick() of the sliding mode on the observer, every lane at once (sliding_mode_lanes.hpp,
  // observer_lanes.hpp): the same operations per lane as the lane-by-lane tick above.
  void tick_lanes(double t, bool sample, bool record_it) {
    const bool first = ticks_ == 0;
    const double dt = first ? 0.0 : t - last_tick_;
    if (!first) observer_.predict(dt, command_);
    if (sample) {
      measured_ = noise_.sample(z_);
      if (first) {
        observer_.start(measured_, ref_now_.velocity);
      } else {
        double l1, l2;
        estimator_[0].observer_gains(t - last_sample_, l1, l2);  // the lanes share period and bandwidth
        observer_.correct(measured_, l1, l2);
      }
      last_sample_ = t;
    }
    const auto o = law_->update(observer_.depth(), observer_.velocity(), ref_now_, dt, saturated_bits_);
    raw_ = o.thrust;
    // Divergence, once per tick: a non-finite plant state or command (NaN compares false).
    const Lanes<W> beyond = broadcast<W>(kDivergedBeyond);
    diverged_bits_ |= ~((magnitude<W>(z_) <= beyond) & (magnitude<W>(v_) <= beyond) & (magnitude<W>(raw_) <= beyond));
    // ThrusterModel::saturate: std::clamp, that is min(max(raw, min), max).
    const Lanes<W> c = smaller<W>(larger<W>(raw_, broadcast<W>(cfg_.actuator.min)), broadcast<W>(cfg_.actuator.max));
    saturated_bits_ = magnitude<W>(raw_ - c) > broadcast<W>(saturation_tolerance_);
    for (int l = 0; l < W; ++l) {
      saturated_[l] = saturated_bits_[l] != 0;
      any_saturated_[l] = any_saturated_[l] || saturated_[l];
    }
    metrics_.tick_lanes(o.sliding, first ? Lanes<W>{} : magnitude<W>(c - command_),
                        magnitude<W>(observer_.velocity() - v_));
    command_ = c;
    if (first && cfg_.hold_first_command) thrust_ = c;
    sliding_ = o.sliding;
    if (first) {
      first_sliding_ = o.sliding;
      first_error_ = z_ - ref_now_.depth;
    }
    gain_max_ = larger<W>(gain_max_, o.gain);
    if (record_it) record(t);
    last_tick_ = t;
    ++ticks_;
  }

  // Integrates the plant over the hold [ta, tb] under the held commands. A regular hold uses the grid's
  // step and the precomputed decay and phasor rotation, its step ends on the grid from `first_step`
  // on (the table's points, but for the end of the last hold, the horizon); a split or final hold its
  // own.
  void hold(double ta, double tb, bool regular, std::int64_t first_step = 0, bool last = true) {
    std::int64_t n;
    double h, half, decay;
    if (regular) {
      n = grid_.steps_per_tick;
      h = grid_.plant_step;
      half = half_;
      decay = decay_half_;
    } else {
      n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((tb - ta) / cfg_.plant_step - 1e-9)));
      h = (tb - ta) / static_cast<double>(n);
      half = 0.5 * h;
      decay = thruster_.decay(half);
      disturbance_.anchor(ta, h);
    }
    for (int l = 0; l < W; ++l) {
      if (saturated_[l]) metrics_.saturated_for(l, tb - ta);
    }
    const bool tabled = regular && !table_.empty();
    // The end of the hold's j-th step, 0 <= j <= n, and the reference there.
    const auto end_of = [&](std::int64_t j) {
      return j == n ? tb : regular ? clock_(first_step + j) : ta + static_cast<double>(j) * h;
    };
    const auto reference_at = [&](std::int64_t j, double te) {
      return tabled && (j < n || !last) ? table_.points[static_cast<std::size_t>(first_step + j)] : ref_.at(te);
    };
    const double h6 = h * (1.0 / 6.0);
    const Lanes<W> c = command_;
    // The state in locals over the hold: the compiler keeps them in registers.
    Lanes<W> z = z_, v = v_, d = d_;
    const Rk4Constants<Lanes<W>> plant(h, inv_a_, b_, n_);
    if (constant_force_) {
      // Ideal thruster and a constant disturbance: the force is constant over the hold.
      const Lanes<W> f = c + d;
      for (std::int64_t j = 1; j <= n; ++j) {
        rk4_step(z, v, plant, f, f, f);
        const double te = end_of(j);
        ref_now_ = observe(te, h, z, reference_at(j, te));
      }
      metrics_.thrust((tb - ta) * magnitude<W>(c), (tb - ta) * c * c);
      if (metrics_.has_power()) metrics_.power_hold(tb - ta, c);
      thrust_ = c;
    } else {
      // A thruster without lag or rate limit jumps to the new command at the start of the hold.
      const bool ideal = thruster_.ideal();
      Lanes<W> thrust = ideal ? c : thrust_, tm = c, t1 = c;  // ThrusterModel::start
      double ts = ta;  // the start of step j: the end of step j - 1
      // The metrics' running values in locals over the hold (registers), the disturbance's stage
      // values a chunk of steps at a time (disturbance_lanes.hpp).
      auto running = metrics_.running();
      constexpr int kChunk = DisturbanceLanes<W>::kMaxSteps;
      Lanes<W> dms[kChunk], d1s[kChunk];
      double tms[kChunk], tes[kChunk];
      ReferencePoint r_end = ref_now_;
      for (std::int64_t j0 = 1; j0 <= n; j0 += kChunk) {
        const int m = static_cast<int>(std::min<std::int64_t>(kChunk, n - j0 + 1));
        for (int i = 0; i < m; ++i) {
          tes[i] = end_of(j0 + i);
          tms[i] = (i == 0 ? ts : tes[i - 1]) + half;
        }
        disturbance_.advance_steps(m, tms, tes, dms, d1s);
        for (int i = 0; i < m; ++i) {
          const std::int64_t j = j0 + i;
          const double te = tes[i];
          if (!ideal) {  // an ideal thruster's advance is c itself
            alignas(Lanes<W>) double mid[W], end[W];
            for (int l = 0; l < W; ++l) {
              mid[l] = thruster_.advance(thrust[l], c[l], half, decay);
              end[l] = thruster_.advance(mid[l], c[l], half, decay);
            }
            std::memcpy(&tm, mid, sizeof tm);
            std::memcpy(&t1, end, sizeof t1);
          }
          rk4_step(z, v, plant, thrust + d, tm + dms[i], t1 + d1s[i]);
          // Simpson's rule on the stage values of the applied thrust (an ideal thruster's is c: below).
          if (!ideal) {
            metrics_.thrust(h6 * (magnitude<W>(thrust) + 4.0 * magnitude<W>(tm) + magnitude<W>(t1)),
                            h6 * (thrust * thrust + 4.0 * tm * tm + t1 * t1));
            if (metrics_.has_power()) metrics_.power_step(h6, thrust, tm, t1);
          }
          thrust = t1;
          d = d1s[i];
          r_end = reference_at(j, te);
          metrics_.observe(running, te, h, z, r_end.depth);
          ts = te;
        }
      }
      metrics_.set_running(running);
      ref_now_ = r_end;
      if (ideal) {
        metrics_.thrust((tb - ta) * magnitude<W>(c), (tb - ta) * c * c);
        if (metrics_.has_power()) metrics_.power_hold(tb - ta, c);
      }
      thrust_ = thrust;
    }
    z_ = z;
    v_ = v;
    d_ = d;
    steps_ += n;
    if (!regular) disturbance_.anchor(tb, grid_.plant_step);
  }

  // The metrics' sample at time t, the end of a plant step of length h, for the reference there.
  ReferencePoint observe(double t, double h, const Lanes<W>& z, const ReferencePoint& r) {
    metrics_.observe(t, h, z, r.depth);
    return r;
  }

  void record(double t) {
    for (int l = 0; l < W; ++l) {
      // At t+: an ideal thruster applies the new command from the tick on.
      SeriesRecorder::add(out_[l]->series,
                          {t, z_[l], ref_now_.depth, v_[l], ref_now_.velocity, raw_[l],
                           thruster_.start(thrust_[l], command_[l]), z_[l] - ref_now_.depth, sliding_[l],
                           measured_[l], law_ ? observer_.velocity()[l] : estimator_[l].velocity()});
    }
  }

  void finish() {
    for (int l = 0; l < W; ++l) {
      SimulationResult& o = *out_[l];
      metrics_.finish(l, ref_, grid_.horizon, z_[l], o.metrics);
      if (diverged_[l] || diverged_bits_[l] != 0 || !(std::abs(z_[l]) <= kDivergedBeyond && std::abs(v_[l]) <= kDivergedBeyond) ||
          !finite_metrics(o.metrics)) {
        o.code = ReturnCode::SimulationDiverged;
        o.field = "plant_step";
      }
      o.plant_steps = steps_;
      o.controller_ticks = ticks_;
      o.disturbance_bound = models_[l].bound();
    }
  }

  const Reference& ref_;
  const SimulationConfig& cfg_;  // lane 0's: what the lanes share
  const SimulationGrid& grid_;
  std::array<Controller*, W> ctl_;
  std::array<SimulationResult*, W> out_;
  const ReferenceTable& table_;
  StepClock clock_;
  MetricsAccumulator<W> metrics_;
  SeriesRecorder series_;
  ThrusterModel thruster_;
  std::array<DisturbanceModel, W> models_;
  DisturbanceLanes<W> disturbance_;
  std::array<DepthSensor, W> sensor_;
  std::array<VelocityEstimator, W> estimator_;
  std::vector<double> events_;

  Lanes<W> inv_a_{}, b_{}, n_{};
  double saturation_tolerance_ = 0;  // [N]
  bool constant_force_ = false;  // ideal thruster and constant disturbance: the fast path of hold()
  double half_ = 0, decay_half_ = 0;
  // The sliding mode on the observer: the tick lane-wise (tick_lanes), the estimators' state in observer_.
  std::optional<SlidingModeLanes<W>> law_;
  ObserverLanes<W> observer_;
  NoiseLanes<W> noise_;  // the sensors' noise, lane-wise (tick_lanes)
  typename LaneVector<W>::bits saturated_bits_{}, diverged_bits_{};
  std::int64_t until_sample_ = 1;  // ticks to the next depth sample

  // Plant, thruster and disturbance of each lane, and the reference, at the current time.
  Lanes<W> z_{}, v_{}, thrust_{}, d_{};
  ReferencePoint ref_now_;
  // Controller side.
  Lanes<W> command_{}, raw_{}, sliding_{}, measured_{};
  double last_tick_ = 0, last_sample_ = 0;
  std::array<bool, W> saturated_{}, any_saturated_{}, diverged_{};
  static constexpr double kDivergedBeyond = std::numeric_limits<double>::max();  // infinities and NaN fail

  // A state huge but finite at the end still overflows the squares and sums of its metrics: such a run
  // diverged too (its metrics would be answered as null). Arrival time is infinite when it never arrives.
  static bool finite_metrics(const Metrics& m) {
    for (std::size_t i = 1; i < kMetricCount; ++i) {
      if (!std::isfinite(value(m, static_cast<Metric>(i)))) return false;
    }
    return !m.energy_wh || std::isfinite(*m.energy_wh);
  }
  std::int64_t ticks_ = 0, steps_ = 0;
  Lanes<W> first_sliding_{}, first_error_{}, gain_max_{};
};

}  // namespace heave
