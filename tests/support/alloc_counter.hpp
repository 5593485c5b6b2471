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
/// `forbid_eigen`: in a sanitizer build, where Eigen's allocations cannot be counted, one of them
/// while counting fails an assertion instead (ignored elsewhere: they are counted).
void set_counting(bool on, bool forbid_eigen = true) noexcept;

/// What a scope does with an allocation it cannot count (sanitizer builds, see set_counting).
enum class Uncounted { forbidden, ignored };

/// Counts allocations during its lifetime: `{ AllocationScope s; f(); EXPECT_EQ(s.count(), 0u); }`.
/// A scope that compares counts (the same work at two sizes) and tolerates a fixed number of
/// allocations passes Uncounted::ignored.
class AllocationScope {
 public:
  explicit AllocationScope(Uncounted uncounted = Uncounted::forbidden) noexcept {
    reset_allocation_count();
    set_counting(true, uncounted == Uncounted::forbidden);
  }
  ~AllocationScope() { set_counting(false); }
  std::size_t count() const noexcept { return allocation_count(); }
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
};

}  // namespace robosmc::test
