// The allocation counter of sanitizer builds (alloc_counter.hpp), where the sanitizer owns malloc:
// it counts C++ allocations by replacing the global operator new, and Eigen's (which call malloc)
// by EIGEN_RUNTIME_NO_MALLOC, defined for the whole build there: an Eigen allocation while
// counting fails an assertion. A raw malloc outside Eigen is not seen here (alloc_counter.cpp,
// the other builds' counter, sees it).
#include <Eigen/Core>
#include <cstdlib>
#include <new>

#include "support/alloc_counter.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "alloc_counter_new.cpp needs EIGEN_RUNTIME_NO_MALLOC for the whole build (tests/CMakeLists.txt)"
#endif

namespace {
thread_local bool counting = false;
thread_local std::size_t count = 0;

void* allocate(std::size_t n) {
  if (counting) ++count;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

void* allocate_aligned(std::size_t n, std::align_val_t alignment) {
  if (counting) ++count;
  const auto a = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

namespace robosmc::test {
std::size_t allocation_count() noexcept { return count; }
void reset_allocation_count() noexcept { count = 0; }
void set_counting(bool on, bool forbid_eigen) noexcept {
  counting = on;
  Eigen::internal::set_is_malloc_allowed(!(on && forbid_eigen));
}
}  // namespace robosmc::test

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_aligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
