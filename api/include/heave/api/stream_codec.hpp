#pragma once
// Set-point streams (`heave stream`, POST /api/v1/stream): the set-points of a plan or a schedule at a
// fixed rate, one JSON object per set-point:
//     {"time_s": t, "depth_m": z, "velocity_m_s": v, "acceleration_m_s2": a, "thrust_n": u}
// at t_i = i / rate_hz for i = 0, 1, ... while t_i < duration, then one at the duration itself (the
// arrival at rest; a zero-duration plan has that one only).
//
// The request is a plan document (target_depth_m) or a schedule document (legs), without `samples`,
// plus `rate_hz` (default kDefaultSetpointRateHz) and `no_wait` (default false: the transport paces the
// set-points in real time; true: as fast as it can write). Bounds (limits.hpp): rate_hz in
// (0, kMaxSetpointRateHz], at most kMaxStreamSetpoints set-points; over HTTP also a duration of at most
// kMaxStreamDurationS (a stream holds a worker thread for its duration).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "heave/api/problem.hpp"
#include "heave/schedule.hpp"

namespace heave::api {

class SetpointStream {
 public:
  SetpointStream(std::variant<Plan, Schedule> trajectory, double rate_hz, bool no_wait);

  double rate_hz() const { return rate_hz_; }
  bool no_wait() const { return no_wait_; }
  double duration() const { return duration_; }  // [s]
  std::int64_t count() const { return count_; }  // set-points, the arrival included
  double time(std::int64_t i) const;             // t_i [s]
  Sample at(std::int64_t i) const;               // the set-point i

  // The set-point's JSON object, one line without the newline.
  static std::string line(const Sample& s);
  // {"kind": "plan"|"schedule", "duration_s", "rate_hz", "count"}: the stream's first event over HTTP.
  std::string header() const;

 private:
  std::variant<Plan, Schedule> trajectory_;
  double rate_hz_ = 0;
  bool no_wait_ = false;
  double duration_ = 0;
  std::int64_t count_ = 0;
};

enum class StreamTransport { Cli, Http };

// Reads and plans a stream request. `rate_hz` (the CLI's --rate) replaces the document's rate_hz and
// `no_wait` (the CLI's --no-wait) its no_wait when given.
std::variant<SetpointStream, Problem> read_stream(std::string_view body, StreamTransport transport,
                                                  std::optional<double> rate_hz = std::nullopt,
                                                  std::optional<bool> no_wait = std::nullopt);

}  // namespace heave::api
