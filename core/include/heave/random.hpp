#pragma once
// Seeded random numbers of the simulator. splitmix64 (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014) is written out here rather than taken from <random>:
// the standard distributions are implementation-defined, and a Monte-Carlo result must be the same
// number on every build and for every thread count.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "heave/detail/box_muller.hpp"

namespace heave {

// The splitmix64 finaliser: a bijection of 64-bit words with full avalanche.
inline constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The seed of stream `index` of a family seeded with `seed`: the index-th output of a splitmix64
// generator started at `seed`. A Monte-Carlo run's seed depends on (seed, run index) only, never on
// which thread ran it or in which order.
inline constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(seed + index * 0x9E3779B97F4A7C15ull);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    const std::uint64_t out = splitmix64(state_);
    state_ += 0x9E3779B97F4A7C15ull;
    return out;
  }

  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal by Box-Muller (detail/box_muller.hpp); the second value of each pair is kept for the
  // next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
    const double u2 = uniform();
    // r = sqrt(-2 log u1), theta = 2 pi u2: r cos(theta) now, r sin(theta) next, with the elementary
    // functions of detail/box_muller.hpp (the same doubles on every build and in a batch's lanes).
    detail::Double1 first, second;
    detail::box_muller<detail::Double1, detail::Int1>(detail::Double1{u1}, detail::Double1{u2}, first, second);
    spare_ = second[0];
    has_spare_ = true;
    return first[0];
  }

 private:
  std::uint64_t state_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace heave
