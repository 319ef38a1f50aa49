#pragma once
// expm1, log1p, asinh and atanh through exp and log where those are as accurate. glibc's exp and log
// have short latency (about 15 ns each on the build machine, in a dependent chain); its expm1,
// log1p, asinh and atanh take 20 to 35 ns. Each form below is used only where it loses no digit
// (heave-model.md section 4.1 gives the error bounds):
//   expm1(x) = exp(x) - 1        for x >= 1: exp(x) >= e, the subtraction adds at most 1.6 ulp;
//   log1p(u) = log(1 + u)        for u >= 1: the rounding of 1 + u moves the log by at most
//                                2^-53, relative to a log of at least ln 2;
//   asinh(y) = log(y + sqrt(1 + y^2))  for 1 <= y < 1e150: no cancellation, no overflow;
//   atanh(a) = log((1 + a)/(1 - a))/2  for a >= 1/2: 1 - a is exact (Sterbenz).
// Below these thresholds the library functions themselves are called.
#include <cmath>

namespace heave::detail {

inline double expm1_fast(double x) { return x >= 1.0 ? std::exp(x) - 1.0 : std::expm1(x); }
inline double log1p_fast(double u) { return u >= 1.0 ? std::log(1.0 + u) : std::log1p(u); }
inline double asinh_fast(double y) {
  return y >= 1.0 && y < 1e150 ? std::log(y + std::sqrt(1.0 + y * y)) : std::asinh(y);
}
inline double atanh_fast(double a) { return a >= 0.5 ? 0.5 * std::log((1.0 + a) / (1.0 - a)) : std::atanh(a); }

}  // namespace heave::detail
