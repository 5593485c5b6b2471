#pragma once
/// \file
/// A robot model whose inertial cross-coupling is scaled: the base model's M(q) with every
/// off-diagonal entry multiplied by c,
/// \f[ M_c(q) = D(q) + c\,\bigl(M(q) - D(q)\bigr),\qquad D(q) = \mathrm{diag}\,M(q),\quad
///     0 \le c \le 1, \f]
/// and everything else (C(q, q̇)q̇ + g(q), friction, limits, the end effector) the base model's.
/// c = 1 is the base model bit for bit; c = 0 leaves each joint's own inertia M_ii(q) and no
/// inertial coupling: a torque on joint i accelerates joint i only. For 0 <= c <= 1, M_c is a
/// convex combination of M and D, both symmetric positive definite, so M_c is too.
///
/// What it is for: isolating the inertial coupling between joints as a mechanism (issue 17 item
/// 1, docs/wang2020.md "The coupling study": a diagonal per-joint observer treats the other
/// joints' inertial torque as a perturbation). It is not a physical arm when c < 1: the bias
/// forces are still those of the full M(q) (C is no longer M_c's Christoffel matrix, so
/// Ṁ_c − 2C is not skew-symmetric and energy is not conserved), and the joints still couple
/// through C q̇, g(q) and M_ii(q)'s dependence on the other joints' positions.
///
/// \code
///   auto panda = robosmc::MujocoModel::load("robots/panda_arm_torque.xml");
///   if (auto err = robosmc::CouplingScaledModel::validate_coupling(0.5)) { ... }
///   robosmc::CouplingScaledModel half(std::move(panda), 0.5);
///   half.mass_matrix(q, M);   // M's diagonal, half of its off-diagonal terms
/// \endcode

#include <memory>

#include "robosmc/model/robot_model.hpp"

namespace robosmc {

class CouplingScaledModel final : public RobotModel {
 public:
  /// `coupling` must pass validate_coupling() (else std::invalid_argument with its message).
  /// Takes the base model's friction and limits as they are now.
  CouplingScaledModel(std::unique_ptr<RobotModel> base, double coupling);

  /// "inertial_coupling = c must be in [0, 1]" unless 0 <= c <= 1.
  static MaybeError validate_coupling(double coupling);

  double coupling() const noexcept { return coupling_; }
  const RobotModel& base() const noexcept { return *base_; }

  /// "<base name>, inertial coupling ×c"
  std::string name() const override;
  std::unique_ptr<RobotModel> clone() const override;

  /// M_c(q) of the file comment.
  void mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) override;
  /// The base model's C, g, C q̇ + g and potential energy, unscaled.
  void coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) override;
  void gravity(const Vector& q, Eigen::Ref<Vector> g) override;
  void bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) override;
  double potential_energy(const Vector& q) override;
  bool has_end_effector() const noexcept override { return base_->has_end_effector(); }
  Eigen::Vector3d end_effector_position(const Vector& q) override;

 private:
  std::unique_ptr<RobotModel> base_;
  double coupling_;
};

}  // namespace robosmc
