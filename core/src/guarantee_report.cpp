// The sliding-mode guarantee report of a run (docs/simulation.md section 2, "The guarantee").
#include "guarantee_report.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heave {

double feedforward_jump(const Reference& ref, const HeaveModel& nominal, double horizon) {
  std::vector<double> events;
  ref.events(horizon, events);
  double jump = 0;
  for (const double t : events) {
    const double before = ref.at(std::nextafter(t, 0.0)).acceleration, after = ref.at(t).acceleration;
    jump = std::max(jump, nominal.inertia * std::abs(after - before));
  }
  return jump;
}

double gain_required(const Reference& ref, const SlidingModeController& smc) {
  const Uncertainty& u = smc.config().uncertainty;
  return ref.peak_of(u.inertia, u.drag) + u.net_buoyancy + u.disturbance + smc.inertia_max() * u.eta;
}

namespace {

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
  const double jump = feedforward_jump(ref, cfg.nominal, grid.horizon);
  return jump * period / a_min <= layer * smc.inertia_max() * u.eta / gain;
}

}  // namespace

void report_guarantee(const Reference& ref, const SimulationConfig& cfg, const SlidingModeController& smc,
                      const LoopFacts& loop, SimulationResult& out) {
  SlidingModeReport& r = out.sliding_mode;
  const SlidingModeController::Config& c = smc.config();
  const Uncertainty& u = c.uncertainty;
  r.valid = true;
  r.gain_required = gain_required(ref, smc);
  r.gain_max = loop.gain_max;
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
  r.starts_in_layer = std::abs(loop.first_sliding) <= layer && std::abs(loop.first_error) <= r.error_bound;
  r.sampling_fast_enough = sampling_fast_enough(ref, cfg, smc, r.gain_max, layer, out.grid);
  r.sensing_exact = cfg.sensor.noise == 0 && cfg.sensor.bias == 0 && loop.ticks_per_sample == 1 &&
                    cfg.estimator.kind == VelocityEstimator::Kind::TrueVelocity;
  r.actuator_ideal = ThrusterModel(cfg.actuator).ideal();
  r.command_within_actuator = !loop.any_saturated;
  r.guarantee_applies = r.gain_covers_bounds && r.bounds_cover_truth && r.starts_in_layer && r.sampling_fast_enough &&
                        r.sensing_exact && r.actuator_ideal && r.command_within_actuator;
  r.bound_held = out.metrics.max_error <= r.error_bound;
}

}  // namespace heave
