#pragma once
/// \file
/// The one tolerance helper of the test suite: compare scalars and Eigen objects with an absolute
/// plus relative tolerance, and report the worst element on failure.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <sstream>

namespace robosmc::test {

/// |a − b| <= abs + rel·|b| elementwise.
struct Tolerance {
  double abs = 1e-12;
  double rel = 0.0;
};

inline ::testing::AssertionResult near(double actual, double expected, Tolerance tol) {
  const double err = std::abs(actual - expected);
  if (std::isfinite(actual) && err <= tol.abs + tol.rel * std::abs(expected))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected
                                       << " (error " << err << ", allowed "
                                       << tol.abs + tol.rel * std::abs(expected) << ")";
}

template <typename A, typename B>
::testing::AssertionResult near(const Eigen::MatrixBase<A>& actual,
                                const Eigen::MatrixBase<B>& expected, Tolerance tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  for (Eigen::Index j = 0; j < actual.cols(); ++j)
    for (Eigen::Index i = 0; i < actual.rows(); ++i) {
      auto r = near(double(actual(i, j)), double(expected(i, j)), tol);
      if (!r) return r << " at (" << i << ", " << j << ")";
    }
  return ::testing::AssertionSuccess();
}

}  // namespace robosmc::test
