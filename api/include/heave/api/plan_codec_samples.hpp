#pragma once
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "heave/api/json_writer.hpp"
#include "heave/state.hpp"

namespace heave::api {

// Uniform samples over [t0, t1] inclusive (the last exactly t1: the arrival; one, t1, when t1 <= t0),
// as columns. `sample_batch(times, out)` fills out[i] with the state at times[i], a batch of at
// most 256 increasing times at once (Plan::sample walks a plan's phases once for a batch).
template <class SampleBatch>
void write_sample_batches(JsonWriter& w, double t0, double t1, int count, const SampleBatch& sample_batch) {
  const int n = t1 > t0 ? count : 1;
  const auto size = static_cast<std::size_t>(n);
  std::vector<double> cols(size * 5);
  double* time = cols.data();
  double* depth = time + n;
  double* velocity = depth + n;
  double* acceleration = velocity + n;
  double* thrust = acceleration + n;
  for (int i = 0; i < n; ++i) time[i] = i + 1 == n ? t1 : t0 + (t1 - t0) * i / (n - 1);
  std::array<Sample, 256> batch;  // (small enough to stay in the cache, large enough to amortise a call)
  for (std::size_t start = 0; start < size; start += batch.size()) {
    const std::size_t m = std::min(batch.size(), size - start);
    sample_batch(std::span<const double>(time + start, m), std::span<Sample>(batch.data(), m));
    for (std::size_t k = 0; k < m; ++k) {
      depth[start + k] = batch[k].depth;
      velocity[start + k] = batch[k].velocity;
      acceleration[start + k] = batch[k].acceleration;
      thrust[start + k] = batch[k].thrust;
    }
  }
  const auto col = [&](const double* p) { return std::span<const double>(p, size); };
  w.begin_object();
  w.field("count", n);
  w.key("time_s").numbers(col(time));
  w.key("depth_m").numbers(col(depth));
  w.key("velocity_m_s").numbers(col(velocity));
  w.key("acceleration_m_s2").numbers(col(acceleration));
  w.key("thrust_n").numbers(col(thrust));
  w.end_object();
}

template <class At>
void write_samples(JsonWriter& w, double t0, double t1, int count, const At& at) {
  write_sample_batches(w, t0, t1, count, [&](std::span<const double> times, std::span<Sample> out) {
    for (std::size_t i = 0; i < times.size(); ++i) out[i] = at(times[i]);
  });
}

}  // namespace heave::api
