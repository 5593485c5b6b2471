#pragma once
// Internal inner loops of the fractional operators (not installed).

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace robosmc::detail {

// Σ a[i] b[i] with four partial sums (breaks the add chain without -ffast-math).
template <class T>
inline T dot(const T* a, const T* b, std::size_t n) noexcept {
  T s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

// h^{-q} · sum, written so that integer orders give the integer operators bit for bit:
// q > 0 divides by h^q (q = 1: sum / h), q <= 0 multiplies by h^{-q} (q = 0: sum · 1).
template <class T>
inline T scale_by_step(T sum, T scale, bool divide) noexcept {
  return divide ? sum / scale : sum * scale;
}

}  // namespace robosmc::detail
