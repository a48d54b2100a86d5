// The tests' names for the process-wide allocation counter
// (pushbench/host/alloc_counter.hpp, linked in as pb_test_alloc_counter).
#pragma once
#include <cstddef>

#include "pushbench/host/alloc_counter.hpp"

namespace pbtest {
inline void startCountingAllocations() { pb::host::startCountingAllocations(); }
inline std::size_t stopCountingAllocations() { return pb::host::stopCountingAllocations(); }
}  // namespace pbtest
