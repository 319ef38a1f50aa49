#pragma once
// What would make the sliding-mode guarantee hold on a run where it does not (heave-model.md section 6,
// docs/simulation.md "Guarantee advice"): for every failed condition of the SlidingModeReport, the
// setting that fails it and the value that would make it hold, computed from the same inequalities the
// report checks. Each need is for its own condition on this run's numbers: applying one can change
// another (a larger gain asks for a faster controller and more margin), so a client re-simulates after
// each change. The API (api/src/guarantee_advice.cpp) turns these into request fields and words.
#include <functional>
#include <optional>

#include "heave/reference.hpp"
#include "heave/simulation.hpp"

namespace heave {

struct GuaranteeNeeds {
  // gain_covers_bounds: the fixed gain K is below what the bounds need [N].
  std::optional<double> fixed_gain_min;
  // bounds_cover_truth: the uncertainty bounds each would have to be at least (unset: already covers).
  std::optional<double> inertia_bound_min, drag_bound_min, net_buoyancy_bound_min;  // [kg], [kg/m], [N]
  std::optional<double> inertia_max_min, disturbance_bound_min;                      // [kg], [N]
  // starts_in_layer and sampling_fast_enough with sign switching: there is no layer to be in.
  bool use_boundary_layer = false;
  // starts_in_layer: the layer phi that contains the first tick's |s| and |e| [m/s] (from the series'
  // first sample; unset when the run recorded no series).
  std::optional<double> boundary_layer_min;
  // sampling_fast_enough: the controller rate at which both sampled-loop inequalities hold [Hz], and
  // the rate that suffices when the controller also ticks at the reference's switches (the second
  // inequality then has no kick to absorb); unset: the rate is not what fails.
  std::optional<double> controller_rate_min;
  std::optional<double> controller_rate_min_synced;
  // sensing_exact: what is not exact.
  bool remove_noise = false, remove_bias = false, sample_every_tick = false, use_true_velocity = false;
  // actuator_ideal: what is not ideal.
  bool remove_lag = false, remove_rate_limit = false;
  // command_within_actuator: thrust margin to add on each side of the designed bounds [N] (unset: the
  // margins already cover K and the series shows no excess to size it by).
  std::optional<double> margin_increase;
  bool margin_cannot_cover = false;  // no narrower designed range has margins covering its gain
};

// Designs the reference again within other designed thrust bounds (the same mission), or nothing when
// the mission is infeasible there.
using Redesign = std::function<std::optional<Reference>(const ThrustLimits& designed)>;

// The needs of a sliding-mode run of `reference` under `config` whose report is `result.sliding_mode`
// (all unset when the guarantee applies or the run was not sliding mode). With `redesign`, the margin
// increase is the smallest that makes both margins cover the gain of the reference designed within
// the narrower bounds (margin_for_gain); without it, this reference's gain less its margin.
GuaranteeNeeds guarantee_needs(const Reference& reference, const SimulationConfig& config,
                               const SimulationResult& result, const ThrustLimits& designed = {},
                               const Redesign& redesign = {});

// The smallest d >= 0 for which the reference designed within [designed.min + d, designed.max - d]
// has both margins (its nominal feedforward range to config.actuator's limits) at least the gain its
// uncertainty bounds need (K at e = 0: the report's gain_required; a fixed gain as it is), rounded up
// to 3 significant digits; unset when no d does before the designed range closes on the hover thrust.
// Narrower bounds make a slower reference that needs less K, so d can be far below K - margin.
std::optional<double> margin_for_gain(const SimulationConfig& config, const ThrustLimits& designed, const Redesign& redesign);

// x rounded up to `digits` significant digits (12.31 -> 12.4): advice never rounds below the need.
double round_up_significant(double x, int digits = 3);

}  // namespace heave
