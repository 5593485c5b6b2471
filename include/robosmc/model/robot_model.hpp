#pragma once
/// \file
/// The rigid-body manipulator interface shared by analytic and MuJoCo-backed models.
///
/// Dynamics, in joint space with n degrees of freedom:
/// \f[ M(q)\ddot q + C(q,\dot q)\dot q + g(q) + F_v \dot q + F_c\,\mathrm{sign}(\dot q) = \tau \f]
/// C is the Christoffel-symbol Coriolis matrix, so that \f$\dot M - 2C\f$ is skew-symmetric.
///
/// Every query below is real-time safe (no allocation) once the model is constructed. Models hold a
/// mutable workspace (MuJoCo's mjData, factorizations), so a model object is not shared between
/// threads or between a plant and a controller: use clone().

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <limits>
#include <memory>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  /// A short description, e.g. "planar_arm(2)" or the MJCF model name.
  virtual std::string name() const = 0;
  Eigen::Index dof() const noexcept { return dof_; }

  /// Independent copy with its own workspace.
  virtual std::unique_ptr<RobotModel> clone() const = 0;

  /// Joint-space inertia M(q) (n×n, symmetric positive definite).
  virtual void mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) = 0;
  /// Christoffel-symbol Coriolis/centrifugal matrix C(q, q̇).
  virtual void coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) = 0;
  /// Gravity torque g(q).
  virtual void gravity(const Vector& q, Eigen::Ref<Vector> g) = 0;
  /// Bias forces C(q, q̇)q̇ + g(q) (no friction). Override when cheaper than the matrix.
  virtual void bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h);

  /// Friction torque F_v q̇ + F_c sign(q̇) (sign(0) = 0).
  void friction(const Vector& qdot, Eigen::Ref<Vector> f) const noexcept;
  const Vector& viscous_friction() const noexcept { return viscous_; }  ///< F_v [N·m·s/rad]
  const Vector& coulomb_friction() const noexcept { return coulomb_; }  ///< F_c [N·m]
  /// Sets F_v and F_c: dof() values each, >= 0 and finite. On error (named
  /// "viscous_friction[i] = v must be ..." / "coulomb_friction[i] = ...") nothing changes.
  MaybeError set_friction(const Vector& viscous, const Vector& coulomb);

  /// Forward dynamics q̈ = M⁻¹(τ − C q̇ − g − friction).
  virtual void forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                Eigen::Ref<Vector> qddot);
  /// Inverse dynamics τ = M q̈ + C q̇ + g + friction.
  void inverse_dynamics(const Vector& q, const Vector& qdot, const Vector& qddot,
                        Eigen::Ref<Vector> tau);

  /// Kinetic energy ½ q̇ᵀ M q̇ [J] and potential energy [J] (zero reference is model-specific).
  double kinetic_energy(const Vector& q, const Vector& qdot);
  virtual double potential_energy(const Vector& q) = 0;

  /// End effector, where the model has one (a tool-centre point or MuJoCo site).
  virtual bool has_end_effector() const noexcept { return false; }
  /// World position of the end effector [m]. Only meaningful when has_end_effector().
  virtual Eigen::Vector3d end_effector_position(const Vector& q);

  /// Joint position limits [rad] (±inf when unlimited) and torque limits [N·m] (+inf when none).
  const Vector& q_min() const noexcept { return q_min_; }
  const Vector& q_max() const noexcept { return q_max_; }
  const Vector& torque_limit() const noexcept { return tau_max_; }
  /// Sets the joint limits: dof() values each, not NaN (±inf: none), q_min[i] <= q_max[i]. On
  /// error nothing changes.
  MaybeError set_joint_limits(const Vector& q_min, const Vector& q_max);
  /// Sets the torque limits: dof() values, > 0 (+inf: none). On error nothing changes.
  MaybeError set_torque_limit(const Vector& tau_max);

 protected:
  /// Called once by the derived constructor: sizes the workspace and the default limits.
  void init_dof(Eigen::Index n);

 private:
  Eigen::Index dof_ = 0;
  Vector viscous_, coulomb_;
  Vector q_min_, q_max_, tau_max_;
  // workspace for the default implementations
  Matrix M_, C_;
  Vector h_, f_, rhs_;
  Eigen::LLT<Matrix> llt_;
};

}  // namespace robosmc
