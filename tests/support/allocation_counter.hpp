#pragma once
// Counts the allocations of the calling thread through the global operator new while counting is on
// (allocation_counter.cpp replaces operator new; link it only into a test executable of its own).
namespace heave::test {

void count_allocations(bool on);
long allocations();  // since the last count_allocations(true)

}  // namespace heave::test
