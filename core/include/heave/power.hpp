#pragma once
// Electrical power as a function of thrust, and the energy of plans and schedules in watt-hours
// (heave-model.md section 12). As in LSTS DUNE's power model: a constant hotel load (electronics,
// sensors) plus the thrusters' electrical power, either from a table or from momentum theory:
//
//     P(u) = hotel + P_thr(u)
//     table:            P_thr piecewise linear in u through the points (u_i, P_i), u_i strictly increasing;
//                       it must cover every thrust it is asked for (the designed range, or the actuator's)
//     momentum theory:  P_thr(u) = |u|^1.5 / (efficiency * sqrt(2 rho A))   (ideal actuator disk of area A,
//                       water density rho, an overall efficiency in (0, 1])
//
// A phase of a plan has constant thrust, so its energy is exact: (hotel + P_thr(u)) * duration / 3600 Wh.
#include <span>
#include <vector>

#include "heave/model.hpp"
#include "heave/result.hpp"

namespace heave {

class Plan;
class Schedule;
struct ScheduledLeg;

struct PowerPoint {
  double thrust = 0;  // u [N]
  double power = 0;   // electrical power of the thrusters at u [W], >= 0
};

struct PowerModel {
  enum class Thrusters : unsigned char { Table, MomentumTheory };

  double hotel = 40;  // [W], the DUNE default
  Thrusters kind = Thrusters::MomentumTheory;
  std::vector<PowerPoint> table;  // Table: strictly increasing thrust
  double disk_area = 0;           // MomentumTheory: A [m^2]
  double efficiency = 1;          // MomentumTheory: (0, 1]
  double water_density = 1025;    // MomentumTheory: rho [kg/m^3]

  double thruster_power(double thrust) const;                                   // [W]
  double power(double thrust) const { return hotel + thruster_power(thrust); }  // [W]
  // Whether thrusts in [lo, hi] are covered (a table spans them; momentum theory covers any).
  bool covers(double lo, double hi) const;
  // NonFiniteInput, PowerModelInvalid (a negative power or hotel load, a table with fewer than two
  // points or thrusts not strictly increasing, a disk area or density not > 0, an efficiency outside
  // (0, 1]), or PowerTableTooNarrow when the table does not cover `range`.
  ReturnCode validate(const ThrustLimits& range) const;
};

inline constexpr double kJoulesPerWattHour = 3600.0;

double energy_wh(const PowerModel& power, double thrust, double duration);  // [Wh]
double energy_wh(const PowerModel& power, const Plan& plan);                // [Wh] over every phase
double energy_wh(const PowerModel& power, const ScheduledLeg& leg);         // move and dwell (u = N)
double energy_wh(const PowerModel& power, const Schedule& schedule);        // [Wh]

}  // namespace heave
