#pragma once
// Seeded random families of vehicles, thrust bounds and requests over the ranges README states the
// planner is valid for. Each family is reproducible from its seed.
#include <algorithm>
#include <cmath>
#include <random>

#include "heave/model.hpp"
#include "heave/planner.hpp"

namespace heave::test {

struct Case {
  HeaveModel model;
  Constraints constraints;
  State start;
  double target = 0;
};

class Family {
 public:
  explicit Family(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool coin(double p = 0.5) { return uniform(0, 1) < p; }
  std::mt19937_64& rng() { return rng_; }

  // From a 20 kg AUV to a 2 t work-class ROV, positively or negatively buoyant.
  HeaveModel vehicle() {
    const double mass = log_uniform(20, 2000);
    const double a = mass * uniform(1.2, 2.2);                      // added mass 20..120 %
    const double b = mass * log_uniform(0.3, 4.0);                  // b/a from ~0.15 to ~3.3 1/m
    const double n = mass * 9.81 * uniform(-0.05, 0.05);            // +-5 % of weight
    return {a, b, n};
  }

  ThrustLimits thrust(const HeaveModel& m) {
    const double scale = std::max(5.0, std::abs(m.net_buoyancy)) * log_uniform(1.5, 40.0);
    return {m.net_buoyancy - scale * uniform(0.05, 1.0), m.net_buoyancy + scale * uniform(0.05, 1.0)};
  }

  double distance() { return (coin() ? 1 : -1) * log_uniform(1e-6, 11000); }

  Case rest_to_rest() {
    Case c;
    c.model = vehicle();
    c.constraints.thrust = thrust(c.model);
    c.start = {uniform(0, 200), 0};
    c.target = std::clamp(c.start.depth + distance(), -kValidRange.depth, kValidRange.depth);
    return c;
  }

  // Any start state: moving towards or away from the target, slower or faster than terminal speed,
  // with or without a speed limit.
  Case any() {
    Case c = rest_to_rest();
    const double v_down = std::sqrt((c.constraints.thrust.max - c.model.net_buoyancy) / c.model.drag);
    const double v_up = std::sqrt((c.model.net_buoyancy - c.constraints.thrust.min) / c.model.drag);
    const double scale = coin() ? v_down : v_up;
    c.start.velocity = std::clamp((coin() ? 1 : -1) * scale * log_uniform(1e-3, 3.0), -kValidRange.velocity,
                                  kValidRange.velocity);
    if (coin(0.4)) c.constraints.max_speed = std::min(kValidRange.velocity, std::min(v_down, v_up) * uniform(0.05, 1.2));
    return c;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace heave::test
