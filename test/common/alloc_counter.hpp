// The tests' names for the process-wide allocation counter
// (pushbench/host/util/alloc_counter.hpp, linked in as pb_test_alloc_counter).
#pragma once
#include <gtest/gtest.h>

#include <cstddef>

#include "pushbench/host/util/alloc_counter.hpp"

// GTEST_SKIP ends only the function it is written in: pbtest::startCountingAllocations()
// marks the test skipped, and the test goes on with a count that stays 0. A test that
// expects a count above zero (the counter's own check) starts with this instead.
#define PBTEST_SKIP_UNLESS_ALLOCATIONS_COUNTED() \
  if (!pb::host::allocationsCounted()) GTEST_SKIP() << "this build does not count allocations (sanitizer)"

namespace pbtest {
// A build without the interposer (AddressSanitizer) counts nothing: the test
// that asks is marked skipped instead of passing on a count that is always 0.
inline void startCountingAllocations() {
  if (!pb::host::allocationsCounted()) GTEST_SKIP() << "this build does not count allocations (sanitizer)";
  pb::host::startCountingAllocations();
}
inline std::size_t stopCountingAllocations() { return pb::host::stopCountingAllocations(); }
}  // namespace pbtest
