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

// The host's memory reserve: `bytes` of address space held back (allocated,
// never touched). When an allocation fails outside a controller call (the
// log's writer, the run closing its log and writing its record) the reserve
// is given back and the allocation tried again, so that a plugin that takes
// all memory under --memory-limit does not take the run's log with it; an
// allocation of the plugin itself (inside a controller call) fails as it
// would. Does nothing without the interposer.
void holdMemoryReserve(std::size_t bytes);
bool memoryReserveUsed();  // the reserve was given back
}  // namespace pb::host
