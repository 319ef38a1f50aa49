#pragma once
// Lanes: W runs of a Monte-Carlo advanced in lock-step by one loop (closed_loop.hpp), each lane its own
// run with exactly the operations a single run does, so a run's numbers do not depend on W. The loops
// over the lanes are plain loops over these arrays, which the compiler turns into SIMD instructions.
#include <array>

namespace heave {

template <int W>
using Lanes = std::array<double, W>;

// Every lane-wise loop: `for (int l = 0; l < W; ++l)`, unrolled and vectorised.
#define HEAVE_LANES(W) _Pragma("GCC unroll 16") for (int l = 0; l < (W); ++l)

}  // namespace heave
