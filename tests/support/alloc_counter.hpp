#pragma once
/// \file
/// Counts heap allocations made by the current thread while a scope is active.
///
/// Link `alloc_counter.cpp` into a test executable: it interposes malloc/calloc/realloc and the
/// aligned variants (glibc), which also catches operator new (libstdc++ calls malloc) and Eigen's
/// dynamic allocations. Under a sanitizer, which owns malloc, `alloc_counter_new.cpp` counts
/// operator new and makes an Eigen allocation fail an assertion while counting.

#include <cstddef>

namespace robosmc::test {

/// Allocations made by this thread since the last reset_allocation_count().
std::size_t allocation_count() noexcept;
void reset_allocation_count() noexcept;
/// Turns counting on or off for this thread (off by default, so gtest's own work is not counted).
void set_counting(bool on) noexcept;

/// Counts allocations during its lifetime: `{ AllocationScope s; f(); EXPECT_EQ(s.count(), 0u); }`.
class AllocationScope {
 public:
  AllocationScope() noexcept { reset_allocation_count(); set_counting(true); }
  ~AllocationScope() { set_counting(false); }
  std::size_t count() const noexcept { return allocation_count(); }
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
};

}  // namespace robosmc::test
