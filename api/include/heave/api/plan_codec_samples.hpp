#pragma once
#include <vector>

#include "heave/api/json_writer.hpp"
#include "heave/state.hpp"

namespace heave::api {

template <class At>
void write_samples(JsonWriter& w, double t0, double t1, int count, const At& at) {
  const int n = t1 > t0 ? count : 1;
  std::vector<double> cols(static_cast<std::size_t>(n) * 5);
  double* time = cols.data();
  double* depth = time + n;
  double* velocity = depth + n;
  double* acceleration = velocity + n;
  double* thrust = acceleration + n;
  for (int i = 0; i < n; ++i) {
    // The last sample is exactly t1: the arrival.
    const double t = i + 1 == n ? t1 : t0 + (t1 - t0) * i / (n - 1);
    const Sample s = at(t);
    time[i] = t;
    depth[i] = s.depth;
    velocity[i] = s.velocity;
    acceleration[i] = s.acceleration;
    thrust[i] = s.thrust;
  }
  const auto col = [&](const double* p) { return std::span<const double>(p, static_cast<std::size_t>(n)); };
  w.begin_object();
  w.field("count", n);
  w.key("time_s").numbers(col(time));
  w.key("depth_m").numbers(col(depth));
  w.key("velocity_m_s").numbers(col(velocity));
  w.key("acceleration_m_s2").numbers(col(acceleration));
  w.key("thrust_n").numbers(col(thrust));
  w.end_object();
}

}  // namespace heave::api
