#pragma once
// The shapes of the two baselines (derivations in heave/reference.hpp), shared by their evaluation
// (reference.cpp) and their design (baselines.cpp).

namespace heave::shapes {

// Quintic p(s) = 10 s^3 - 15 s^4 + 6 s^5 and its derivatives.
inline double q0(double s) { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }
inline double q1(double s) { return 30.0 * s * s * (1.0 - s) * (1.0 - s); }
inline double q2(double s) { return 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s); }

// The filtered step's range in x = w t beyond which every term is below 1e-15 of its scale.
constexpr double kFilterSpan = 40.0;

}  // namespace heave::shapes
