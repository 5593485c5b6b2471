#include "robosmc/model/robot_model.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "small_llt.hpp"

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

void RobotModel::forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                  Eigen::Ref<Vector> qddot) {
  mass_matrix(q, M_);
  bias(q, qdot, h_);
  friction(qdot, f_);
  rhs_ = tau - h_ - f_;
  if (dof_ <= 3) {
    const int n = static_cast<int>(dof_);
    double m[3][3];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) m[i][j] = M_(i, j);
    detail::small_llt_solve(n, m, rhs_.data(), qddot.data());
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
