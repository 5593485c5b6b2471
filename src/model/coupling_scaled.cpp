#include "robosmc/model/coupling_scaled.hpp"

#include <stdexcept>

namespace robosmc {

CouplingScaledModel::CouplingScaledModel(std::unique_ptr<RobotModel> base, double coupling)
    : base_(std::move(base)), coupling_(coupling) {
  if (!base_) throw std::invalid_argument("CouplingScaledModel needs a base model");
  if (auto err = validate_coupling(coupling)) throw std::invalid_argument(err->message);
  init_dof(base_->dof());
  // the base's values passed its own setters, so these cannot fail
  (void)set_friction(base_->viscous_friction(), base_->coulomb_friction());
  (void)set_joint_limits(base_->q_min(), base_->q_max());
  (void)set_torque_limit(base_->torque_limit());
}

MaybeError CouplingScaledModel::validate_coupling(double coupling) {
  if (!(coupling >= 0.0 && coupling <= 1.0))
    return Error{"inertial_coupling = " + format_number(coupling) + " must be in [0, 1]"};
  return std::nullopt;
}

std::string CouplingScaledModel::name() const {
  return base_->name() + ", inertial coupling x" + format_number(coupling_);
}

std::unique_ptr<RobotModel> CouplingScaledModel::clone() const {
  auto copy = std::make_unique<CouplingScaledModel>(base_->clone(), coupling_);
  // this model's own friction and limits, which may have been set since construction
  (void)copy->set_friction(viscous_friction(), coulomb_friction());
  (void)copy->set_joint_limits(q_min(), q_max());
  (void)copy->set_torque_limit(torque_limit());
  return copy;
}

void CouplingScaledModel::mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) {
  base_->mass_matrix(q, M);
  if (coupling_ == 1.0) return;  // the base model bit for bit
  const Eigen::Index n = dof();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      if (i != j) M(i, j) *= coupling_;
}

void CouplingScaledModel::coriolis_matrix(const Vector& q, const Vector& qdot,
                                          Eigen::Ref<Matrix> C) {
  base_->coriolis_matrix(q, qdot, C);
}

void CouplingScaledModel::gravity(const Vector& q, Eigen::Ref<Vector> g) { base_->gravity(q, g); }

void CouplingScaledModel::bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) {
  base_->bias(q, qdot, h);
}

double CouplingScaledModel::potential_energy(const Vector& q) {
  return base_->potential_energy(q);
}

Eigen::Vector3d CouplingScaledModel::end_effector_position(const Vector& q) {
  return base_->end_effector_position(q);
}

}  // namespace robosmc
