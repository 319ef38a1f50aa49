#pragma once
// Closed-loop simulation of a depth controller flying a reference on a vehicle whose parameters it does
// not know exactly (the second half of the seed paper).
//
//     true plant      a z'' + b z'|z'| + N = T(t) + d(t)         (SimulationConfig::plant, the truth)
//     thruster        T follows the saturated, held command c_k   (actuator.hpp)
//     disturbance     d(t)                                        (disturbance.hpp)
//     sensing         depth samples with noise and bias, a velocity estimate   (sensor.hpp)
//     controller      c_k from the estimates, the reference and the nominal model   (controllers.hpp)
//
// Time. The controller ticks at t_k = k/controller_rate; the command is held until the next tick (zero-
// order hold). Between ticks the plant is integrated with classical RK4 in n = ceil(period/plant_step)
// equal steps, with the thrust T and the disturbance d evaluated exactly at every RK4 stage time (both are
// known functions of time over a hold), so the integration is fourth order in the step. With
// sync_to_reference, the controller also ticks at the reference's switch instants (Reference::events)
// without a new depth sample: an executor that knows when its plan switches thrust. Without it a switch
// between ticks is late by up to one period.
//
// Order at a tick: the estimator predicts over the last hold with the last command; if a depth sample is
// due (every controller_rate/sensor rate ticks) the sensor samples the true depth and the estimator
// corrects; the controller computes its command; the thruster saturates it and holds it.
//
// Cost. Per plant step: one RK4 step (four drag evaluations), two thruster advances, two disturbance
// advances (one complex rotation per sinusoid), one reference evaluation, a few comparisons for the
// metrics. Per tick: the estimator and the controller. No allocation and no virtual call inside the loop:
// the loop is a template instantiated once per controller type; the series is decimated by a counter and
// its columns are allocated once. Every request is bounded by kSimulationLimits (validate()).
#include <cstdint>
#include <optional>
#include <string_view>

#include "heave/actuator.hpp"
#include "heave/controllers.hpp"
#include "heave/disturbance.hpp"
#include "heave/metrics.hpp"
#include "heave/model.hpp"
#include "heave/power.hpp"
#include "heave/reference.hpp"
#include "heave/result.hpp"
#include "heave/sensor.hpp"
#include "heave/simulation_limits.hpp"
#include "heave/state.hpp"

namespace heave {

struct SimulationConfig {
  HeaveModel plant;    // the truth: a [kg], b [kg/m], N [N]
  HeaveModel nominal;  // what the controller and the observer believe (normally what planned the reference)

  bool start_at_reference = true;  // start at the reference's start depth and its velocity at t = 0
  State initial;                   // the true initial state otherwise [m], [m/s]

  double horizon = 0;         // simulated time [s]; 0: the reference's duration plus settle_time
  double settle_time = 5.0;   // [s]
  double plant_step = 1e-3;   // longest RK4 step [s]
  double controller_rate = 100.0;  // [Hz]
  bool sync_to_reference = false;  // also tick at the reference's switch instants

  ThrusterModel::Config actuator;
  bool hold_first_command = true;  // the thruster starts at the first command (no start-up transient)
  double initial_thrust = 0;       // [N] its start value otherwise

  DisturbanceModel::Config disturbance;
  DepthSensor::Config sensor;
  VelocityEstimator::Config estimator;

  ControllerKind controller = ControllerKind::SlidingMode;
  SlidingModeController::Config sliding_mode;
  PidController::Config pid;

  MetricsConfig metrics;
  std::optional<PowerModel> power;  // with one, metrics.energy_wh: hotel load and the applied thrust's power
  std::int64_t series_points = 1000;  // at most this many time-series samples; 0: none
};

// A refused configuration: the code and the field it is about, as a dotted path of SimulationConfig's
// members ("actuator.time_constant", "sliding_mode.uncertainty.eta", "reference"), "" when Ok.
using ConfigCheck = Status;

ConfigCheck validate(const Reference& reference, const SimulationConfig& config);

// The resolved time grid of a run (validate() checks it against kSimulationLimits).
struct SimulationGrid {
  double horizon = 0;               // [s]
  double controller_period = 0;     // [s]
  std::int64_t controller_ticks = 0;  // regular ticks
  std::int64_t steps_per_tick = 0;  // plant steps per regular hold
  double plant_step = 0;            // [s] of regular holds, <= config plant_step
  std::int64_t plant_steps = 0;     // all regular plant steps of the run
  std::int64_t ticks_per_sample = 1;  // controller ticks per depth sample
};
SimulationGrid grid(const Reference& reference, const SimulationConfig& config);

// The number of samples simulate() records in its time series on this grid: the regular ticks
// floor(j N / (P - 1)) and the end, min(P - 1, controller_ticks) + 1 for P = series_points >= 2; P below 2.
std::int64_t series_size(const SimulationGrid& grid, std::int64_t series_points);

struct SimulationResult : Status {  // field: see ConfigCheck
  Metrics metrics;
  SlidingModeReport sliding_mode;  // valid only for the sliding-mode controller
  TimeSeries series;
  SimulationGrid grid;
  std::int64_t plant_steps = 0;       // taken, including those of split holds
  std::int64_t controller_ticks = 0;  // taken, including the reference-synchronised ones
  double disturbance_bound = 0;       // [N] sure bound of |d(t)| (DisturbanceModel::bound)
};

// Runs one simulation. Deterministic: the same reference and config give the same numbers, bit for bit.
SimulationResult simulate(const Reference& reference, const SimulationConfig& config);

// The paper's argument in numbers (heave-model.md section 7): the time-optimal plan, the fastest quintic
// and the fastest filtered step of one rest-to-rest depth change, all designed for config.nominal within
// the same `designed` thrust bounds, flown by the same closed loop `config`. The filtered step's design
// tolerance is config.metrics.arrival_tolerance, so all three arrive by the same definition. With
// config.horizon = 0 each run lasts its own reference's duration plus config.settle_time.
// field: as in ConfigCheck; "designed" for the thrust bounds, "reference" for the depths.
struct TrackingComparison : Status {
  BaselineComparison durations;
  SimulationResult time_optimal, quintic, filtered_step;
};
TrackingComparison compare_tracking(const ThrustLimits& designed, double start_depth, double target_depth,
                                    const SimulationConfig& config);
// The same runs for references already designed (a caller that checks their cost first); the
// durations are the references' own.
TrackingComparison track_references(const Reference& time_optimal, const Reference& quintic,
                                    const Reference& filtered_step, const SimulationConfig& config);

}  // namespace heave
