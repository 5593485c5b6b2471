#pragma once
/// \file
/// The discretizations of the switching laws, and the implicit (backward-Euler) step of a
/// first-order switching term coupled through the inertia (Acary & Brogliato 2010's implicit
/// sliding-mode control, for a joint-space torque y acting as q̈ = ... − M⁻¹ y).
///
/// Over one sample of length h the sliding variable moves as s_{k+1} = p − h M⁻¹ y with p the
/// prediction without the switching term (p = s_k + h ρ̂_k, ρ̂ the last sample's measured
/// perturbation). The implicit step chooses y with the law evaluated at s_{k+1}:
///  - relay (φ = 0): y_i ∈ b_i Sign(s_{k+1,i});
///  - boundary layer (φ > 0): y_i = b_i sat(s_{k+1,i}/φ).
/// Both are the box-constrained quadratic program
/// \f[ y = \arg\min_{|y_i| \le b_i} \tfrac12 y^\top (h M^{-1} + \mathrm{diag}(\varphi/b_i))\, y
///     - p^\top y, \f]
/// (its optimality condition is exactly the inclusion above: s_{k+1} − φ y/b lies in the box's
/// normal cone at y), strictly convex since M⁻¹ is positive definite. Solved by projected
/// Gauss–Seidel, which converges for any positive-definite matrix; warm-started from the last y,
/// at most `max_sweeps` sweeps (bounded time), stopping when no component moves by more than
/// 1e-13 of its bound. Where the bound suffices (|p| small) the relay holds s_{k+1} at 0 exactly,
/// with y the equivalent torque: no discretization chattering.
///
/// Real-time safe: no allocation.

#include <cstdint>

#include <Eigen/Cholesky>

#include "robosmc/core/types.hpp"

namespace robosmc {

/// How a sliding-mode law is sampled.
enum class SwitchingDiscretization : std::uint8_t {
  explicit_euler,  ///< the law evaluated at the sample s_k, as written
  implicit_euler,  ///< the law evaluated at the predicted s_{k+1}, solved exactly
};

/// The implicit step above: writes y (size n, also the warm start) for M⁻¹ (n×n, positive
/// definite), h > 0, p, bounds b_i > 0 and φ >= 0. Returns the sweeps used. Real-time safe.
int implicit_switching_step(const Matrix& m_inv, double h, const Vector& p, const Vector& bound,
                            double phi, Eigen::Ref<Vector> y, int max_sweeps = 200) noexcept;

/// The implicit step inside a controller: keeps the previous sample's s and switching
/// acceleration −M⁻¹y for the perturbation estimate ρ̂_k = (s_k − s_{k−1})/h + (M⁻¹y)_{k−1}
/// (0 at the first sample), and the warm start.
class ImplicitSwitching {
 public:
  /// Sizes every buffer for n joints. May allocate.
  void resize(Eigen::Index n);
  void reset() noexcept;
  /// One sample with M = M̂(q_k) and s = s_k: the switching torque y to subtract from the
  /// equivalent control. Real-time safe.
  const Vector& step(const Matrix& M, const Vector& s, double h, const Vector& bound,
                     double phi) noexcept;

 private:
  Eigen::LLT<Matrix> llt_;
  Matrix m_inv_;
  Vector y_, p_, s_prev_, a_prev_;
  bool first_ = true;
};

}  // namespace robosmc
