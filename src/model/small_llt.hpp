#pragma once
// Inside the model layer: M x = b for n <= 3 by Eigen's LLT, operation for operation: its
// unblocked Cholesky (stopping at a non-positive pivot, as Eigen does, and solving with what is
// left), then its triangular solves (skipping a zero right-hand side, as Eigen does): the same
// numbers without the dynamic-size machinery, which costs more than the arithmetic at this size.
// `m` holds M row by row (only its lower triangle is read); `x` may be `b`.
#include <cmath>

namespace robosmc::detail {

inline void small_llt_solve(int n, const double (&m)[3][3], const double* b, double* x) noexcept {
  double l[3][3];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) l[i][j] = m[i][j];
  for (int k = 0; k < n; ++k) {
    double d = l[k][k];
    if (k == 1) d -= l[1][0] * l[1][0];
    if (k == 2) d -= l[2][0] * l[2][0] + l[2][1] * l[2][1];
    if (d <= 0.0) break;
    l[k][k] = d = std::sqrt(d);
    if (k == 1 && n == 3) l[2][1] -= l[2][0] * l[1][0];
    for (int i = k + 1; i < n; ++i) l[i][k] /= d;
  }
  double y[3];
  for (int i = 0; i < n; ++i) y[i] = b[i];
  // L y = b
  for (int i = 0; i < n; ++i)
    if (y[i] != 0.0) {
      y[i] /= l[i][i];
      for (int j = i + 1; j < n; ++j) y[j] -= y[i] * l[j][i];
    }
  // Lᵀ x = y
  for (int i = n - 1; i >= 0; --i) {
    if (i == n - 2) y[i] -= l[i + 1][i] * y[i + 1];
    if (i == n - 3) y[i] -= l[i + 1][i] * y[i + 1] + l[i + 2][i] * y[i + 2];
    if (y[i] != 0.0) y[i] /= l[i][i];
  }
  for (int i = 0; i < n; ++i) x[i] = y[i];
}

}  // namespace robosmc::detail
