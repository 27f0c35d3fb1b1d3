#pragma once
// Counts every heap allocation of the test process (docs/style.md §2: no allocation per frame).
// Eigen allocates with std::malloc, not operator new, so the count sits on malloc itself:
// heap_allocations.cpp interposes glibc's allocation entry points for the whole process
// (shared libraries included) and forwards to glibc's own. Linked only into the tests/*/realtime
// executables, never under AddressSanitizer (which owns malloc).

namespace test {

/// Allocations (malloc, calloc, realloc, memalign, aligned_alloc, posix_memalign) so far.
long HeapAllocations();

}  // namespace test
