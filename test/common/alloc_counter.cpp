#include "alloc_counter.hpp"

#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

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

namespace pbtest {
void startCountingAllocations() {
  g_count = 0;
  g_counting = true;
}
std::size_t stopCountingAllocations() {
  g_counting = false;
  return g_count;
}
}  // namespace pbtest
