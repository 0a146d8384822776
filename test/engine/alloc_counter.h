// Counts heap allocations of the test process (global operator new replaced in alloc_counter.cpp).
#pragma once

#include <cstddef>

namespace test_util {
/// Number of calls of any global operator new since the process started.
std::size_t allocationCount();
}  // namespace test_util
