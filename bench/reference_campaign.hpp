#pragma once
// Today's loop, kept as the reference implementation of the Monte-Carlo benchmark (issue 16): the
// closed loop of core/src/simulation.cpp and the campaign of core/src/monte_carlo.cpp as they were at
// commit 5167028 (2026-12-18), one run at a time, each run evaluating the reference itself. Only the
// names changed (simulate_reference, run_reference_campaign). bench_monte_carlo.cpp times it beside
// run_monte_carlo() in the same binary and checks that both give the same numbers.
//
// Self-contained per step: the random generator, sensor, estimator, disturbance, thruster and
// controllers it calls are frozen copies (reference/monte_carlo_v1/models.hpp, as on main at 80aabce),
// not core's classes, so that a faster core cannot make the reference faster too. What it still takes
// from core: the configuration structs, the per-run set-up (validate, grid, run_config, run_inputs) and
// the reference trajectory (Reference::at), which issue 16 leaves unchanged.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <span>
#include <thread>
#include <vector>

#include "heave/limits.hpp"
#include "heave/monte_carlo.hpp"
#include "heave/planner.hpp"
#include "heave/simulation.hpp"
#include "reference/monte_carlo_v1/models.hpp"

namespace heave::reference_loop {
namespace {

// One classical RK4 step of length h of a z'' = F(t) - N - b z'|z'| with the force F = T + d known at
// the stage times: f0 at the start, fm at the midpoint, f1 at the end.
inline void rk4_step(double& z, double& v, double h, double f0, double fm, double f1, double inv_a, double b,
                     double n) {
  const double k1 = (f0 - n - b * v * std::abs(v)) * inv_a;
  const double v2 = v + 0.5 * h * k1;
  const double k2 = (fm - n - b * v2 * std::abs(v2)) * inv_a;
  const double v3 = v + 0.5 * h * k2;
  const double k3 = (fm - n - b * v3 * std::abs(v3)) * inv_a;
  const double v4 = v + h * k3;
  const double k4 = (f1 - n - b * v4 * std::abs(v4)) * inv_a;
  const double h6 = h * (1.0 / 6.0);
  z += h6 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  v += h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <class Controller>
class Loop {
 public:
  Loop(const Reference& reference, const SimulationConfig& config, const SimulationGrid& grid, Controller& controller,
       SimulationResult& out)
      : ref_(reference),
        cfg_(config),
        grid_(grid),
        ctl_(controller),
        out_(out),
        thruster_(config.actuator),
        disturbance_(config.disturbance),
        sensor_(config.sensor),
        estimator_(config.estimator, config.nominal, grid.controller_period * static_cast<double>(grid.ticks_per_sample)),
        inv_a_(1.0 / config.plant.inertia),
        b_(config.plant.drag),
        n_(config.plant.net_buoyancy),
        target_(reference.target_depth()) {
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
    const double per_second = config.controller_rate * static_cast<double>(grid.steps_per_tick);
    exact_steps_ = config.controller_rate == std::floor(config.controller_rate) && per_second <= 0x1p53;
    steps_per_second_ = per_second;
    steady_from_ = grid.horizon - config.metrics.steady_window;
    tolerance_ = config.metrics.arrival_tolerance;
    half_ = 0.5 * grid.plant_step;
    decay_half_ = thruster_.decay(half_);
    saturation_tolerance_ = 1e-9 * std::max(std::abs(config.actuator.min), std::abs(config.actuator.max));
    const DisturbanceModel::Config& dc = config.disturbance;
    constant_force_ = thruster_.ideal() && !disturbance_.oscillates() && dc.buoyancy_loss == 0;
    if (config.series_points > 0) {
      const std::int64_t p = config.series_points;
      // The regular ticks floor(j N / (P - 1)), j = 0 .. P - 2, then the end: P points, evenly spread.
      slots_ = std::min(p - 1, grid.controller_ticks);
      if (p == 1) slots_ = 1;
      next_record_ = 0;
      reserve(static_cast<std::size_t>(series_size(grid, p)));
    }
    if (config.sync_to_reference) reference.events(grid.horizon, events_);
  }

  void run() {
    const SimulationGrid& g = grid_;
    if (cfg_.start_at_reference) {
      // Where the reference starts from (a step's z_d is already at its target at t = 0).
      z_ = ref_.start_depth();
      v_ = ref_.at(0.0).velocity;
    } else {
      z_ = cfg_.initial.depth;
      v_ = cfg_.initial.velocity;
    }
    thrust_ = cfg_.initial_thrust;
    d_ = disturbance_.at(0.0);
    ref_now_ = observe(0.0, 0.0, z_);

    const double period = g.controller_period;
    const double eps = 1e-9 * period;
    std::size_t next_event = 0;
    for (std::int64_t k = 0; k < g.controller_ticks; ++k) {
      const double t0 = step_time(k * g.steps_per_tick);
      const double t1 = k + 1 == g.controller_ticks ? g.horizon : step_time((k + 1) * g.steps_per_tick);
      if (k % DisturbanceModel::kReanchorTicks == 0) disturbance_.anchor(t0, half_);
      const bool record_now = k == next_record_;
      if (record_now) {
        ++records_;
        next_record_ = records_ < slots_ ? records_ * g.controller_ticks / slots_ : -1;
      }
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
      hold(start, t1, regular, k * g.steps_per_tick);
    }
    if (cfg_.series_points >= 2) record(g.horizon);
    finish();
  }

 private:
  // The controller's tick at time t: estimate, control, saturate. `sample`: a depth sample is due.
  void tick(double t, bool sample, bool record_it) {
    const bool first = ticks_ == 0;
    const double dt = first ? 0.0 : t - last_tick_;
    if (!first) estimator_.predict(dt, command_);
    if (sample) {
      measured_ = sensor_.sample(z_);
      if (first) {
        estimator_.start(measured_, ref_now_.velocity);
      } else {
        estimator_.correct(measured_, t - last_sample_);
      }
      last_sample_ = t;
    }
    estimator_.set_true_velocity(v_);

    ControlInput in;
    in.time = t;
    in.dt = dt;
    in.depth = estimator_.depth();
    in.velocity = estimator_.velocity();
    in.reference = ref_now_;
    in.saturated = saturated_;
    const ControlOutput o = ctl_.update(in);
    raw_ = o.thrust;
    const double c = thruster_.saturate(raw_);
    // Clipped by more than rounding: a command designed at the limit itself is not "saturated".
    saturated_ = std::abs(raw_ - c) > saturation_tolerance_;
    any_saturated_ = any_saturated_ || saturated_;
    if (!first) variation_ += std::abs(c - command_);
    command_ = c;
    if (first && cfg_.hold_first_command) thrust_ = c;
    sliding_ = o.sliding;
    if (first) {
      first_sliding_ = o.sliding;
      first_error_ = z_ - ref_now_.depth;
    }
    max_sliding_ = std::max(max_sliding_, std::abs(o.sliding));
    gain_max_ = std::max(gain_max_, o.gain);
    max_velocity_error_ = std::max(max_velocity_error_, std::abs(estimator_.velocity() - v_));
    if (record_it) record(t);
    last_tick_ = t;
    ++ticks_;
  }

  // The end of plant step i of the regular grid [s]. With whole rates, i / (steps per second): the
  // double nearest the exact time (a 1 ms step reads 33.922 s, not 33.922000000000004 as ta + j h does).
  double step_time(std::int64_t i) const {
    return exact_steps_ ? static_cast<double>(i) / steps_per_second_
                        : static_cast<double>(i) * grid_.plant_step;
  }

  // Integrates the plant over the hold [ta, tb] under the held command. A regular hold uses the grid's
  // step and the precomputed decay and phasor rotation, its step ends on the grid from `first_step`
  // on; a split or final hold its own.
  void hold(double ta, double tb, bool regular, std::int64_t first_step = 0) {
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
      disturbance_.anchor(ta, half);
    }
    if (saturated_) time_saturated_ += tb - ta;
    // The end of the hold's j-th step, 0 <= j <= n.
    const auto end_of = [&](std::int64_t j) {
      return j == n ? tb : regular ? step_time(first_step + j) : ta + static_cast<double>(j) * h;
    };
    const double c = command_;
    const double h6 = h * (1.0 / 6.0);
    // The state in locals over the hold: the compiler keeps them in registers.
    double z = z_, v = v_, d = d_;
    if (constant_force_) {
      // Ideal thruster and a constant disturbance: the force is constant over the hold.
      const double f = c + d;
      for (std::int64_t j = 1; j <= n; ++j) {
        rk4_step(z, v, h, f, f, f, inv_a_, b_, n_);
        ref_now_ = observe(end_of(j), h, z);
      }
      impulse_ += (tb - ta) * std::abs(c);
      squared_ += (tb - ta) * c * c;
      thrust_ = c;
    } else {
      // A thruster without lag or rate limit jumps to the new command at the start of the hold.
      double thrust = thruster_.start(thrust_, c);
      double ts = ta;  // the start of step j: the end of step j - 1
      for (std::int64_t j = 1; j <= n; ++j) {
        const double te = end_of(j);
        const double tm = thruster_.advance(thrust, c, half, decay);
        const double dm = disturbance_.advance(ts + half);
        const double t1 = thruster_.advance(tm, c, half, decay);
        const double d1 = disturbance_.advance(te);
        rk4_step(z, v, h, thrust + d, tm + dm, t1 + d1, inv_a_, b_, n_);
        // Simpson's rule on the stage values of the applied thrust.
        impulse_ += h6 * (std::abs(thrust) + 4.0 * std::abs(tm) + std::abs(t1));
        squared_ += h6 * (thrust * thrust + 4.0 * tm * tm + t1 * t1);
        thrust = t1;
        d = d1;
        ref_now_ = observe(te, h, z);
        ts = te;
      }
      thrust_ = thrust;
    }
    z_ = z;
    v_ = v;
    d_ = d;
    steps_ += n;
    if (!regular) disturbance_.anchor(tb, half_);
  }

  // The metrics' sample at time t, the end of a plant step of length h; returns the reference there.
  ReferencePoint observe(double t, double h, double z) {
    const ReferencePoint r = ref_.at(t);
    const double e = z - r.depth;
    max_error_ = std::max(max_error_, std::abs(e));
    error_squared_ += e * e * h;
    while (t > legs_[leg_].until) ++leg_;
    const LegSpan& leg = legs_[leg_];
    const double past = z - leg.target;
    overshoot_ = std::max(overshoot_, leg.sigma != 0 ? leg.sigma * past : std::abs(past));
    const double dz = z - target_;
    if (std::abs(dz) > tolerance_) {
      inside_since_ = -1.0;
    } else if (inside_since_ < 0) {
      inside_since_ = t;
    }
    if (t > steady_from_) {
      steady_sum_ += dz * h;
      steady_time_ += h;
    }
    return r;
  }

  void reserve(std::size_t p) {
    TimeSeries& s = out_.series;
    for (std::vector<double>* c : {&s.time, &s.depth, &s.reference_depth, &s.velocity, &s.reference_velocity,
                                   &s.thrust_command, &s.thrust_applied, &s.error, &s.sliding, &s.measured_depth,
                                   &s.estimated_velocity}) {
      c->reserve(p);
    }
  }

  void record(double t) {
    TimeSeries& s = out_.series;
    s.time.push_back(t);
    s.depth.push_back(z_);
    s.reference_depth.push_back(ref_now_.depth);
    s.velocity.push_back(v_);
    s.reference_velocity.push_back(ref_now_.velocity);
    s.thrust_command.push_back(raw_);
    // At t+: an ideal thruster applies the new command from the tick on.
    s.thrust_applied.push_back(thruster_.start(thrust_, command_));
    s.error.push_back(z_ - ref_now_.depth);
    s.sliding.push_back(sliding_);
    s.measured_depth.push_back(measured_);
    s.estimated_velocity.push_back(estimator_.velocity());
  }

  void finish() {
    Metrics& m = out_.metrics;
    const double horizon = grid_.horizon;
    m.arrived = inside_since_ >= 0;
    m.arrival_time = m.arrived ? inside_since_ : kInfinity;
    m.reference_duration = ref_.duration();
    m.overshoot = std::max(0.0, overshoot_);
    m.max_error = max_error_;
    m.rms_error = std::sqrt(error_squared_ / horizon);
    m.steady_state_error = steady_time_ > 0 ? steady_sum_ / steady_time_ : z_ - target_;
    m.max_sliding = max_sliding_;
    m.time_saturated = time_saturated_;
    m.chattering = variation_ / horizon;
    m.thrust_impulse = impulse_;
    m.thrust_squared = squared_;
    m.max_velocity_estimate_error = max_velocity_error_;
    out_.plant_steps = steps_;
    out_.controller_ticks = ticks_;
    out_.disturbance_bound = disturbance_.bound();
  }

 public:
  // For the sliding-mode report.
  double first_sliding() const { return first_sliding_; }
  double first_error() const { return first_error_; }
  double gain_max() const { return gain_max_; }
  bool any_saturated() const { return any_saturated_; }
  std::int64_t ticks_per_sample() const { return grid_.ticks_per_sample; }

 private:
  const Reference& ref_;
  const SimulationConfig& cfg_;
  const SimulationGrid& grid_;
  Controller& ctl_;
  SimulationResult& out_;
  ThrusterModel thruster_;
  DisturbanceModel disturbance_;
  DepthSensor sensor_;
  VelocityEstimator estimator_;
  std::vector<double> events_;

  const double inv_a_, b_, n_, target_;
  double saturation_tolerance_ = 0;  // [N]
  bool constant_force_ = false;  // ideal thruster and constant disturbance: the fast path of hold()
  struct LegSpan {
    double until;   // [s] the leg is flown up to this time
    double target;  // [m]
    double sigma;   // direction of travel: +1 down, -1 up, 0 none
  };
  std::vector<LegSpan> legs_;
  bool exact_steps_ = false;     // whole rates: step times as i / steps_per_second_
  double steps_per_second_ = 0;  // controller rate x plant steps per tick, a whole number
  std::size_t leg_ = 0;
  double steady_from_ = 0, tolerance_ = 0, half_ = 0, decay_half_ = 0;
  std::int64_t slots_ = 0, records_ = 0, next_record_ = -1;  // series decimation
  std::int64_t until_sample_ = 1;                             // ticks to the next depth sample

  // Plant, thruster, disturbance and reference at the current time.
  double z_ = 0, v_ = 0, thrust_ = 0, d_ = 0;
  ReferencePoint ref_now_;
  // Controller side.
  double command_ = 0, raw_ = 0, sliding_ = 0, measured_ = 0, last_tick_ = 0, last_sample_ = 0;
  bool saturated_ = false, any_saturated_ = false;
  std::int64_t ticks_ = 0, steps_ = 0;
  // Accumulators.
  double max_error_ = 0, error_squared_ = 0, overshoot_ = 0, inside_since_ = -1, steady_sum_ = 0, steady_time_ = 0;
  double max_sliding_ = 0, first_sliding_ = 0, first_error_ = 0, gain_max_ = 0, time_saturated_ = 0, variation_ = 0;
  double impulse_ = 0, squared_ = 0, max_velocity_error_ = 0;
};

bool within(double value, double bound) { return value <= bound * (1.0 + 1e-9) + 1e-12; }

// The guarantee is a continuous-time result; the controller holds its command for a period T. Inside
// the layer the law is u = u_eq - K s/phi, so the sampled loop is s+ = (1 - K T/(phi a)) s: it converges
// without alternating in sign only while K T/(phi a) <= 1 for every a the bounds allow. And where the
// reference's feedforward jumps between two ticks (a thrust switch not synchronised with the
// controller), the stale command is applied for up to T, which moves s by up to |jump| T / a; inside the
// layer |s| stays below phi (1 - a_max eta / K), so that kick must fit in the margin phi a_max eta / K.
// Where the continuous-time argument carries over, not a sampled-data proof: bound_held is the check.
bool sampling_fast_enough(const Reference& ref, const SimulationConfig& cfg, const SlidingModeController& smc,
                          double gain, double layer, const SimulationGrid& grid) {
  const Uncertainty& u = smc.config().uncertainty;
  const double a_min = cfg.nominal.inertia - u.inertia;
  const double period = grid.controller_period;
  if (!(layer > 0 && a_min > 0 && gain > 0)) return false;
  if (!(gain * period <= layer * a_min)) return false;
  if (cfg.sync_to_reference) return true;
  std::vector<double> events;
  ref.events(grid.horizon, events);
  double jump = 0;  // [N] the largest jump of the nominal feedforward a_h z_d''
  for (const double t : events) {
    const double before = ref.at(std::nextafter(t, 0.0)).acceleration, after = ref.at(t).acceleration;
    jump = std::max(jump, cfg.nominal.inertia * std::abs(after - before));
  }
  return jump * period / a_min <= layer * smc.inertia_max() * u.eta / gain;
}

void report(const Reference& ref, const SimulationConfig& cfg, const SlidingModeController& smc,
            const Loop<SlidingModeController>& loop, SimulationResult& out) {
  SlidingModeReport& r = out.sliding_mode;
  const SlidingModeController::Config& c = smc.config();
  const Uncertainty& u = c.uncertainty;
  r.valid = true;
  r.gain_required = ref.peak_of(u.inertia, u.drag) + u.net_buoyancy + u.disturbance + smc.inertia_max() * u.eta;
  r.gain_max = loop.gain_max();
  r.error_bound = smc.error_bound();
  const ThrustLimits ff = ref.feedforward_range(cfg.nominal);
  r.feedforward_min = ff.min;
  r.feedforward_max = ff.max;
  r.margin_low = ff.min - cfg.actuator.min;
  r.margin_high = cfg.actuator.max - ff.max;
  const bool fixed = c.gain_mode == SlidingModeController::GainMode::Fixed;
  const double designed_gain = fixed ? c.gain : r.gain_required;
  r.margin_covers_gain = std::min(r.margin_low, r.margin_high) >= designed_gain;
  r.gain_covers_bounds = !fixed || c.gain >= r.gain_required;
  const HeaveModel& a = cfg.plant;
  const HeaveModel& n = cfg.nominal;
  r.bounds_cover_truth = within(std::abs(a.inertia - n.inertia), u.inertia) &&
                         within(std::abs(a.drag - n.drag), u.drag) &&
                         within(std::abs(a.net_buoyancy - n.net_buoyancy), u.net_buoyancy) &&
                         within(a.inertia, smc.inertia_max()) && within(out.disturbance_bound, u.disturbance);
  const double layer = c.switching == SlidingModeController::Switching::Sign ? 0.0 : c.boundary_layer;
  // |e| <= phi/lambda follows from |s| <= phi only from an error already inside the bound.
  r.starts_in_layer = std::abs(loop.first_sliding()) <= layer && std::abs(loop.first_error()) <= r.error_bound;
  r.sampling_fast_enough = sampling_fast_enough(ref, cfg, smc, r.gain_max, layer, out.grid);
  r.sensing_exact = cfg.sensor.noise == 0 && cfg.sensor.bias == 0 && loop.ticks_per_sample() == 1 &&
                    cfg.estimator.kind == VelocityEstimator::Kind::TrueVelocity;
  r.actuator_ideal = ThrusterModel(cfg.actuator).ideal();
  r.command_within_actuator = !loop.any_saturated();
  r.guarantee_applies = r.gain_covers_bounds && r.bounds_cover_truth && r.starts_in_layer &&
                        r.sampling_fast_enough && r.sensing_exact && r.actuator_ideal && r.command_within_actuator;
  r.bound_held = out.metrics.max_error <= r.error_bound;
}

// A strict weak order with NaN above everything (+infinity included): std::sort needs one, and a NaN
// compared with < is not.
bool nan_last_less(double a, double b) { return a < b || (!std::isnan(a) && std::isnan(b)); }

void sort_values(std::span<double> values) { std::sort(values.begin(), values.end(), nan_last_less); }

// Linear interpolation between order statistics at rank p (n - 1); infinities stay infinite.
double percentile(std::span<const double> sorted, double p) {
  const double rank = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  if (frac == 0 || sorted[lo] == sorted[hi]) return sorted[lo];
  if (std::isinf(sorted[hi])) return sorted[hi];
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

}  // namespace

inline SimulationResult simulate_reference(const Reference& reference, const SimulationConfig& config) {
  SimulationResult out;
  const ConfigCheck check = validate(reference, config);
  if (!check.ok()) {
    out.code = check.code;
    out.field = check.field;
    return out;
  }
  out.grid = grid(reference, config);
  switch (config.controller) {
    case ControllerKind::SlidingMode: {
      SlidingModeController c(config.sliding_mode, config.nominal);
      Loop<SlidingModeController> loop(reference, config, out.grid, c, out);
      loop.run();
      report(reference, config, c, loop, out);
      break;
    }
    case ControllerKind::Pid: {
      PidController c(config.pid, config.nominal, config.actuator.min, config.actuator.max);
      Loop<PidController> loop(reference, config, out.grid, c, out);
      loop.run();
      break;
    }
    case ControllerKind::Feedforward: {
      FeedforwardController c(config.nominal);
      Loop<FeedforwardController> loop(reference, config, out.grid, c, out);
      loop.run();
      break;
    }
  }
  return out;
}

inline MonteCarloResult run_reference_campaign(const Reference& reference, const MonteCarloConfig& config) {
  MonteCarloResult out;
  if (const ConfigCheck k = validate(reference, config); !k.ok()) {
    out.code = k.code;
    out.field = k.field;
    return out;
  }
  const auto n = static_cast<std::size_t>(config.runs);
  out.runs.resize(n);
  std::vector<SlidingModeReport> reports(n);
  std::vector<ReturnCode> codes(n, ReturnCode::Ok);
  // Band samples of run i at band time j for quantity q at (q * band_count + j) * n + i: each time's
  // values over the runs are contiguous for the percentiles.
  const auto band_count = static_cast<std::size_t>(series_size(grid(reference, config.base), config.band_points));
  std::vector<double> band_values(3 * band_count * n);
  out.bands.time.resize(band_count);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      const auto index = static_cast<std::int64_t>(i);
      SimulationConfig c = run_config(config, index);
      c.series_points = config.band_points;  // metrics do not depend on it
      const SimulationResult r = simulate_reference(reference, c);
      if (r.ok() && r.series.size() == band_count) {
        const std::vector<double>* columns[3] = {&r.series.depth, &r.series.error, &r.series.thrust_applied};
        for (std::size_t q = 0; q < 3; ++q) {
          for (std::size_t j = 0; j < band_count; ++j) band_values[(q * band_count + j) * n + i] = (*columns[q])[j];
        }
        if (i == 0) std::copy(r.series.time.begin(), r.series.time.end(), out.bands.time.begin());
      } else if (r.ok()) {
        codes[i] = ReturnCode::BandsOutOfRange;  // not reached: series_size() is the series' length
      }
      MonteCarloRun& run = out.runs[i];
      run.inputs = run_inputs(config, index);
      run.metrics = r.metrics;
      run.bound_held = r.sliding_mode.valid && r.sliding_mode.bound_held;
      run.guarantee_applies = r.sliding_mode.valid && r.sliding_mode.guarantee_applies;
      reports[i] = r.sliding_mode;
      if (codes[i] == ReturnCode::Ok) codes[i] = r.code;
    }
  };
  unsigned wanted = config.threads > 0 ? static_cast<unsigned>(config.threads) : std::thread::hardware_concurrency();
  wanted = std::clamp<unsigned>(wanted, 1u, static_cast<unsigned>(std::min<std::size_t>(n, 1u << 16)));
  std::vector<std::thread> workers;
  workers.reserve(wanted - 1);
  for (unsigned t = 1; t < wanted; ++t) {
    try {
      workers.emplace_back(work);
    } catch (...) {
      break;  // the system refused a thread: fewer workers, same results
    }
  }
  work();
  for (std::thread& w : workers) w.join();
  out.threads = static_cast<int>(workers.size() + 1);

  for (std::size_t i = 0; i < n; ++i) {
    if (codes[i] != ReturnCode::Ok) {
      out.code = codes[i];
      out.field = codes[i] == ReturnCode::BandsOutOfRange ? "band_points" : "spread";
      return out;
    }
  }
  // Statistics, in index order: independent of the thread count.
  std::vector<double> values(n);
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    const auto metric = static_cast<Metric>(m);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      values[i] = value(out.runs[i].metrics, metric);
      sum += values[i];
    }
    sort_values(values);
    out.summary[m] = {metric, values.front(), sum / static_cast<double>(n), percentile(values, 0.5),
                      percentile(values, 0.95), values.back()};
  }
  std::size_t worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const MonteCarloRun& r = out.runs[i];
    out.arrived += r.metrics.arrived ? 1 : 0;
    out.saturated += r.metrics.time_saturated > 0 ? 1 : 0;
    out.bound_held += r.bound_held ? 1 : 0;
    out.guarantee_applies += r.guarantee_applies ? 1 : 0;
    if (value(r.metrics, config.worst_by) > value(out.runs[worst].metrics, config.worst_by)) worst = i;
  }
  PercentileBand* bands[3] = {&out.bands.depth, &out.bands.error, &out.bands.thrust_applied};
  for (std::size_t q = 0; q < 3; ++q) {
    for (std::vector<double>* p : {&bands[q]->p5, &bands[q]->p50, &bands[q]->p95}) p->resize(band_count);
    for (std::size_t j = 0; j < band_count; ++j) {
      const std::span<double> at(band_values.data() + (q * band_count + j) * n, n);
      sort_values(at);
      bands[q]->p5[j] = percentile(at, 0.05);
      bands[q]->p50[j] = percentile(at, 0.5);
      bands[q]->p95[j] = percentile(at, 0.95);
    }
  }
  out.worst.index = static_cast<std::int64_t>(worst);
  out.worst.inputs = out.runs[worst].inputs;
  out.worst.config = run_config(config, out.worst.index);
  out.worst.metrics = out.runs[worst].metrics;
  out.worst.sliding_mode = reports[worst];
  return out;
}

}  // namespace heave::reference_loop
