#pragma once
// The safe operating region of a mission in depth (MOOS-IvP's OpRegion, ArduSub's surface depth): a
// surface band, a depth rating and a clearance above the seabed (heave-model.md section 11).
//
//     min_depth <= z <= deepest(),   deepest() = min(max_depth, seabed_depth - min_altitude)
//
// A plan's depth is monotone over each phase (the velocity keeps its sign over an arc), so its
// extremes are attained at phase ends: depth_extremes() is exact. The time-optimal plan's extremes are
// also the least any plan within the thrust bounds can reach from its start: a Stop phase (moving away
// from the target, or an unavoidable overshoot) is the hardest braking the designed thrust allows, and
// every other phase runs between the start and the target. A plan that leaves the envelope therefore
// has no alternative inside the same limits, and is refused.
#include <cstddef>
#include <optional>
#include <span>

#include "heave/limits.hpp"
#include "heave/plan.hpp"
#include "heave/result.hpp"

namespace heave {

class Schedule;

struct Envelope {
  double min_depth = -kInfinity;    // [m] shallowest allowed depth (the surface band); -inf: none
  double max_depth = kInfinity;     // [m] deepest allowed depth (the depth rating); +inf: none
  double seabed_depth = kInfinity;  // [m] depth of the seabed; +inf: none
  double min_altitude = 0;          // [m] clearance kept above the seabed, >= 0

  // The deepest allowed depth: the depth rating or the seabed less the altitude, whichever is shallower.
  double deepest() const;
  // Which bound deepest() comes from: true when the seabed (with its altitude) is the tighter one.
  bool seabed_binds() const;
  bool contains(double depth) const { return depth >= min_depth && depth <= deepest(); }
  // EnvelopeInvalid when a bound is NaN, beyond kValidRange.depth, min_altitude is negative, or the
  // allowed band [min_depth, deepest()] is empty.
  ReturnCode validate() const;
};

struct DepthExtremes {
  double shallowest = 0;  // [m] the smallest depth reached
  double deepest = 0;     // [m] the largest depth reached
};

DepthExtremes depth_extremes(const Plan& plan);
DepthExtremes depth_extremes(const Schedule& schedule);  // over every leg (dwells hover at the targets)

// Where a trajectory with these extremes leaves the envelope first checked on the deep side: the depth
// it reaches beyond the limit and that limit.
struct EnvelopeBreach {
  bool deep = false;  // beyond deepest() (else shallower than min_depth)
  double depth = 0;   // [m] the extreme depth reached
  double limit = 0;   // [m] the bound it passes
};

std::optional<EnvelopeBreach> breach(const Envelope& envelope, const DepthExtremes& extremes);

// The first leg of a schedule whose move leaves the envelope (dwells hover at the leg's target).
struct LegBreach {
  std::size_t leg = 0;
  EnvelopeBreach breach;
};
std::optional<LegBreach> first_breach(const Envelope& envelope, const Schedule& schedule);

}  // namespace heave
