#pragma once

namespace heave {

// The vehicle's heave state.
struct State {
  double depth = 0;     // z [m], positive down
  double velocity = 0;  // z' [m/s], positive down
};

// The planned state at one instant, with the feedforward thrust u_d = a*z'' + b*z'|z'| + N.
struct Sample {
  double time = 0;          // [s] since the start of the plan
  double depth = 0;         // [m]
  double velocity = 0;      // [m/s]
  double acceleration = 0;  // [m/s^2] (right-hand limit where the thrust switches)
  double thrust = 0;        // [N]
};

// Energy figures of a feedforward thrust history.
struct Energy {
  double thrust_impulse = 0;  // integral of |u| dt [N s]
  double thrust_squared = 0;  // integral of u^2 dt [N^2 s], proportional to electric energy for
                              // thrusters whose power grows with the square of thrust

  Energy& operator+=(const Energy& o) {
    thrust_impulse += o.thrust_impulse;
    thrust_squared += o.thrust_squared;
    return *this;
  }
};

}  // namespace heave
