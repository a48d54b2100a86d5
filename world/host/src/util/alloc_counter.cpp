// The heap-allocation counter (alloc_counter.hpp): malloc and friends
// defined in the executable interpose glibc's for the whole process.
#include "pushbench/host/util/alloc_counter.hpp"

#include <atomic>
#include <cstdlib>

// Weak: an executable without pb_host (a no-allocation test) has no controller calls.
namespace pb::host {
bool inControllerCall() noexcept __attribute__((weak));
}

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

#ifndef PB_ALLOC_COUNTER_DISABLED
namespace {
thread_local bool g_counting = false;
thread_local std::size_t g_count = 0;
inline void count() {
  if (g_counting) ++g_count;
}

std::atomic<void*> g_reserve{nullptr};
std::atomic<bool> g_reserve_used{false};

// After a failed allocation: `retry` with the reserve given back, unless the
// plugin is the one allocating (or there is no reserve left): then NULL.
template <class Retry>
void* withReserve(Retry retry) {
  if (g_counting || (&pb::host::inControllerCall != nullptr && pb::host::inControllerCall())) return nullptr;
  void* r = g_reserve.exchange(nullptr);
  if (r == nullptr) return nullptr;
  g_reserve_used.store(true);
  __libc_free(r);
  return retry();
}
}  // namespace

extern "C" {
__attribute__((visibility("default"))) void* malloc(std::size_t n) {
  count();
  void* p = __libc_malloc(n);
  return p || n == 0 ? p : withReserve([n] { return __libc_malloc(n); });
}
__attribute__((visibility("default"))) void* calloc(std::size_t a, std::size_t b) {
  count();
  void* p = __libc_calloc(a, b);
  return p || a == 0 || b == 0 ? p : withReserve([a, b] { return __libc_calloc(a, b); });
}
__attribute__((visibility("default"))) void* realloc(void* p, std::size_t n) {
  count();
  void* q = __libc_realloc(p, n);
  return q || n == 0 ? q : withReserve([p, n] { return __libc_realloc(p, n); });
}
__attribute__((visibility("default"))) void* memalign(std::size_t a, std::size_t n) {
  count();
  void* p = __libc_memalign(a, n);
  return p || n == 0 ? p : withReserve([a, n] { return __libc_memalign(a, n); });
}
__attribute__((visibility("default"))) void* aligned_alloc(std::size_t a, std::size_t n) {
  return memalign(a, n);
}
__attribute__((visibility("default"))) int posix_memalign(void** out, std::size_t a, std::size_t n) {
  *out = memalign(a, n);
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
void holdMemoryReserve(std::size_t bytes) {
  if (void* old = g_reserve.exchange(__libc_malloc(bytes))) __libc_free(old);
}
bool memoryReserveUsed() { return g_reserve_used.load(); }
}  // namespace pb::host
#else
// Under AddressSanitizer its own allocator must see every allocation.
namespace pb::host {
bool allocationsCounted() { return false; }
void startCountingAllocations() {}
std::size_t stopCountingAllocations() { return 0; }
void holdMemoryReserve(std::size_t) {}
bool memoryReserveUsed() { return false; }
}  // namespace pb::host
#endif
