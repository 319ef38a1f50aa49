#pragma once
// The cost bounds of the closed-loop simulator: every simulate or Monte-Carlo request is refused with a
// ReturnCode (never clamped) when it would exceed them, so that no request can run unbounded. The
// messages of result.cpp quote these values; docs/simulation.md lists them. One source of truth: change
// them here only.
#include <cstdint>

namespace heave {

struct SimulationLimits {
  double max_horizon = 86400.0;        // simulated time of one run [s] (one day)
  double min_plant_step = 1.0e-5;      // RK4 step of the plant [s]
  double max_plant_step = 1.0;         // [s]
  std::int64_t max_plant_steps = 20'000'000;  // plant steps in one run (about 1 s of CPU at 1 ms steps)
  double max_controller_rate = 1.0e5;  // [Hz]
  std::int64_t max_series_points = 100'000;   // samples of the decimated time series
  std::int64_t max_monte_carlo_runs = 10'000;
  std::int64_t max_monte_carlo_steps = 1'000'000'000;  // plant steps summed over all runs of one request
  int max_threads = 64;                // worker threads of one Monte-Carlo request
  std::int64_t max_band_points = 10'000;      // times of the Monte-Carlo percentile bands
  std::int64_t max_band_samples = 10'000'000; // runs x band points: 3 doubles each are kept (240 MB)
  int max_disturbance_components = 64; // sinusoids of the band-limited random disturbance
  double min_steps_per_period = 10.0;  // plant steps per period of the fastest disturbance sinusoid
  double max_settle_time = 86400.0;    // time simulated after the reference ends when the horizon is automatic [s]
};

inline constexpr SimulationLimits kSimulationLimits{};

}  // namespace heave
