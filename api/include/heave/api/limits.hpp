#pragma once
// What one request may cost, in one place. Errors quote these numbers, tests/api checks that the
// OpenAPI document states the same ones, and the README lists them.
#include <cstddef>

namespace heave::api {

inline constexpr int kDefaultSamples = 200;     // samples of a trajectory when the request names none
inline constexpr int kMaxSamples = 20000;       // per trajectory in one response
inline constexpr int kMaxJsonDepth = 16;        // nesting of a request document
inline constexpr std::size_t kMaxBodyBytes = 1 << 20;  // request body [bytes] (HTTP 413 beyond)

}  // namespace heave::api
