#pragma once
// Lanes: W runs of a Monte-Carlo advanced in lock-step by one loop (closed_loop.hpp), each lane its own
// run with exactly the operations a single run does, so a run's numbers do not depend on W.
//
// Lanes<W> is a GCC vector of W doubles: its arithmetic is element-wise IEEE arithmetic, the same
// operations as on a double (no fused multiply-add: the project compiles in ISO mode, where GCC does
// not contract, and core adds -ffp-contract=off), and lane l is x[l]. W = 1 is simulate(). The compiler
// maps a vector to the widest registers the target has (one AVX-512 register for W = 8, two AVX2 or
// four SSE2 ones), which is where a Monte-Carlo's speed comes from.
#include <cstdint>

namespace heave {

template <int W>
struct LaneVector;
#define HEAVE_LANE_VECTOR(W)                                                     \
  template <>                                                                    \
  struct LaneVector<W> {                                                         \
    typedef double type __attribute__((vector_size(8 * (W))));                   \
    typedef std::int64_t bits __attribute__((vector_size(8 * (W))));             \
    typedef std::uint64_t words __attribute__((vector_size(8 * (W))));           \
  };
HEAVE_LANE_VECTOR(1)
HEAVE_LANE_VECTOR(2)
HEAVE_LANE_VECTOR(4)
HEAVE_LANE_VECTOR(8)
HEAVE_LANE_VECTOR(16)
#undef HEAVE_LANE_VECTOR

template <int W>
using Lanes = typename LaneVector<W>::type;

// |x| lane by lane: the sign bit cleared, as std::abs does.
template <int W>
[[gnu::always_inline]] inline Lanes<W> magnitude(const Lanes<W>& x) {
  using Bits = typename LaneVector<W>::bits;
  return (Lanes<W>)((Bits)x & (Bits{} + 0x7fffffffffffffffLL));
}

// std::max(a, b) lane by lane: (a < b) ? b : a, NaN included.
template <int W>
[[gnu::always_inline]] inline Lanes<W> larger(const Lanes<W>& a, const Lanes<W>& b) {
  return a < b ? b : a;
}

// std::min(a, b) lane by lane: (b < a) ? b : a, NaN included.
template <int W>
[[gnu::always_inline]] inline Lanes<W> smaller(const Lanes<W>& a, const Lanes<W>& b) {
  return b < a ? b : a;
}

// The same value in every lane.
template <int W>
[[gnu::always_inline]] inline Lanes<W> broadcast(double x) {
  return Lanes<W>{} + x;
}

}  // namespace heave
