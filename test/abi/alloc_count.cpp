// Counts every operator new in the process, the plugins' included: the test
// executable exports these (ENABLE_EXPORTS), so a dlopen()ed plugin binds its
// operator new to them rather than to libstdc++'s.
#include <atomic>
#include <cstdlib>
#include <new>

std::atomic<long> g_pb_test_allocations{0};

#define PB_VISIBLE __attribute__((visibility("default")))

PB_VISIBLE void* operator new(std::size_t n) {
  g_pb_test_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
PB_VISIBLE void* operator new[](std::size_t n) { return ::operator new(n); }
PB_VISIBLE void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_pb_test_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
PB_VISIBLE void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return ::operator new(n, t); }
PB_VISIBLE void operator delete(void* p) noexcept { std::free(p); }
PB_VISIBLE void operator delete[](void* p) noexcept { std::free(p); }
PB_VISIBLE void operator delete(void* p, std::size_t) noexcept { std::free(p); }
PB_VISIBLE void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
