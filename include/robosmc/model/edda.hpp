#pragma once
/// \file
/// The Experimental Direct Drive Arm (EDDA, TU Braunschweig), the two-link planar arm of
/// Galicki 2015, Section 4, in the paper's parametrisation θ = (θ1, θ2, θ3, θ4).
///
/// Galicki's notation M q̈ + B(q)(q̇1q̇2) + C(q)(q̇1², q̇2²)ᵀ + G(q) + D = v, as reconstructed in
/// papers/NOTES.md §2 (the printed matrices are garbled; B's 0.3 is 0.6 by the Christoffel symbols):
/// \f[ M = \begin{bmatrix} \theta_1 + 0.6\theta_4\cos q_2 & \theta_3 + 0.3\theta_4\cos q_2
///     \\ \theta_3 + 0.3\theta_4\cos q_2 & \theta_3 \end{bmatrix},\qquad
///     G = 9.81\begin{bmatrix}\theta_2\cos q_1 + \theta_4\cos(q_1+q_2)
///     \\ \theta_4\cos(q_1+q_2)\end{bmatrix}, \f]
/// \f$B = (-1, 0)^\top 0.6\theta_4\sin q_2\f$, \f$C = [[0,-1],[1,0]]\,0.3\theta_4\sin q_2\f$.
/// In the Christoffel form of RobotModel, with \f$h = -0.3\theta_4\sin q_2\f$,
/// \f[ C_s(q,\dot q) = \begin{bmatrix} h\dot q_2 & h(\dot q_1+\dot q_2)
///     \\ -h\dot q_1 & 0 \end{bmatrix}, \f]
/// so that \f$C_s\dot q = B(\dot q_1\dot q_2) + C(\dot q^2)\f$ and \f$\dot M - 2C_s\f$ is
/// skew-symmetric. The potential energy is \f$V = 9.81(\theta_2\sin q_1 + \theta_4\sin(q_1+q_2))\f$
/// (q = 0: the arm stretched horizontally, gravity along −y).
///
/// **θ is a stand-in** (NOTES.md §2): the paper does not print θ. The default
/// θ = (1.1030, 2.9362, 0.3658, 1.1712) is a uniform-rod arm (l1 = 0.3 m, l2 = 0.4685 m,
/// m2 = 5 kg, m1 = 1.915·m2) chosen so that q̈(0) = (−22.1, 5.7) rad/s² at the paper's initial
/// state q(0) = (−π/4, π/4), q̇ = 0, v = 0, D = 0, the one number the paper quotes.
///
/// Usage:
/// \code
///   robosmc::EddaModel edda;                    // the stand-in θ
///   edda.forward_dynamics(q, qdot, tau, qddot);  // real-time safe
/// \endcode

#include <Eigen/Core>
#include <memory>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct EddaParams {
  /// θ1…θ4 [kg·m², kg·m, kg·m², kg·m]. STAND-IN (not published): see the file comment.
  Eigen::Vector4d theta = Eigen::Vector4d(1.1030, 2.9362, 0.3658, 1.1712);
  double gravity = 9.81;                       ///< [m/s²], the paper's 9.81; 0 = horizontal arm
  Vector viscous_friction = Vector();          ///< F_v per joint [N·m·s/rad]; default 0
  Vector coulomb_friction = Vector();          ///< F_c per joint [N·m]; default 0 (Galicki exp. 2: 5)
  Vector torque_limit = Vector();              ///< |τ_i| bound [N·m]; default none

  /// θ finite, θ3 > 0 and det M = θ1θ3 − θ3² − 0.09θ4²cos²q2 > 0 for every q2, i.e.
  /// θ1θ3 − θ3² − 0.09θ4² > 0 (then M(q) > 0 everywhere); friction >= 0; limits > 0.
  /// Not real-time safe.
  MaybeError validate() const;
};

/// EDDA 2-DOF arm (Galicki 2015, Section 4). Queries are real-time safe.
class EddaModel final : public RobotModel {
 public:
  /// Validates; throws std::invalid_argument with validate()'s message.
  explicit EddaModel(const EddaParams& params = {});

  std::string name() const override { return "edda"; }
  std::unique_ptr<RobotModel> clone() const override;
  const EddaParams& params() const noexcept { return params_; }

  void mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) override;
  void coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) override;
  void gravity(const Vector& q, Eigen::Ref<Vector> g) override;
  void bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) override;
  /// M(q), the bias and friction in one pass, then RobotModel's small Cholesky: the numbers of
  /// the generic path bit for bit, at a fraction of its cost.
  void forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                        Eigen::Ref<Vector> qddot) override;
  double potential_energy(const Vector& q) override;

 private:
  EddaParams params_;
};

}  // namespace robosmc
