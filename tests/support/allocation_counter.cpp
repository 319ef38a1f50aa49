// In a translation unit of its own: inlined into a caller, GCC 12 takes malloc/free behind the
// replaced operators for a new/delete mismatch (-Wmismatched-new-delete).
#include "allocation_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

namespace heave::test {
void count_allocations(bool on) {
  if (on) g_allocations = 0;
  g_counting = on;
}
long allocations() { return g_allocations; }
}  // namespace heave::test

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
