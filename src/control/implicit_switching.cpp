// The implicit step of a first-order switching term: a box QP by projected Gauss–Seidel.
#include "robosmc/control/implicit_switching.hpp"

#include <algorithm>
#include <cmath>

namespace robosmc {

int implicit_switching_step(const Matrix& m_inv, double h, const Vector& p, const Vector& bound,
                            double phi, Eigen::Ref<Vector> y, int max_sweeps) noexcept {
  const Eigen::Index n = p.size();
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    double moved = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      // Q = h M⁻¹ + diag(φ/b): y_i = clamp((p_i − Σ_{j≠i} Q_ij y_j) / Q_ii, ±b_i)
      const double q_ii = h * m_inv(i, i) + phi / bound[i];
      const double r = p[i] - h * m_inv.col(i).dot(y) + h * m_inv(i, i) * y[i];  // M⁻¹ symmetric
      const double next = std::clamp(r / q_ii, -bound[i], bound[i]);
      moved = std::max(moved, std::abs(next - y[i]) / bound[i]);
      y[i] = next;
    }
    if (moved <= 1e-13) return sweep;
  }
  return max_sweeps;
}

void ImplicitSwitching::resize(Eigen::Index n) {
  // factorized once (of I) so that its storage is sized and every member set: LLT(n) leaves its
  // ComputationInfo uninitialised
  llt_.compute(Matrix::Identity(n, n));
  m_inv_ = Matrix::Zero(n, n);
  y_ = p_ = s_prev_ = a_prev_ = Vector::Zero(n);
  first_ = true;
}

void ImplicitSwitching::reset() noexcept {
  y_.setZero();
  s_prev_.setZero();
  a_prev_.setZero();
  first_ = true;
}

const Vector& ImplicitSwitching::step(const Matrix& M, const Vector& s, double h,
                                      const Vector& bound, double phi) noexcept {
  // M⁻¹ by Cholesky, in place
  llt_.compute(M);
  m_inv_.setIdentity();
  llt_.solveInPlace(m_inv_);
  // the prediction without switching: p = s_k + h ρ̂_k, ρ̂_k = (s_k − s_{k−1})/h − a_{k−1}
  if (first_)
    p_ = s;
  else
    p_ = s + (s - s_prev_) - h * a_prev_;
  (void)implicit_switching_step(m_inv_, h, p_, bound, phi, y_);
  a_prev_.noalias() = -m_inv_ * y_;
  s_prev_ = s;
  first_ = false;
  return y_;
}

}  // namespace robosmc
