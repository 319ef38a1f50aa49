#pragma once
// The depth sensors' noise (heave/sensor.hpp DepthSensor, heave/random.hpp Random::normal) for W lanes
// at once (lanes.hpp): each lane its own splitmix64 stream, the lanes' Box-Muller pairs in one vector
// transform (heave/detail/box_muller.hpp). Every lane samples at the same ticks, so the pair's spare
// half is every lane's at once. Lane l's samples are DepthSensor's bit for bit, whatever W.
#include <array>
#include <cstdint>

#include "heave/detail/box_muller.hpp"
#include "heave/random.hpp"
#include "heave/sensor.hpp"
#include "lanes.hpp"

namespace heave {

template <int W>
class NoiseLanes {
 public:
  using V = Lanes<W>;
  using I = typename LaneVector<W>::bits;
  using U = typename LaneVector<W>::words;

  NoiseLanes(const DepthSensor::Config& shared, const std::array<std::uint64_t, W>& seeds)
      : noise_(shared.noise), bias_(shared.bias) {
    for (int l = 0; l < W; ++l) state_[l] = seeds[l];
  }

  // DepthSensor::sample of every lane.
  [[gnu::always_inline]] V sample(const V& true_depth) {
    return true_depth + bias_ + (noise_ > 0 ? noise_ * normal() : V{});
  }

 private:
  // Random::next and Random::uniform lane-wise.
  [[gnu::always_inline]] V uniform() {
    U x = state_ + 0x9E3779B97F4A7C15ull;  // splitmix64(state)
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x = x ^ (x >> 31);
    state_ += 0x9E3779B97F4A7C15ull;
    const U top = x >> 11;
    V u;
    for (int l = 0; l < W; ++l) u[l] = static_cast<double>(top[l]) * 0x1.0p-53;
    return u;
  }
  [[gnu::always_inline]] V normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const V u1 = 1.0 - uniform();
    const V u2 = uniform();
    V first;
    detail::box_muller<V, I>(u1, u2, first, spare_);
    has_spare_ = true;
    return first;
  }

  double noise_, bias_;
  U state_{};
  V spare_{};
  bool has_spare_ = false;
};

}  // namespace heave
