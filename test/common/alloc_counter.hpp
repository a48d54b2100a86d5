// Counts heap allocations made by the calling thread while counting is on.
//
// alloc_counter.cpp defines malloc, calloc, realloc, aligned_alloc,
// posix_memalign and memalign, forwarding to glibc's __libc_* functions; being
// defined in the executable they interpose every allocation of the test
// process, including dlopen()ed plugins, Eigen (which allocates with malloc)
// and operator new (which libstdc++ implements with malloc).
#pragma once
#include <cstddef>

namespace pbtest {
void startCountingAllocations();
std::size_t stopCountingAllocations();  // allocations since start
}  // namespace pbtest
