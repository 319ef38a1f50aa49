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

// The per-lane constants of a hold of plant steps of length h: the drag over the inertia c = b/a and its
// products with h/2 and h, computed once per hold.
template <class T>
struct Rk4Constants {
  T inv_a, n, c, c_half_h, c_h;
  double h;
  Rk4Constants(double step, const T& inverse_inertia, const T& drag, const T& net_buoyancy)
      : inv_a(inverse_inertia), n(net_buoyancy), c(drag * inverse_inertia), c_half_h(0.5 * step * c), c_h(step * c),
        h(step) {}
};

// One classical RK4 step of length h of z'' = (F(t) - N)/a - c z'|z'| with the force F = T + d known at
// the stage times: f0 at the start, fm at the midpoint, f1 at the end. The stage velocities are written
// v_{i+1} = (v + h_i g_i) - (h_i c) v_i|v_i| with g_i = (f_i - N)/a, so that the chain from one stage to
// the next is three operations (|v| v, times h_i c, a subtraction); the slopes k_i = g_i - c v_i|v_i|
// for the final combination are off that chain.
template <class T>
[[gnu::always_inline]] inline void rk4_step(T& z, T& v, const Rk4Constants<T>& k, const T& f0, const T& fm,
                                            const T& f1) {
  const double h = k.h, hh = 0.5 * h;
  const T g0 = (f0 - k.n) * k.inv_a, gm = (fm - k.n) * k.inv_a, g1 = (f1 - k.n) * k.inv_a;
  const T q1 = v * magnitude_of(v);
  const T v2 = (v + hh * g0) - k.c_half_h * q1;
  const T q2 = v2 * magnitude_of(v2);
  const T v3 = (v + hh * gm) - k.c_half_h * q2;
  const T q3 = v3 * magnitude_of(v3);
  const T v4 = (v + h * gm) - k.c_h * q3;
  const T q4 = v4 * magnitude_of(v4);
  const T k1 = g0 - k.c * q1, k2 = gm - k.c * q2, k3 = gm - k.c * q3, k4 = g1 - k.c * q4;
  const double h6 = h * (1.0 / 6.0);
  z += h6 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  v += h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace heave
