#pragma once
// Internal to the simulator's random numbers (heave/random.hpp), not an API: the Box-Muller transform
// of two uniform draws into two standard normal ones, for one value (a one-element vector) or W lanes
// at once, with its logarithm, square root, sine and cosine written out as element-wise IEEE operations
// (no library call, no fused multiply-add: core compiles with -ffp-contract=off), so that a draw is
// the same double on every build, every vector width and every C library, and a batch of lanes draws
// its noise in a few vector operations instead of a log and a sincos per lane.
//
//   r = sqrt(-2 log(u1)),  theta = 2 pi u2,  first = r cos(theta),  second = r sin(theta)
//
// log: fdlibm's e_log.c (x = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2), s = f / (2 + f), its minimax
//      polynomial Lg1..Lg7 in s^2, both of its final forms selected by its own test on the high word).
// sin, cos: the angle reduced exactly in turns, t = round(4 u2) (nearest, ties to even), x = 2 pi (u2 -
//      t / 4) with |x| <= pi / 4 (u2 - t / 4 is exact), then FreeBSD's k_sin.c and k_cos.c polynomials
//      on x and the quadrant t mod 4 (sin theta, cos theta) = (s, c), (c, -s), (-s, -c), (-c, s).
// Each is within about one ulp of the exact function (tests/core/random_test.cpp measures it against
// the C library); sqrt is IEEE's, correctly rounded.
#include <cmath>
#include <cstdint>

namespace heave::detail {

// V: a GCC vector of doubles, I: the vector of 64-bit integers of its width.
template <class V, class I>
[[gnu::always_inline]] inline V log_unit(V x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01, Lg3 = 2.857142874366239149e-01,
                   Lg4 = 2.222219843214978396e-01, Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                   Lg7 = 1.479819860511658591e-01;
  // x positive and normal (a uniform draw in (0, 1]).
  const I bits = (I)x;
  I hx = bits >> 32;  // the high word
  I k = (hx >> 20) - 1023;
  hx &= 0x000fffff;
  const I i = (hx + 0x95f64) & 0x100000;  // 1 + f >= sqrt(2): halve it
  const V m = (V)(((hx | (i ^ 0x3ff00000)) << 32) | (bits & 0xffffffffLL));
  k += i >> 20;
  const V f = m - 1.0;
  const V s = f / (2.0 + f);
  V dk;
  for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l) dk[l] = static_cast<double>(k[l]);
  const V z = s * s;
  const V w = z * z;
  const V t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
  const V t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
  const V R = t2 + t1;
  const I far = ((hx - 0x6147a) | (0x6b851 - hx)) > 0;
  const V hfsq = 0.5 * f * f;
  const V near_form = dk * ln2_hi - ((hfsq - (s * (hfsq + R) + dk * ln2_lo)) - f);
  const V far_form = dk * ln2_hi - ((s * (f - R) - dk * ln2_lo) - f);
  return far ? near_form : far_form;
}

// sin(2 pi u) and cos(2 pi u) for u in [0, 1).
template <class V, class I>
[[gnu::always_inline]] inline void sincos_turns(V u, V& sine, V& cosine) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  constexpr double kTwoPi = 6.28318530717958647692;
  constexpr double kRound = 0x1.8p52;  // adding and subtracting it rounds to an integer (to nearest)
  const V t = (4.0 * u + kRound) - kRound;
  const V x = (u - 0.25 * t) * kTwoPi;
  const V z = x * x;
  const V w = z * z;
  const V rs = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const V s = x + z * x * (S1 + z * rs);
  const V rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const V hz = 0.5 * z;
  const V one_minus = 1.0 - hz;
  const V c = one_minus + (((1.0 - one_minus) - hz) + z * rc);
  I q;
  for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l) q[l] = static_cast<std::int64_t>(t[l]) & 3;
  const I odd = (q & 1) != 0, upper = (q & 2) != 0, cos_negative = ((q + 1) & 2) != 0;
  const V ms = -s, mc = -c;
  sine = odd ? (upper ? mc : c) : (upper ? ms : s);
  cosine = odd ? (cos_negative ? ms : s) : (cos_negative ? mc : c);
}

// The Box-Muller pair of u1 in (0, 1] and u2 in [0, 1).
template <class V, class I>
[[gnu::always_inline]] inline void box_muller(V u1, V u2, V& first, V& second) {
  V r = -2.0 * log_unit<V, I>(u1);
  for (int l = 0; l < static_cast<int>(sizeof(V) / sizeof(double)); ++l) r[l] = std::sqrt(r[l]);
  V s, c;
  sincos_turns<V, I>(u2, s, c);
  first = r * c;
  second = r * s;
}

typedef double Double1 __attribute__((vector_size(8)));
typedef std::int64_t Int1 __attribute__((vector_size(8)));

}  // namespace heave::detail
