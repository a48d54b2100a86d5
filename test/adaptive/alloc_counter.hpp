// Counts heap allocations (malloc/calloc/realloc, which operator new and
// Eigen use) made by the calling thread while counting is on. The definitions
// in alloc_counter.cpp interpose glibc's malloc for the whole test process,
// including dlopen()ed plugins.
#pragma once
#include <cstddef>

namespace pbtest {
void startCountingAllocations();
std::size_t stopCountingAllocations();  // allocations since start
}  // namespace pbtest
