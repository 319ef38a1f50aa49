#pragma once
// The heave model of the seed paper (Eq. 4, with its |z| typo read as |z'|):
//
//     a*z'' + b*z'*|z'| + N = u,     depth z positive down, u the vertical thrust (down positive)
//
// a = m - Z_wdot (mass plus added mass), b = -Z_w|w| (quadratic drag), N = B - W (net buoyancy,
// positive when the vehicle floats).
#include "heave/result.hpp"

namespace heave {

// The physical parameters of Eq. (1) of the seed, with the hydrodynamic derivatives given as the
// positive magnitudes engineers quote: added_mass = -Z_wdot, drag = -Z_w|w|.
struct PhysicalParameters {
  double mass = 0;        // m [kg]
  double added_mass = 0;  // -Z_wdot [kg], >= 0
  double drag = 0;        // -Z_w|w| [kg/m]
  double weight = 0;      // W [N]
  double buoyancy = 0;    // B [N]
};

struct HeaveModel {
  double inertia = 0;       // a [kg]
  double drag = 0;          // b [kg/m]
  double net_buoyancy = 0;  // N [N], positive floats, negative sinks

  static HeaveModel from_physical(const PhysicalParameters& p) {
    return {p.mass + p.added_mass, p.drag, p.buoyancy - p.weight};
  }

  // a/b [m]: the distance over which drag changes the speed appreciably.
  double length_scale() const { return inertia / drag; }

  ReturnCode validate() const;
};

ReturnCode validate(const PhysicalParameters& p);

// The designed thrust bounds u1 <= u <= u2 of the trajectory [N].
struct ThrustLimits {
  double min = 0;  // u1 [N]
  double max = 0;  // u2 [N]

  // Designed bounds that leave `margin` [N] of the actuator's range on each side to the tracking
  // controller (heave-model.md section 6: the sliding-mode guarantee needs that room).
  static ThrustLimits inside_actuator(double actuator_min, double actuator_max, double margin) {
    return {actuator_min + margin, actuator_max - margin};
  }
};

// Thrust limits that cannot be checked without the model (u1 < N < u2 and net forces not vanishing).
ReturnCode validate(const HeaveModel& model, const ThrustLimits& thrust);

}  // namespace heave
