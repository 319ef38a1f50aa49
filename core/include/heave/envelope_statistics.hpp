#pragma once
// The envelope over the runs of a Monte-Carlo (heave-model.md section 11): how many runs breached it,
// the breach probability with its Wilson score interval, and the percentiles of the extreme depths.
//
// Wilson score interval at 95 % (z = 1.959963984540054, the 0.975 quantile of the normal law), for k
// breaches in n runs, p = k/n:
//     centre = (p + z^2/(2n)) / (1 + z^2/n),   half = z sqrt(p(1-p)/n + z^2/(4n^2)) / (1 + z^2/n)
//     lower = max(0, centre - half), upper = min(1, centre + half)   (lower = 0 exactly when k = 0,
//     upper = 1 exactly when k = n).
// "Is P(breach) below p_max?": yes when upper < p_max, no when lower > p_max, otherwise not enough runs
// to say (the interval straddles p_max). With no breach the answer is yes once n > z^2 (1 - p_max)/p_max
// (3838 runs for 1e-3).
//
// Percentiles: linear interpolation between order statistics at rank p (n - 1) (numpy's default), as
// the Monte-Carlo summary.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "heave/envelope.hpp"
#include "heave/monte_carlo.hpp"

namespace heave {

inline constexpr double kWilsonZ95 = 1.959963984540054;

struct BinomialInterval {
  double estimate = 0;  // k/n
  double lower = 0;     // Wilson score, 95 %
  double upper = 0;
};
BinomialInterval wilson_interval(std::int64_t k, std::int64_t n, double z = kWilsonZ95);

enum class RiskAnswer : unsigned char { Yes, No, NotEnoughRuns };
std::string_view name(RiskAnswer a);  // "yes", "no", "not_enough_runs"
RiskAnswer below(const BinomialInterval& interval, double p_max);
// The fewest runs, all without a breach, for which the answer is yes.
std::int64_t runs_for_yes_without_breach(double p_max, double z = kWilsonZ95);

struct DepthPercentiles {
  double min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0;  // [m]
};
DepthPercentiles percentiles(std::span<const double> values);  // values need not be sorted

struct EnvelopeStatistics {
  std::int64_t runs = 0;
  std::int64_t breached = 0;  // runs whose true depth left the envelope at some sample
  BinomialInterval breach_probability;
  DepthPercentiles deepest;             // of each run's deepest true depth [m]
  DepthPercentiles shallowest;          // of each run's shallowest true depth [m]
  std::optional<RiskAnswer> below_max;  // with a max_breach_probability
};

// From each run's metrics (shallowest_depth, deepest_depth): a run breaches when breach() finds one.
EnvelopeStatistics envelope_statistics(const Envelope& envelope, std::span<const MonteCarloRun> runs,
                                       std::optional<double> max_breach_probability);

}  // namespace heave
