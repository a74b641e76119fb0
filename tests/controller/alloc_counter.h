// Counts heap allocations made through operator new in this test binary (replaced in
// realtime_test.cc), so tests can assert that real-time code allocates nothing.
#pragma once

namespace rad::testing {
long AllocationCount();
}  // namespace rad::testing
