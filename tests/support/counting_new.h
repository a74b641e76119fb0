// Counts heap allocations made through every form of operator new in a test binary, so tests can
// assert that real-time code allocates nothing. Link the `rad_test_counting_new` object library
// into a test binary to replace the global operators (plain, array, nothrow and aligned, with the
// matching deletes, so that sanitizers see every pair allocated and freed by the same family).
#pragma once

namespace rad::testing {

// Every allocation in the process since start.
long AllocationCount();

// Allocations made on threads while they had counting switched on (see CountOnThisThread).
long CountedAllocations();

// Switches counting on or off for the calling thread only, so another thread may allocate freely.
void CountOnThisThread(bool on);

}  // namespace rad::testing
