#include "robosmc/model/robot_model.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace robosmc {

void RobotModel::init_dof(Eigen::Index n) {
  dof_ = n;
  viscous_ = Vector::Zero(n);
  coulomb_ = Vector::Zero(n);
  q_min_ = Vector::Constant(n, -std::numeric_limits<double>::infinity());
  q_max_ = Vector::Constant(n, std::numeric_limits<double>::infinity());
  tau_max_ = Vector::Constant(n, std::numeric_limits<double>::infinity());
  M_ = Matrix::Zero(n, n);
  C_ = Matrix::Zero(n, n);
  h_ = Vector::Zero(n);
  f_ = Vector::Zero(n);
  rhs_ = Vector::Zero(n);
  // factorized once here (of I), so its storage is sized and every member set: LLT(n) leaves
  // its ComputationInfo uninitialised, which a move-assignment would read (UBSan: invalid load)
  llt_.compute(Matrix::Identity(n, n));
}

void RobotModel::bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) {
  coriolis_matrix(q, qdot, C_);
  gravity(q, h);
  h.noalias() += C_ * qdot;
}

void RobotModel::friction(const Vector& qdot, Eigen::Ref<Vector> f) const noexcept {
  for (Eigen::Index i = 0; i < dof_; ++i) {
    const double sign = qdot[i] > 0.0 ? 1.0 : (qdot[i] < 0.0 ? -1.0 : 0.0);
    f[i] = viscous_[i] * qdot[i] + coulomb_[i] * sign;
  }
}

MaybeError RobotModel::set_friction(const Vector& viscous, const Vector& coulomb) {
  if (auto err = first_error(require_size("viscous_friction", viscous, dof_),
                             require_size("coulomb_friction", coulomb, dof_),
                             require_nonnegative("viscous_friction", viscous),
                             require_nonnegative("coulomb_friction", coulomb)))
    return err;
  viscous_ = viscous;
  coulomb_ = coulomb;
  return std::nullopt;
}

namespace {

// M x = b for n <= 3 by Eigen's LLT, operation for operation: its unblocked Cholesky (stopping
// at a non-positive pivot, as Eigen does, and solving with what is left), then its triangular
// solves (skipping a zero right-hand side, as Eigen does): the same numbers without the
// dynamic-size machinery, which costs more than the arithmetic at this size
void small_llt_solve(const Matrix& M, const Vector& b, Eigen::Ref<Vector> x) noexcept {
  const Eigen::Index n = M.rows();
  double l[3][3];
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) l[i][j] = M(i, j);
  for (Eigen::Index k = 0; k < n; ++k) {
    double d = l[k][k];
    if (k == 1) d -= l[1][0] * l[1][0];
    if (k == 2) d -= l[2][0] * l[2][0] + l[2][1] * l[2][1];
    if (d <= 0.0) break;
    l[k][k] = d = std::sqrt(d);
    if (k == 1 && n == 3) l[2][1] -= l[2][0] * l[1][0];
    for (Eigen::Index i = k + 1; i < n; ++i) l[i][k] /= d;
  }
  double y[3];
  for (Eigen::Index i = 0; i < n; ++i) y[i] = b[i];
  // L y = b
  for (Eigen::Index i = 0; i < n; ++i)
    if (y[i] != 0.0) {
      y[i] /= l[i][i];
      for (Eigen::Index j = i + 1; j < n; ++j) y[j] -= y[i] * l[j][i];
    }
  // Lᵀ x = y
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    if (i == n - 2) y[i] -= l[i + 1][i] * y[i + 1];
    if (i == n - 3) y[i] -= l[i + 1][i] * y[i + 1] + l[i + 2][i] * y[i + 2];
    if (y[i] != 0.0) y[i] /= l[i][i];
  }
  for (Eigen::Index i = 0; i < n; ++i) x[i] = y[i];
}

}  // namespace

void RobotModel::forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                  Eigen::Ref<Vector> qddot) {
  mass_matrix(q, M_);
  bias(q, qdot, h_);
  friction(qdot, f_);
  rhs_ = tau - h_ - f_;
  if (dof_ <= 3) {
    small_llt_solve(M_, rhs_, qddot);
    return;
  }
  llt_.compute(M_);
  qddot = llt_.solve(rhs_);
}

void RobotModel::inverse_dynamics(const Vector& q, const Vector& qdot, const Vector& qddot,
                                  Eigen::Ref<Vector> tau) {
  mass_matrix(q, M_);
  bias(q, qdot, h_);
  friction(qdot, f_);
  tau.noalias() = M_ * qddot;
  tau += h_ + f_;
}

double RobotModel::kinetic_energy(const Vector& q, const Vector& qdot) {
  mass_matrix(q, M_);
  h_.noalias() = M_ * qdot;  // into the workspace: dot(M_ * qdot) would allocate a temporary
  return 0.5 * qdot.dot(h_);
}

Eigen::Vector3d RobotModel::end_effector_position(const Vector&) {
  return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

MaybeError RobotModel::set_joint_limits(const Vector& q_min, const Vector& q_max) {
  if (auto err =
          first_error(require_size("q_min", q_min, dof_), require_size("q_max", q_max, dof_)))
    return err;
  for (Eigen::Index i = 0; i < dof_; ++i) {
    const std::string index = "[" + std::to_string(i) + "] = ";
    for (const auto& [name, v] : {std::pair{"q_min", q_min[i]}, std::pair{"q_max", q_max[i]}})
      if (std::isnan(v))
        return Error{name + index + format_number(v) + " must be a number (+-inf for no limit)"};
    if (!(q_min[i] <= q_max[i]))
      return Error{"q_min" + index + format_number(q_min[i]) + " must be <= q_max" + index +
                   format_number(q_max[i])};
  }
  q_min_ = q_min;
  q_max_ = q_max;
  return std::nullopt;
}

MaybeError RobotModel::set_torque_limit(const Vector& tau_max) {
  if (auto err = first_error(require_size("torque_limit", tau_max, dof_),
                             require_limit("torque_limit", tau_max)))
    return err;
  tau_max_ = tau_max;
  return std::nullopt;
}

}  // namespace robosmc
