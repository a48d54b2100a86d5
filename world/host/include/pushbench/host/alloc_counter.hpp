// Counts heap allocations made by the calling thread while counting is on.
//
// alloc_counter.cpp (the OBJECT library pb_alloc_counter) defines malloc,
// calloc, realloc, aligned_alloc, posix_memalign and memalign, forwarding to
// glibc's __libc_* functions; being defined in the executable they interpose
// every allocation of the process, including dlopen()ed plugins, Eigen (which
// allocates with malloc) and operator new (which libstdc++ implements with
// malloc). The pushbench executable counts the allocations of step() with it;
// the no-allocation tests link it too. In a build with AddressSanitizer the
// interposer is left out (PB_ALLOC_COUNTER_DISABLED) and nothing is counted.
#pragma once
#include <cstddef>

namespace pb::host {
bool allocationsCounted();  // false in a build without the interposer
void startCountingAllocations();
std::size_t stopCountingAllocations();  // allocations since start
}  // namespace pb::host
