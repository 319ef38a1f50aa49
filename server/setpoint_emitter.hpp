#pragma once
// Paces a set-point stream (api/stream_codec.hpp) for `heave stream` and POST /api/v1/stream: set-point i
// goes out at start + t_i on the steady clock (or at once with no_wait), and the emitter stops when
// `emit` answers false (the reader is gone) or `stopping` is raised (the server shuts down; checked at
// least every kStopPollMs while waiting).
#include <atomic>
#include <cstdint>
#include <functional>

#include "heave/api/stream_codec.hpp"

namespace heave::server {

inline constexpr int kStopPollMs = 50;

// Returns the number of set-points emitted (stream.count() when it ran to the end).
std::int64_t emit_setpoints(const api::SetpointStream& stream, const std::function<bool(const Sample&)>& emit,
                            const std::atomic<bool>* stopping = nullptr);

}  // namespace heave::server
