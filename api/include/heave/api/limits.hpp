#pragma once
// What one request may cost, in one place. Errors quote these numbers, tests/api checks them against
// the core's kSimulationLimits (each is at most the core's), and the README lists them.
#include <cstddef>
#include <cstdint>

#include "heave/simulation_limits.hpp"

namespace heave::api {

inline constexpr int kDefaultSamples = 200;     // samples of a trajectory when the request names none
inline constexpr int kMaxSamples = 20000;       // per trajectory in one response
inline constexpr int kMaxJsonDepth = 16;        // nesting of a request document
inline constexpr std::size_t kMaxBodyBytes = 1 << 20;  // request body [bytes] (HTTP 413 beyond)
inline constexpr std::size_t kMaxPowerTablePoints = 1000;  // points of a thruster power table

// Mission files (heave import, POST /api/v1/import; docs/missions.md): what one file may hold.
inline constexpr std::size_t kMaxMissionFileBytes = kMaxBodyBytes;
inline constexpr std::size_t kMaxMissionLines = 20'000;  // lines of a text file (.bhv, QGC WPL)
inline constexpr std::size_t kMaxMissionItems = 10'000;  // mission items, or behaviour/process blocks
// Set-points of one export (CSV rows, uTimerScript events): the rate times the duration, plus the
// switch instants. At about 60 bytes a row, 4 to 6 MB.
inline constexpr std::size_t kMaxExportSetpoints = 100'000;
inline constexpr double kDefaultSetpointRateHz = 10.0;
inline constexpr double kMaxSetpointRateHz = 1000.0;
// Set-point streams (heave stream, POST /api/v1/stream; stream_codec.hpp) take their rate in the same
// range, and hold at most kMaxStreamSetpoints set-points (one hour at the top rate). A stream over HTTP
// holds a worker thread for as long as it lasts, so its trajectory may last at most
// kMaxStreamDurationS and at most kDefaultMaxStreams run at once (the server's --max-streams, always
// fewer than its --threads; a stream beyond it is answered 503, service-unavailable).
inline constexpr std::int64_t kMaxStreamSetpoints = 3'600'000;
inline constexpr double kMaxStreamDurationS = 3600.0;
inline constexpr int kDefaultMaxStreams = 4;

// The simulation endpoints answer synchronously, so their cost is bounded in plant steps (RK4 steps of
// the true plant: horizon / min(plant step, controller period) per run), which the time of a run grows
// with. Measured on the project's 2-core build machine (Release, docs/simulation.md section 8): 30 ns
// a step with nothing but the plant and the controller, 60 to 130 ns with the observer, a lagged
// thruster and a 16-component random disturbance, about 400 ns with 64 components; so 2e7 steps take
// 0.6 to 8 s unweighted; hence the weights below.
//
// Fuzz builds (HEAVE_FUZZ_BUDGET, set by fuzz/CMakeLists.txt) divide the plant-step budgets by
// kFuzzBudgetDivisor: under ASan, UBSan and libFuzzer's instrumentation a step costs 20 to 40 us with
// every model on, so a request at the full budget would outlast the fuzzer's -timeout of 10 s by far; at
// 1/2500 of it the slowest request (a Monte-Carlo on one core) takes about 2 s. The same code checks the
// same bounds, only smaller. Every other build uses the numbers as they are.
#ifdef HEAVE_FUZZ_BUDGET
inline constexpr std::int64_t kFuzzBudgetDivisor = 2500;
#else
inline constexpr std::int64_t kFuzzBudgetDivisor = 1;
#endif

// The budgets count weighted plant steps: a step costs 1 plus kSinusoidStepCost for every sinusoid of
// the disturbance (the sine and each random component), measured as about 6 ns on a bare step of about
// 30 ns (docs/simulation.md). Weighted, a request at either bound costs about the same CPU time whatever
// its disturbance: at most about 1 s for one simulation, 2 to 3 s for a Monte-Carlo on both cores.
inline constexpr double kSinusoidStepCost = 0.25;
// Weighted plant steps of one simulation (each of the three runs of /compare): the core's own bound.
inline constexpr std::int64_t kMaxPlantStepsPerRun = kSimulationLimits.max_plant_steps / kFuzzBudgetDivisor;
// Weighted plant steps of a whole Monte-Carlo request, runs x steps per run (the core allows 1e9): ten
// times the bound before the lanes (issue 16), so that 1000 runs of a 60 s dive at 1 ms with a wave and
// 16 random components (3.15e8) are accepted; such a request takes about 0.2 s on two idle cores (simulation.md 8.5).
inline constexpr std::int64_t kMaxMonteCarloPlantSteps = 500'000'000 / kFuzzBudgetDivisor;
inline constexpr std::int64_t kMaxMonteCarloRuns = 10'000;
inline constexpr std::int64_t kDefaultMonteCarloRuns = 100;
// Samples of a simulated time series (the core allows 1e5), per run.
inline constexpr std::int64_t kMaxSeriesPoints = 20'000;
inline constexpr std::int64_t kDefaultSeriesPoints = 1'000;
// Times of the Monte-Carlo percentile bands, and runs x band points (3 doubles each are kept while the
// request runs: 48 MB at the bound).
inline constexpr std::int64_t kMaxBandPoints = 2'000;
inline constexpr std::int64_t kMaxBandSamples = 2'000'000;
inline constexpr std::int64_t kDefaultBandPoints = 100;

}  // namespace heave::api
