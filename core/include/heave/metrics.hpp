#pragma once
// What one simulated run measured, and its decimated time series.
//
// Definitions (z the true depth, z_d the reference, z_e the reference's final depth, sigma = sign(z_e - z_0)
// the direction of travel, every sample at the end of each plant step and at t = 0):
//   arrival_time        the first sample time from which |z - z_e| <= arrival_tolerance holds at every later
//                       sample to the end of the run; kInfinity (arrived = false) if the last sample is outside.
//   overshoot           max(0, max sigma (z - z_e)) [m]; for sigma = 0 (a hover) max |z - z_e|.
//   max_error           max |z - z_d| [m].
//   rms_error           sqrt(sum (z - z_d)^2 h / horizon) [m], h the plant step ending at each sample.
//   steady_state_error  sum (z - z_e) h / sum h over the samples in the last steady_window seconds (signed) [m].
//   max_sliding         max |s| the sliding-mode controller computed at its ticks [m/s] (0 for others).
//   time_saturated      total length of the holds whose command lay outside the actuator limits by more than
//                       1e-9 of the larger limit's magnitude (rounding of a command designed at the limit
//                       does not count; the command is clipped either way) [s].
//   chattering          sum over ticks of |c_k - c_{k-1}| / horizon [N/s], c the saturated command sent to the
//                       thruster: its total variation per second.
//   thrust_impulse      integral of |T| dt, T the applied thrust [N s] (Simpson's rule on each plant step).
//   thrust_squared      integral of T^2 dt [N^2 s].
//   max_velocity_estimate_error  max |v_hat - z'| at the controller ticks [m/s].
//   shallowest_depth, deepest_depth  min z and max z over the samples [m] (the envelope's extremes).
//   energy_wh           with a power model (SimulationConfig::power): (hotel * horizon + integral of P_thr(T) dt)
//                       / 3600 [Wh], T the applied thrust, Simpson's rule on each plant step's stage values.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "heave/limits.hpp"

namespace heave {

struct MetricsConfig {
  double arrival_tolerance = 0.01;  // [m] half-width of the arrival band around the final depth
  double steady_window = 1.0;       // [s] at the end of the run, for steady_state_error
};

struct Metrics {
  bool arrived = false;
  double arrival_time = kInfinity;     // [s]
  double reference_duration = 0;       // [s] when the reference itself arrives (Reference::duration)
  double overshoot = 0;                // [m]
  double max_error = 0;                // [m]
  double rms_error = 0;                // [m]
  double steady_state_error = 0;       // [m], signed
  double max_sliding = 0;              // [m/s]
  double time_saturated = 0;           // [s]
  double chattering = 0;               // [N/s]
  double thrust_impulse = 0;           // [N s]
  double thrust_squared = 0;           // [N^2 s]
  double max_velocity_estimate_error = 0;  // [m/s]
  double shallowest_depth = 0;         // [m]
  double deepest_depth = 0;            // [m]
  std::optional<double> energy_wh;     // [Wh], with a power model
};

// The metrics as an enumeration, for Monte-Carlo statistics.
enum class Metric : unsigned char {
  ArrivalTime,
  Overshoot,
  MaxError,
  RmsError,
  SteadyStateError,  // as |steady_state_error|
  MaxSliding,
  TimeSaturated,
  Chattering,
  ThrustImpulse,
  ThrustSquared,
  VelocityEstimateError,
};
inline constexpr std::size_t kMetricCount = 11;

std::string_view name(Metric m);  // "arrival_time", "overshoot", ...
double value(const Metrics& metrics, Metric m);

// What the sliding-mode controller's guarantee needs, and whether this run had it (heave-model.md
// section 6). The theorem (s s' <= -eta |s| outside the layer, so |s| <= phi is kept and |e| <= error_bound)
// holds on a run when the bounds hold for the truth, the gain covers them, the run starts in the layer,
// and the control law is applied as computed: exact sensing, an ideal thruster, and a command that never
// left the actuator range. guarantee_applies is the conjunction of those six; when it is false the bound
// is not promised, whatever bound_held says. margin_covers_gain is the design-time check on the
// reference (both margins >= K at e = 0): sufficient for the command to stay in range near the reference,
// but conservative, since inside the layer only |s|/phi of K is used.
struct SlidingModeReport {
  bool valid = false;              // the run used the sliding-mode controller
  double gain_required = 0;        // [N] max over the reference of K at e = 0:
                                   //   max(da |z_d''| + db z_d'^2) + dN + D + a_max eta
  double gain_max = 0;             // [N] the largest K the controller used
  double error_bound = 0;          // [m] phi/lambda (2 phi/(e lambda) for the integral surface)
  double feedforward_min = 0;      // [N] range of the nominal u_d over the reference
  double feedforward_max = 0;      // [N]
  double margin_low = 0;           // [N] feedforward_min - actuator min
  double margin_high = 0;          // [N] actuator max - feedforward_max
  bool margin_covers_gain = false; // design check: both margins >= gain_required
  bool gain_covers_bounds = false; // the gain is at least what the bounds need (always, from bounds)
  bool bounds_cover_truth = false; // the stated bounds hold for this run's true plant and disturbance
  bool starts_in_layer = false;    // |s| <= phi and |e| <= error_bound at the first tick (else a
                                   // reaching phase, or the initial error's decay, comes first)
  bool sampling_fast_enough = false;  // the continuous-time argument carries over to the held command:
                                   // K T / (phi a_min) <= 1 (the layer's sampled loop converges without
                                   // alternating), and a feedforward jump between ticks moves s by at
                                   // most the layer's margin phi a_max eta / K (0 with sync_to_reference)
  bool sensing_exact = false;      // noise-free, unbiased depth at every tick and the true velocity
  bool actuator_ideal = false;     // no lag and no rate limit
  bool command_within_actuator = false;  // the command never left the actuator range during the run
  bool guarantee_applies = false;  // gain_covers_bounds, bounds_cover_truth, starts_in_layer,
                                   // sampling_fast_enough, sensing_exact, actuator_ideal and
                                   // command_within_actuator
  bool bound_held = false;         // max_error <= error_bound in this run
};

// The decimated time series, one column per quantity, sampled at controller ticks (and the end).
struct TimeSeries {
  std::vector<double> time;                // [s]
  std::vector<double> depth;               // true z [m]
  std::vector<double> reference_depth;     // z_d [m]
  std::vector<double> velocity;            // true z' [m/s]
  std::vector<double> reference_velocity;  // z_d' [m/s]
  std::vector<double> thrust_command;      // the controller's command, before saturation [N]
  std::vector<double> thrust_applied;      // the thruster's force [N]
  std::vector<double> error;               // z - z_d [m]
  std::vector<double> sliding;             // s [m/s] (0 for other controllers)
  std::vector<double> measured_depth;      // the last depth sample [m]
  std::vector<double> estimated_velocity;  // v_hat [m/s]
  std::size_t size() const { return time.size(); }
};

}  // namespace heave
