// The heap-allocation counter (alloc_counter.hpp): malloc and friends
// defined in the executable interpose glibc's for the whole process.
#include "pushbench/host/alloc_counter.hpp"

#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

#ifndef PB_ALLOC_COUNTER_DISABLED
namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_count = 0;
inline void count() {
  if (g_counting) ++g_count;
}
}  // namespace

extern "C" {
__attribute__((visibility("default"))) void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
__attribute__((visibility("default"))) void* calloc(std::size_t a, std::size_t b) {
  count();
  return __libc_calloc(a, b);
}
__attribute__((visibility("default"))) void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
__attribute__((visibility("default"))) void* memalign(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
__attribute__((visibility("default"))) void* aligned_alloc(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
__attribute__((visibility("default"))) int posix_memalign(void** out, std::size_t a, std::size_t n) {
  count();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
}

namespace pb::host {
bool allocationsCounted() { return true; }
void startCountingAllocations() {
  g_count = 0;
  g_counting = true;
}
std::size_t stopCountingAllocations() {
  g_counting = false;
  return g_count;
}
}  // namespace pb::host
#else
// Under AddressSanitizer its own allocator must see every allocation.
namespace pb::host {
bool allocationsCounted() { return false; }
void startCountingAllocations() {}
std::size_t stopCountingAllocations() { return 0; }
}  // namespace pb::host
#endif
