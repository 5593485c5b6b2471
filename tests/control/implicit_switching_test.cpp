// The implicit step of a first-order switching term: the closed form on a diagonal inertia, the
// inclusion it solves on coupled random ones, and finite-step convergence of the implicit relay.
#include "robosmc/control/implicit_switching.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

TEST(ImplicitSwitching, DiagonalInertiaIsTheClosedForm) {
  const Matrix m_inv = Vector{{2.0, 0.5, 4.0}}.asDiagonal();
  const Vector p{{0.003, -0.5, 1e-4}}, b{{1.0, 2.0, 3.0}};
  const double h = 1e-3;
  for (double phi : {0.0, 0.05}) {
    Vector y = Vector::Zero(3);
    EXPECT_LT(implicit_switching_step(m_inv, h, p, b, phi, y), 5);
    for (Eigen::Index i = 0; i < 3; ++i)
      EXPECT_TRUE(near(y[i], std::clamp(p[i] / (h * m_inv(i, i) + phi / b[i]), -b[i], b[i]),
                       {1e-15, 1e-12}));
  }
}

// s⁺ = p − h M⁻¹ y with y_i = b_i at s⁺_i >= φ, −b_i at s⁺_i <= −φ, and s⁺_i = φ y_i/b_i between
TEST(ImplicitSwitching, CoupledInertiaSolvesTheInclusion) {
  std::mt19937 rng(2010);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int interior = 0, bounded = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index n = 2 + trial % 6;
    Matrix a(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) a(i, j) = u(rng);
    const Matrix m_inv = a * a.transpose() + 0.1 * Matrix::Identity(n, n);  // SPD, coupled
    Vector p(n), b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      p[i] = 5e-3 * u(rng);
      b[i] = 1.0 + 2.0 * (u(rng) + 1.0);
    }
    const double h = 1e-3, phi = trial % 2 ? 0.0 : 1e-3;
    Vector y = Vector::Zero(n);
    ASSERT_LT(implicit_switching_step(m_inv, h, p, b, phi, y, 5000), 5000);
    const Vector s_next = p - h * m_inv * y;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double tol = 1e-12;
      ASSERT_LE(std::abs(y[i]), b[i]);
      if (std::abs(y[i]) < b[i] * (1.0 - 1e-9)) {
        EXPECT_TRUE(near(s_next[i], phi * y[i] / b[i], {tol, 0.0}));
        ++interior;
      } else {
        EXPECT_GE(y[i] > 0.0 ? s_next[i] : -s_next[i], phi - tol);
        ++bounded;
      }
    }
  }
  EXPECT_GT(interior, 100);
  EXPECT_GT(bounded, 100);
}

// ṡ = ρ − y on a unit inertia with a constant ρ below the bound: s reaches 0 (to rounding) in
// finitely many steps and stays, y = ρ
TEST(ImplicitSwitching, RelayReachesZeroInFinitelyManySteps) {
  ImplicitSwitching relay;
  relay.resize(1);
  const Matrix M = Matrix::Identity(1, 1);
  const Vector bound = Vector::Constant(1, 10.0);
  const double h = 1e-3, rho = 7.0;
  Vector s = Vector::Constant(1, 0.05);
  int zero_from = -1;
  for (int k = 0; k < 100; ++k) {
    const double y = relay.step(M, s, h, bound, 0.0)[0];
    s[0] += h * (rho - y);
    if (zero_from >= 0) {  // on s = 0 since the last step: y is the equivalent control ρ
      EXPECT_LE(std::abs(s[0]), 1e-16) << "step " << k;
      EXPECT_TRUE(near(y, rho, {1e-9, 0.0})) << "step " << k;
    }
    if (std::abs(s[0]) <= 1e-16 && zero_from < 0) zero_from = k;
  }
  EXPECT_GE(zero_from, 0);
  EXPECT_LT(zero_from, 30);  // |s0| / (h (K − ρ)) ≈ 17 steps, plus the first ρ̂
}

}  // namespace
}  // namespace robosmc
