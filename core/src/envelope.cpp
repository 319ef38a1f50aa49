#include "heave/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "heave/schedule.hpp"

namespace heave {

double Envelope::deepest() const { return std::min(max_depth, seabed_depth - min_altitude); }

bool Envelope::seabed_binds() const { return seabed_depth - min_altitude < max_depth; }

ReturnCode Envelope::validate() const {
  for (const double d : {min_depth, max_depth, seabed_depth, min_altitude}) {
    if (std::isnan(d)) return ReturnCode::NonFiniteInput;
  }
  const auto in_range = [](double d) { return std::isinf(d) || std::abs(d) <= kValidRange.depth; };
  if (!in_range(min_depth) || !in_range(max_depth) || !in_range(seabed_depth)) return ReturnCode::EnvelopeInvalid;
  if (!(min_altitude >= 0 && min_altitude <= 2 * kValidRange.depth)) return ReturnCode::EnvelopeInvalid;
  if (!(min_depth < deepest())) return ReturnCode::EnvelopeInvalid;
  return ReturnCode::Ok;
}

DepthExtremes depth_extremes(const Plan& plan) {
  DepthExtremes e{plan.start().depth, plan.start().depth};
  for (const Phase& p : plan.phases()) {
    e.shallowest = std::min({e.shallowest, p.start.depth, p.end.depth});
    e.deepest = std::max({e.deepest, p.start.depth, p.end.depth});
  }
  if (plan.phases().empty()) return e;
  // The hover at the end is at the target.
  e.shallowest = std::min(e.shallowest, plan.target_depth());
  e.deepest = std::max(e.deepest, plan.target_depth());
  return e;
}

DepthExtremes depth_extremes(const Schedule& schedule) {
  const auto legs = schedule.legs();
  if (legs.empty()) return {};
  DepthExtremes e = depth_extremes(legs.front().plan);
  for (const ScheduledLeg& leg : legs.subspan(1)) {
    const DepthExtremes x = depth_extremes(leg.plan);
    e.shallowest = std::min(e.shallowest, x.shallowest);
    e.deepest = std::max(e.deepest, x.deepest);
  }
  return e;
}

std::optional<EnvelopeBreach> breach(const Envelope& envelope, const DepthExtremes& extremes) {
  if (extremes.deepest > envelope.deepest()) return EnvelopeBreach{true, extremes.deepest, envelope.deepest()};
  if (extremes.shallowest < envelope.min_depth) return EnvelopeBreach{false, extremes.shallowest, envelope.min_depth};
  return std::nullopt;
}

std::optional<LegBreach> first_breach(const Envelope& envelope, const Schedule& schedule) {
  const auto legs = schedule.legs();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (const auto b = breach(envelope, depth_extremes(legs[i].plan))) return LegBreach{i, *b};
  }
  return std::nullopt;
}

}  // namespace heave
