// PB_HAVE_ASAN / PB_HAVE_TSAN: 1 when this translation unit is compiled with
// AddressSanitizer / ThreadSanitizer (GCC says so with __SANITIZE_ADDRESS__ /
// __SANITIZE_THREAD__, clang through __has_feature), else 0.
// PB_HAVE_SHADOW_MEMORY: either of them. Their shadow memory needs terabytes
// of address space, so a run cannot have an address-space limit under them,
// and each installs its own SIGSEGV handler in a process that has none.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define PB_HAVE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PB_HAVE_ASAN 1
#endif
#endif
#ifndef PB_HAVE_ASAN
#define PB_HAVE_ASAN 0
#endif

#if defined(__SANITIZE_THREAD__)
#define PB_HAVE_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define PB_HAVE_TSAN 1
#endif
#endif
#ifndef PB_HAVE_TSAN
#define PB_HAVE_TSAN 0
#endif

#define PB_HAVE_SHADOW_MEMORY (PB_HAVE_ASAN || PB_HAVE_TSAN)
