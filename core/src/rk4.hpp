#pragma once
// The plant's integration step (heave/simulation.hpp: classical RK4 with the force known at the stage
// times).
#include <cmath>

namespace heave {

// One classical RK4 step of length h of a z'' = F(t) - N - b z'|z'| with the force F = T + d known at
// the stage times: f0 at the start, fm at the midpoint, f1 at the end.
inline void rk4_step(double& z, double& v, double h, double f0, double fm, double f1, double inv_a, double b,
                     double n) {
  const double k1 = (f0 - n - b * v * std::abs(v)) * inv_a;
  const double v2 = v + 0.5 * h * k1;
  const double k2 = (fm - n - b * v2 * std::abs(v2)) * inv_a;
  const double v3 = v + 0.5 * h * k2;
  const double k3 = (fm - n - b * v3 * std::abs(v3)) * inv_a;
  const double v4 = v + h * k3;
  const double k4 = (f1 - n - b * v4 * std::abs(v4)) * inv_a;
  const double h6 = h * (1.0 / 6.0);
  z += h6 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  v += h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace heave
