#include "robosmc/model/robot_model.hpp"

#include <stdexcept>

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
  llt_ = Eigen::LLT<Matrix>(n);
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

void RobotModel::set_friction(const Vector& viscous, const Vector& coulomb) {
  if (viscous.size() != dof_ || coulomb.size() != dof_)
    throw std::invalid_argument("friction vectors must have one value per joint");
  if ((viscous.array() < 0.0).any() || (coulomb.array() < 0.0).any())
    throw std::invalid_argument("friction coefficients must be >= 0");
  viscous_ = viscous;
  coulomb_ = coulomb;
}

void RobotModel::forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                  Eigen::Ref<Vector> qddot) {
  mass_matrix(q, M_);
  bias(q, qdot, h_);
  friction(qdot, f_);
  rhs_ = tau - h_ - f_;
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

void RobotModel::set_joint_limits(const Vector& q_min, const Vector& q_max) {
  if (q_min.size() != dof_ || q_max.size() != dof_)
    throw std::invalid_argument("joint limits must have one value per joint");
  q_min_ = q_min;
  q_max_ = q_max;
}

void RobotModel::set_torque_limit(const Vector& tau_max) {
  if (tau_max.size() != dof_) throw std::invalid_argument("torque limit must have one value per joint");
  if ((tau_max.array() <= 0.0).any()) throw std::invalid_argument("torque limits must be > 0");
  tau_max_ = tau_max;
}

}  // namespace robosmc
