#pragma once
// The plant's integration step (heave/simulation.hpp: classical RK4 with the force known at the stage
// times), for one run (double) or W lanes at once (Lanes<W>, lanes.hpp): the same operations.
#include <cmath>

#include "lanes.hpp"

namespace heave {

inline double magnitude_of(double x) { return std::abs(x); }
template <class V>
[[gnu::always_inline]] inline V magnitude_of(const V& x) {
  return magnitude<static_cast<int>(sizeof(V) / sizeof(double))>(x);
}

// One classical RK4 step of length h of a z'' = F(t) - N - b z'|z'| with the force F = T + d known at
// the stage times: f0 at the start, fm at the midpoint, f1 at the end.
template <class T>
[[gnu::always_inline]] inline void rk4_step(T& z, T& v, double h, const T& f0, const T& fm, const T& f1,
                                            const T& inv_a, const T& b, const T& n) {
  const T k1 = (f0 - n - b * v * magnitude_of(v)) * inv_a;
  const T v2 = v + 0.5 * h * k1;
  const T k2 = (fm - n - b * v2 * magnitude_of(v2)) * inv_a;
  const T v3 = v + 0.5 * h * k2;
  const T k3 = (fm - n - b * v3 * magnitude_of(v3)) * inv_a;
  const T v4 = v + h * k3;
  const T k4 = (f1 - n - b * v4 * magnitude_of(v4)) * inv_a;
  const double h6 = h * (1.0 / 6.0);
  z += h6 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  v += h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace heave
