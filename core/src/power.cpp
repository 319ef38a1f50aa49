#include "heave/power.hpp"

#include <algorithm>
#include <cmath>

#include "heave/limits.hpp"
#include "heave/plan.hpp"
#include "heave/schedule.hpp"

namespace heave {

double PowerModel::thruster_power(double u) const {
  if (kind == Thrusters::MomentumTheory) {
    const double m = std::abs(u);
    return m * std::sqrt(m) / (efficiency * std::sqrt(2.0 * water_density * disk_area));
  }
  // The segment [i - 1, i] holding u; beyond the ends, the end segments extended (validate() refuses
  // a table that does not cover what is asked).
  const auto it = std::upper_bound(table.begin() + 1, table.end() - 1, u,
                                   [](double x, const PowerPoint& p) { return x < p.thrust; });
  const PowerPoint& a = *(it - 1);
  const PowerPoint& b = *it;
  const double f = (u - a.thrust) / (b.thrust - a.thrust);
  return a.power + f * (b.power - a.power);
}

bool PowerModel::covers(double lo, double hi) const {
  if (kind == Thrusters::MomentumTheory) return true;
  return !table.empty() && table.front().thrust <= lo && table.back().thrust >= hi;
}

ReturnCode PowerModel::validate(const ThrustLimits& range) const {
  if (!std::isfinite(hotel)) return ReturnCode::NonFiniteInput;
  if (!(hotel >= 0 && hotel <= kValidRange.power)) return ReturnCode::PowerModelInvalid;
  if (kind == Thrusters::MomentumTheory) {
    for (const double x : {disk_area, efficiency, water_density}) {
      if (!std::isfinite(x)) return ReturnCode::NonFiniteInput;
    }
    if (!(disk_area > 0 && disk_area <= kValidRange.disk_area && water_density > 0 &&
          water_density <= kValidRange.water_density && efficiency > 0 && efficiency <= 1)) {
      return ReturnCode::PowerModelInvalid;
    }
    return ReturnCode::Ok;
  }
  if (table.size() < 2) return ReturnCode::PowerModelInvalid;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!std::isfinite(table[i].thrust) || !std::isfinite(table[i].power)) return ReturnCode::NonFiniteInput;
    if (!(table[i].power >= 0 && table[i].power <= kValidRange.power)) return ReturnCode::PowerModelInvalid;
    if (i > 0 && !(table[i].thrust > table[i - 1].thrust)) return ReturnCode::PowerModelInvalid;
  }
  if (!covers(range.min, range.max)) return ReturnCode::PowerTableTooNarrow;
  return ReturnCode::Ok;
}

double energy_wh(const PowerModel& power, double thrust, double duration) {
  return power.power(thrust) * duration / kJoulesPerWattHour;
}

double energy_wh(const PowerModel& power, const Plan& plan) {
  double e = 0;
  for (const Phase& p : plan.phases()) e += energy_wh(power, p.thrust, p.end_time - p.start_time);
  return e;
}

double energy_wh(const PowerModel& power, const ScheduledLeg& leg) {
  return energy_wh(power, leg.plan) + energy_wh(power, leg.plan.model().net_buoyancy, leg.dwell);
}

double energy_wh(const PowerModel& power, const Schedule& schedule) {
  double e = 0;
  for (const ScheduledLeg& leg : schedule.legs()) e += energy_wh(power, leg);
  return e;
}

}  // namespace heave
