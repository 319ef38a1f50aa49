#pragma once
// Brent's method (zeroin) for a bracketed root: the planner's arrive-by search.
#include <cmath>
#include <utility>

namespace heave::detail {

// The final bracket: f(best) and f(other) have opposite signs (or f(best) == 0), |f(best)| smallest.
struct Bracket {
  double best, f_best, other, f_other;
};

// Narrows [lo, hi], given f(lo) and f(hi) of opposite signs (or zero), until it is below `xtol` plus
// a few ulps or after max_iter evaluations, and returns the final bracket.
template <class F>
Bracket brent_root(F&& f, double lo, double hi, double flo, double fhi, double xtol, int max_iter = 100) {
  double a = lo, b = hi, fa = flo, fb = fhi;
  if (fa == 0) return {a, fa, b, fb};
  if (fb == 0) return {b, fb, a, fa};
  double c = a, fc = fa, d = b - a, e = d;
  for (int i = 0; i < max_iter; ++i) {
    if ((fb > 0) == (fc > 0)) {
      c = a; fc = fa; d = b - a; e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * 2.220446049250313e-16 * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return {b, fb, c, fc};
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {       // inverse quadratic interpolation
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  if ((fb > 0) == (fc > 0)) c = a, fc = fa;
  return {b, fb, c, fc};
}

}  // namespace heave::detail
