#pragma once
/// \file
/// A planar n-link revolute arm with closed-form dynamics.
///
/// Link k (k = 1..n) has length \f$l_k\f$, mass \f$m_k\f$, its centre of mass at distance
/// \f$l_{c,k}\f$ from its joint along the link, and inertia \f$I_k\f$ about that centre (normal to
/// the plane). Joint angles are relative; the absolute angle of link a, measured from the +x axis,
/// is \f$\varphi_a = q_1 + \dots + q_a\f$. With \f$r_{ka} = l_a\f$ for a < k and
/// \f$r_{kk} = l_{c,k}\f$, the centre of mass of link k is
/// \f$p_k = \sum_{a \le k} r_{ka} (\cos\varphi_a, \sin\varphi_a)\f$ and
/// \f[ M_{ij}(q) = \sum_{a\ge i,\,b\ge j} P_{ab}\cos(\varphi_a-\varphi_b)
///     + \sum_{k\ge\max(i,j)} I_k + \delta_{ij} J_i,
///     \qquad P_{ab} = \sum_{k\ge\max(a,b)} m_k r_{ka} r_{kb}, \f]
/// with \f$J_i\f$ the armature (reflected rotor inertia) of joint i. Writing \f$\varphi = Lq\f$
/// (L lower-triangular ones) and \f$\omega = L\dot q\f$, the Christoffel matrix is
/// \f$C = L^\top C_\varphi L\f$ with \f$(C_\varphi)_{ab} =
/// P_{ab}\sin(\varphi_a-\varphi_b)\,\omega_b\f$, so \f$\dot M - 2C\f$ is skew-symmetric; gravity is
/// \f$g = L^\top \partial V/\partial\varphi\f$ with \f$V = -\lVert g\rVert \sum_a \rho_a\,\hat
/// g\cdot(\cos\varphi_a,\sin\varphi_a)\f$ and \f$\rho_a = \sum_{k\ge a} m_k r_{ka}\f$ (base joint
/// at the origin, V = 0 there).
///
/// A payload (PlanarArmParams::payload) is fixed to the tip of the last link; its end-effector
/// frame has x along the last link (outwards), y in the plane 90° counter-clockwise from x and z
/// normal to the plane, along the joint axes. It becomes part of link n: with the payload's mass
/// m, centre \f$(l_n + x_p, 0, z_p)\f$ and inertia \f$I_{p,zz}\f$ about it, link n's mass, centre
/// and inertia are replaced by those of the union (payload.hpp's combine(), exactly):
/// \f[ m_n' = m_n + m,\quad l_{c,n}' = \frac{m_n l_{c,n} + m(l_n + x_p)}{m_n'},\quad
///     I_n' = I_n + m_n(l_{c,n} - l_{c,n}')^2 + I_{p,zz} + m(l_n + x_p - l_{c,n}')^2. \f]
/// The model keeps every centre of mass on its link's line, so the offset's y must be 0; z (out
/// of the plane) and the other inertia components do not enter the planar dynamics.
///
/// Usage:
/// \code
///   robosmc::PlanarArmParams p;            // two uniform 1 m, 1 kg links, gravity along -y
///   p.lengths = robosmc::Vector{{1.0, 0.8}};
///   p.masses = robosmc::Vector{{2.0, 1.5}};
///   robosmc::PlanarArm arm(p);             // throws std::invalid_argument on bad parameters
///   arm.mass_matrix(q, M);                 // real-time safe
/// \endcode

#include <Eigen/Core>
#include <memory>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/model/payload.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

/// Parameters of a PlanarArm; the number of links n is `lengths.size()`. An empty optional vector
/// means its default.
struct PlanarArmParams {
  Vector lengths = Vector::Ones(2);  ///< l_k, link lengths [m]; sets n
  Vector masses = Vector::Ones(2);   ///< m_k, link masses [kg]
  Vector com = Vector();             ///< l_c,k, joint-to-COM distance [m]; default l_k/2
  Vector inertia = Vector();         ///< I_k, inertia about the COM [kg·m²]; default m_k l_k²/12
  Vector armature = Vector();        ///< J_i, rotor inertia added to M_ii [kg·m²]; default 0
  double gravity = 9.81;             ///< gravity magnitude [m/s²]; 0 for a horizontal arm
  /// Direction of gravity in the arm's plane [-], normalised by the model; the default −y puts the
  /// arm in a vertical plane with q = 0 horizontal.
  Eigen::Vector2d gravity_direction = Eigen::Vector2d(0.0, -1.0);
  Vector viscous_friction = Vector();  ///< F_v per joint [N·m·s/rad]; default 0
  Vector coulomb_friction = Vector();  ///< F_c per joint [N·m]; default 0
  Vector q_min = Vector();             ///< lower joint limits [rad]; default −inf
  Vector q_max = Vector();             ///< upper joint limits [rad]; default +inf
  Vector torque_limit = Vector();      ///< |τ_i| bound [N·m], +inf allowed; default +inf
  std::string model_name;              ///< what name() says; default "planar_arm(n)"
  /// A rigid body at the tip of the last link (see the file comment); default none (mass 0).
  Payload payload;

  /// n uniform rods of the same length [m] and mass [kg].
  static PlanarArmParams uniform(Eigen::Index n, double length = 1.0, double mass = 1.0);

  /// Checks sizes, signs and finiteness; the message names the field, the index and the rule.
  /// Also requires \f$I_k + m_k l_{c,k}^2 + J_k > 0\f$ for every link, which makes M positive
  /// definite at every q, and a valid payload (Payload::validate) whose offset has y = 0. Not
  /// real-time safe (may allocate the message).
  MaybeError validate() const;
};

/// Planar n-link revolute arm (see the file comment for the closed forms). Queries are real-time
/// safe: all workspace is allocated by the constructor.
class PlanarArm final : public RobotModel {
 public:
  /// Validates, adds the payload to the last link and precomputes P and ρ. Throws
  /// std::invalid_argument with validate()'s message.
  explicit PlanarArm(const PlanarArmParams& params);

  std::string name() const override;  ///< params.model_name, or "planar_arm(n)"
  std::unique_ptr<RobotModel> clone() const override;
  const PlanarArmParams& params() const noexcept { return params_; }
  /// The links' masses m_k [kg], centres l_c,k [m] and inertias I_k [kg·m²] the dynamics use: the
  /// parameters' with their defaults filled in and the payload in the last link.
  const Vector& link_masses() const noexcept { return masses_; }
  const Vector& link_com() const noexcept { return lc_; }
  const Vector& link_inertia() const noexcept { return inertia_; }

  void mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) override;
  void coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) override;
  void gravity(const Vector& q, Eigen::Ref<Vector> g) override;
  /// \f$h_i = \sum_{a\ge i}\big[\sum_b P_{ab}\sin(\varphi_a-\varphi_b)\,\omega_b^2
  ///   + \partial V/\partial\varphi_a\big]\f$, O(n²) without forming C.
  void bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) override;
  double potential_energy(const Vector& q) override;
  /// For up to 3 links M(q) and the bias in one pass (one sin and cos per angle, fixed-size
  /// arrays), then RobotModel's small Cholesky: the same operations as the generic
  /// mass_matrix + bias + friction + solve, so the same numbers bit for bit, at about half the cost.
  void forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                        Eigen::Ref<Vector> qddot) override;

  bool has_end_effector() const noexcept override { return true; }
  /// Tip of the last link, \f$(\sum_a l_a\cos\varphi_a, \sum_a l_a\sin\varphi_a, 0)\f$ [m].
  Eigen::Vector3d end_effector_position(const Vector& q) override;

 private:
  void angles(const Vector& q);                  // phi_, cos_, sin_
  double dV_dphi(Eigen::Index a) const;          // ∂V/∂φ_a at the cached angles
  static void suffix_sum(Eigen::Ref<Matrix> X);  // X_ij <- Σ_{a≥i, b≥j} X_ab (i.e. Lᵀ X L)
  template <int N>
  void small_forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                              Eigen::Ref<Vector> qddot) const noexcept;

  PlanarArmParams params_;
  Eigen::Index n_;
  Vector masses_, lc_, inertia_, armature_;
  Matrix P_;    // P_ab = Σ_{k≥max(a,b)} m_k r_ka r_kb [kg·m²]
  Vector rho_;  // ρ_a = Σ_{k≥a} m_k r_ka [kg·m]
  Eigen::Vector2d ghat_;
  // workspace; the angles are those of angles_q_ once angles_valid_ (the mass matrix and the
  // bias of one forward-dynamics evaluation share them)
  Vector phi_, cos_, sin_, omega_, y_;
  Vector angles_q_;
  bool angles_valid_ = false;
};

}  // namespace robosmc
