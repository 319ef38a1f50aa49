#include "setpoint_emitter.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace heave::server {

std::int64_t emit_setpoints(const api::SetpointStream& stream, const std::function<bool(const Sample&)>& emit,
                            const std::atomic<bool>* stopping) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto stopped = [&] { return stopping != nullptr && stopping->load(std::memory_order_relaxed); };
  for (std::int64_t i = 0; i < stream.count(); ++i) {
    const Sample s = stream.at(i);
    if (!stream.no_wait()) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.time));
      for (auto now = Clock::now(); now < due; now = Clock::now()) {
        if (stopped()) return i;
        std::this_thread::sleep_for(std::min<Clock::duration>(due - now, std::chrono::milliseconds(kStopPollMs)));
      }
    }
    if (stopped() || !emit(s)) return i;
  }
  return stream.count();
}

}  // namespace heave::server
