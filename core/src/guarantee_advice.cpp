// The guarantee's failed conditions turned into the settings that would make them hold. Each value
// comes from the inequality the report checks (guarantee_report.cpp, heave-model.md section 6), solved for
// the setting, with the run's own numbers; docs/simulation.md "Guarantee advice" writes them out.
#include "heave/guarantee_advice.hpp"

#include <algorithm>
#include <cmath>

#include "guarantee_report.hpp"

namespace heave {
namespace {

// K at e = 0 over the reference, the report's gain_required, or the fixed gain.
double gain_needed(const Reference& ref, const SimulationConfig& cfg) {
  const SlidingModeController::Config& c = cfg.sliding_mode;
  if (c.gain_mode == SlidingModeController::GainMode::Fixed) return c.gain;
  return gain_required(ref, SlidingModeController(c, cfg.nominal));
}

}  // namespace

double round_up_significant(double x, int digits) {
  if (!(x > 0) || !std::isfinite(x)) return x;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(x))));
  double r = std::ceil(x * scale * (1.0 - 1e-12)) / scale;
  if (r < x) r = std::nextafter(r, INFINITY);  // never below the need, also after the division
  return r;
}

std::optional<double> margin_for_gain(const SimulationConfig& cfg, const ThrustLimits& designed,
                                      const Redesign& redesign) {
  const double hover = cfg.nominal.net_buoyancy;
  const double room = std::min(hover - designed.min, designed.max - hover);  // d must stay below it
  if (!(room > 0) || !redesign) return std::nullopt;
  const auto covered = [&](double d) {
    if (!(d < room)) return false;
    const std::optional<Reference> ref = redesign({designed.min + d, designed.max - d});
    if (!ref) return false;
    const ThrustLimits ff = ref->feedforward_range(cfg.nominal);
    return std::min(ff.min - cfg.actuator.min, cfg.actuator.max - ff.max) >= gain_needed(*ref, cfg);
  };
  if (covered(0.0)) return 0.0;
  // Scanned in 64 steps first: near the closed range the mission may be refused (too slow a plan),
  // so "covered" is not monotone there; then bisected between the last step short and the first covered.
  double lo = 0, hi = -1;
  for (int k = 1; k < 64 && hi < 0; ++k) {
    const double d = room * k / 64.0;
    if (covered(d))
      hi = d;
    else
      lo = d;
  }
  if (hi < 0) return std::nullopt;
  for (int i = 0; i < 40 && hi - lo > 1e-6 * room; ++i) {
    const double mid = 0.5 * (lo + hi);
    (covered(mid) ? hi : lo) = mid;
  }
  const double d = round_up_significant(hi);
  return covered(d) ? std::optional<double>(d) : std::optional<double>(hi);
}

GuaranteeNeeds guarantee_needs(const Reference& ref, const SimulationConfig& cfg, const SimulationResult& out,
                               const ThrustLimits& designed, const Redesign& redesign) {
  GuaranteeNeeds n;
  const SlidingModeReport& r = out.sliding_mode;
  if (!r.valid || r.guarantee_applies) return n;
  const SlidingModeController::Config& c = cfg.sliding_mode;
  const Uncertainty& u = c.uncertainty;
  const bool sign = c.switching == SlidingModeController::Switching::Sign;
  const double layer = sign ? 0.0 : c.boundary_layer;
  // The K the inequalities are solved with: the largest the run used, or what the bounds need at the
  // reference if that is larger (a faster controller samples nearer the reference's peaks).
  const double gain = std::max(r.gain_max, r.gain_required);

  if (!r.gain_covers_bounds) n.fixed_gain_min = round_up_significant(r.gain_required);

  if (!r.bounds_cover_truth) {
    const HeaveModel& a = cfg.plant;
    const HeaveModel& h = cfg.nominal;
    const double da = std::abs(a.inertia - h.inertia), db = std::abs(a.drag - h.drag);
    const double dn = std::abs(a.net_buoyancy - h.net_buoyancy);
    if (!within(da, u.inertia)) n.inertia_bound_min = round_up_significant(da);
    if (!within(db, u.drag)) n.drag_bound_min = round_up_significant(db);
    if (!within(dn, u.net_buoyancy)) n.net_buoyancy_bound_min = round_up_significant(dn);
    // a_max defaults to a_h + da, which the inertia bound above then covers; a given one may not.
    if (u.inertia_max > 0 && !within(a.inertia, u.inertia_max)) n.inertia_max_min = round_up_significant(a.inertia);
    if (!within(out.disturbance_bound, u.disturbance))
      n.disturbance_bound_min = round_up_significant(out.disturbance_bound);
  }

  if (sign && (!r.starts_in_layer || !r.sampling_fast_enough)) n.use_boundary_layer = true;

  // |s(0)| <= phi and |e(0)| <= error_bound; the bound is proportional to phi (phi/lambda, or
  // 2 phi/(e lambda)), so phi >= phi |e(0)| / error_bound.
  if (!sign && !r.starts_in_layer && !out.series.sliding.empty() && r.error_bound > 0) {
    const double s0 = std::abs(out.series.sliding.front()), e0 = std::abs(out.series.error.front());
    n.boundary_layer_min = round_up_significant(std::max(s0, e0 * layer / r.error_bound));
  }

  // K T <= phi a_min, and (without sync) jump T / a_min <= phi a_max eta / K, solved for 1/T; rounded
  // up to two significant digits, which leaves room for a K a little larger at the new ticks.
  const double a_min = cfg.nominal.inertia - u.inertia;
  const double a_max = SlidingModeController(c, cfg.nominal).inertia_max();
  if (!sign && !r.sampling_fast_enough && layer > 0 && a_min > 0 && gain > 0) {
    const double loop_rate = gain / (layer * a_min);
    const double jump = cfg.sync_to_reference ? 0.0 : feedforward_jump(ref, cfg.nominal, out.grid.horizon);
    const double kick_rate = u.eta > 0 ? jump * gain / (a_min * layer * a_max * u.eta) : (jump > 0 ? INFINITY : 0.0);
    const double need = std::max(loop_rate, kick_rate);
    if (std::isfinite(need)) n.controller_rate_min = round_up_significant(need, 2);
    if (kick_rate > loop_rate) n.controller_rate_min_synced = round_up_significant(loop_rate, 2);
  }

  if (!r.sensing_exact) {
    n.remove_noise = cfg.sensor.noise != 0;
    n.remove_bias = cfg.sensor.bias != 0;
    n.sample_every_tick = out.grid.ticks_per_sample != 1;
    n.use_true_velocity = cfg.estimator.kind != VelocityEstimator::Kind::TrueVelocity;
  }
  if (!r.actuator_ideal) {
    n.remove_lag = cfg.actuator.time_constant > 0;
    n.remove_rate_limit = cfg.actuator.rate_limit > 0;
  }

  // Both margins >= K keeps the command in range near the reference; where the run's command went
  // further out (the series shows by how much), that excess is what more margin must absorb.
  if (!r.command_within_actuator) {
    const std::optional<double> designed_for_gain =
        !r.margin_covers_gain && redesign ? margin_for_gain(cfg, designed, redesign) : std::nullopt;
    if (designed_for_gain && *designed_for_gain > 0) {
      n.margin_increase = designed_for_gain;
    } else if (!r.margin_covers_gain && redesign && !designed_for_gain) {
      n.margin_cannot_cover = true;
    } else {
      double add = gain - std::min(r.margin_low, r.margin_high);
      for (const double cmd : out.series.thrust_command) {
        add = std::max({add, cmd - cfg.actuator.max, cfg.actuator.min - cmd});
      }
      if (add > 0) n.margin_increase = round_up_significant(add);
    }
  }
  return n;
}

}  // namespace heave
