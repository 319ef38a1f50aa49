#pragma once
// The extremum search behind the baselines' peaks and feedforward ranges and their fastest designs.
#include <algorithm>
#include <cmath>

namespace heave {

// The maximum of f on [lo, hi]: the best of `samples` + 1 equally spaced points, then golden-section
// refinement on the two intervals around it. Exact to rounding for a function with fewer critical
// points than samples, and never below the best sample.
template <class F>
double maximum(F&& f, double lo, double hi, int samples = 2048) {
  int best_i = 0;
  double best = f(lo);
  for (int i = 1; i <= samples; ++i) {
    const double v = f(lo + (hi - lo) * i / samples);
    if (v > best) {
      best = v;
      best_i = i;
    }
  }
  double a = lo + (hi - lo) * std::max(0, best_i - 1) / samples;
  double b = lo + (hi - lo) * std::min(samples, best_i + 1) / samples;
  constexpr double kInvPhi = 0.6180339887498949;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && b - a > 1e-15 * (1.0 + std::abs(a) + std::abs(b)); ++it) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = f(d);
    }
  }
  return std::max({best, fc, fd});
}

template <class F>
double minimum(F&& f, double lo, double hi) {
  return -maximum([&](double x) { return -f(x); }, lo, hi);
}

}  // namespace heave
