#pragma once
// The numeric ranges the planner is valid for: inputs outside them are rejected with a ReturnCode,
// never clamped. The tests sweep these ranges (tests/core/planner_random_test.cpp) and the README
// quotes them; change them here only together with both.
#include <limits>

namespace heave {

struct ValidRange {
  double inertia_min = 1.0;          // a [kg]
  double inertia_max = 1.0e5;        // a [kg]
  double drag_min = 1.0e-2;          // b [kg/m]
  double drag_max = 1.0e5;           // b [kg/m]
  double force = 1.0e6;              // |N|, |u1|, |u2| [N]
  double mass = 1.0e5;               // mass, added mass [kg]; weight and buoyancy use `force`
  double depth = 2.0e4;              // |z| [m]; depth is positive down, zero is any reference level
  double velocity = 50.0;            // |v0| and the speed limit [m/s]
  double duration = 1.0e7;           // arrive-by, dwell, any plan or schedule [s] (about 116 days)
  double min_net_force_ratio = 1e-6; // min(u2 - N, N - u1) / max(|u1|, |u2|, |N|)
  int max_legs = 1000;               // legs in one schedule
  double power = 1.0e7;              // hotel load and thruster power [W]
  double energy = 1.0e9;             // battery capacity [Wh]
  double disk_area = 1.0e4;          // thruster disk area of a momentum-theory power model [m^2]
  double water_density = 2.0e4;      // water density of a momentum-theory power model [kg/m^3]
};

inline constexpr ValidRange kValidRange{};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace heave
