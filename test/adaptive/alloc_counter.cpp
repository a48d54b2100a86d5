#include "alloc_counter.hpp"

#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_count = 0;
}  // namespace

extern "C" __attribute__((visibility("default"))) void* malloc(std::size_t n) {
  if (g_counting) ++g_count;
  return __libc_malloc(n);
}
extern "C" __attribute__((visibility("default"))) void* calloc(std::size_t a, std::size_t b) {
  if (g_counting) ++g_count;
  return __libc_calloc(a, b);
}
extern "C" __attribute__((visibility("default"))) void* realloc(void* p, std::size_t n) {
  if (g_counting) ++g_count;
  return __libc_realloc(p, n);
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
