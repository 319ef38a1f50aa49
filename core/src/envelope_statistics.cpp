#include "heave/envelope_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heave {

BinomialInterval wilson_interval(std::int64_t k, std::int64_t n, double z) {
  if (n <= 0) return {0, 0, 1};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denominator;
  BinomialInterval out{p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (k == 0) out.lower = 0.0;  // exact: centre == half up to rounding
  if (k == n) out.upper = 1.0;
  return out;
}

std::string_view name(RiskAnswer a) {
  switch (a) {
    case RiskAnswer::Yes: return "yes";
    case RiskAnswer::No: return "no";
    case RiskAnswer::NotEnoughRuns: return "not_enough_runs";
  }
  return "unknown";
}

RiskAnswer below(const BinomialInterval& interval, double p_max) {
  if (interval.upper < p_max) return RiskAnswer::Yes;
  if (interval.lower > p_max) return RiskAnswer::No;
  return RiskAnswer::NotEnoughRuns;
}

std::int64_t runs_for_yes_without_breach(double p_max, double z) {
  // upper(0, n) = z^2 / (n + z^2) < p_max  <=>  n > z^2 (1 - p_max) / p_max.
  if (!(p_max > 0)) return -1;
  const double bound = z * z * (1.0 - p_max) / p_max;
  auto n = static_cast<std::int64_t>(std::floor(bound)) + 1;
  while (n > 1 && wilson_interval(0, n - 1, z).upper < p_max) --n;  // rounding at the boundary
  while (!(wilson_interval(0, n, z).upper < p_max)) ++n;
  return n;
}

DepthPercentiles percentiles(std::span<const double> values) {
  if (values.empty()) return {};
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  const auto at = [&](double p) {
    const double rank = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(rank));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    const double frac = rank - static_cast<double>(lo);
    if (frac == 0 || v[lo] == v[hi]) return v[lo];
    return v[lo] + frac * (v[hi] - v[lo]);
  };
  return {v.front(), at(0.05), at(0.5), at(0.95), v.back()};
}

EnvelopeStatistics envelope_statistics(const Envelope& envelope, std::span<const MonteCarloRun> runs,
                                       std::optional<double> max_breach_probability) {
  EnvelopeStatistics s;
  s.runs = static_cast<std::int64_t>(runs.size());
  std::vector<double> deepest, shallowest;
  deepest.reserve(runs.size());
  shallowest.reserve(runs.size());
  for (const MonteCarloRun& r : runs) {
    const DepthExtremes e{r.metrics.shallowest_depth, r.metrics.deepest_depth};
    if (breach(envelope, e)) ++s.breached;
    deepest.push_back(e.deepest);
    shallowest.push_back(e.shallowest);
  }
  s.breach_probability = wilson_interval(s.breached, s.runs);
  s.deepest = percentiles(deepest);
  s.shallowest = percentiles(shallowest);
  if (max_breach_probability) s.below_max = below(s.breach_probability, *max_breach_probability);
  return s;
}

}  // namespace heave
