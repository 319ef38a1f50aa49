#pragma once
// Request documents the server tests send, and small helpers around them.
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace heave::server::test {

using nlohmann::json;

inline json plan_request(double target_m = 10.0, int samples = 200) {
  return json{{"vehicle", {{"preset", "remus-like"}}},
              {"thrust", {{"min_n", -30.0}, {"max_n", 30.0}}},
              {"start", {{"depth_m", 1.0}, {"velocity_m_s", 0.1}}},
              {"target_depth_m", target_m},
              {"samples", samples}};
}

inline json schedule_request(int legs = 3, int samples = 100) {
  json req{{"vehicle", {{"inertia_kg", 150.0}, {"drag_kg_per_m", 120.0}, {"net_buoyancy_n", 10.0}}},
           {"thrust", {{"min_n", -70.0}, {"max_n", 110.0}}},
           {"samples", samples}};
  for (int i = 0; i < legs; ++i) req["legs"].push_back({{"target_depth_m", 5.0 * (i % 4 + 1)}, {"dwell_s", 2.0}});
  return req;
}

// Polls `done` every millisecond for up to `timeout`: for effects that follow a response (the access
// log line and the metrics are written after the response has been sent).
inline bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace heave::server::test
