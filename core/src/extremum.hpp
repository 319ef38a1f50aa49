#pragma once
// The extremum search behind the baselines' peaks and feedforward ranges and their fastest designs.
#include <algorithm>
#include <cmath>

namespace heave {

inline constexpr double kInvPhi = 0.6180339887498949;  // (sqrt(5) - 1) / 2

struct Extremum {
  double place = 0;
  double value = 0;
};

// Golden-section search for a minimum of f in [a, b] until done(a, b) or max_iterations; returns the
// better of the last two interior points (the first on a tie), with its value.
template <class F, class Done>
Extremum golden_minimum(F&& f, double a, double b, Done&& done, int max_iterations) {
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < max_iterations && !done(a, b); ++it) {
    if (fc < fd) {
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
  return fd < fc ? Extremum{d, fd} : Extremum{c, fc};
}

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
  const double a = lo + (hi - lo) * std::max(0, best_i - 1) / samples;
  const double b = lo + (hi - lo) * std::min(samples, best_i + 1) / samples;
  const Extremum m = golden_minimum([&](double x) { return -f(x); }, a, b,
                                    [](double l, double r) { return !(r - l > 1e-15 * (1.0 + std::abs(l) + std::abs(r))); }, 200);
  return std::max(best, -m.value);
}

template <class F>
double minimum(F&& f, double lo, double hi) {
  return -maximum([&](double x) { return -f(x); }, lo, hi);
}

}  // namespace heave
