#pragma once
/// \file
/// A RobotModel backed by a MuJoCo model loaded from MJCF or URDF.
///
/// Every joint must be a hinge or a slide (nq = nv = dof()); joint i of the model is coordinate i.
/// The queries map to MuJoCo's smooth dynamics at the given q (and q̇):
/// - \f$M(q)\f$: `mj_kinematics`, `mj_comPos`, `mj_crb`, `mj_fullM` (includes `dof_armature`);
/// - \f$h(q,\dot q) = C\dot q + g\f$: `mj_comVel` then `mj_rne(flg_acc = 0)`, i.e. `qfrc_bias`;
/// - \f$g(q) = h(q, 0)\f$;
/// - \f$C(q,\dot q)\f$: \f$C\dot q = h(q,\dot q) - g(q)\f$ is quadratic in \f$\dot q\f$, with the
///   symmetric bilinear form \f$B(u,v) = \tfrac14\big(h(q,u+v) - h(q,u-v)\big)\f$ (gravity
///   cancels), \f$B(u,v)_i = \sum_{jk}\Gamma_{ijk}u_jv_k\f$ with the Christoffel symbols
///   \f$\Gamma\f$; hence column j of the Christoffel matrix is \f$C_{:,j} = B(e_j, \dot q)\f$ (2n
///   RNE passes);
/// - \f$V(q) = -\sum_b m_b\,\mathbf g\cdot x_b\f$ over bodies (`body_mass`, `xipos`), world origin
///   as reference, so that \f$g = \partial V/\partial q\f$;
/// - friction: \f$F_v\f$ = `dof_damping`, \f$F_c\f$ = `dof_frictionloss`;
/// - joint limits: `jnt_range` where `jnt_limited`, else ±inf;
/// - torque limits: per joint, the sum over the actuators that drive only that joint
///   (`mjTRN_JOINT`) of `max|ctrlrange|·|gear|` (when ctrllimited) and/or `max|forcerange|` (when
///   forcelimited, the smaller of the two); +inf when a joint has no limited actuator.
/// Not represented: joint springs (`stiffness`), tendons, contacts and equality constraints.
///
/// A payload (attach_payload) is added to the end-effector body in the mjModel itself, so the
/// queries and a MujocoPlant stepping mj_data() see the same robot.
///
/// The queries run on a private mjData; mj_data() is a second mjData the caller owns the state of
/// (a simulator steps it), never touched by the queries.
///
/// \code
///   auto panda = robosmc::MujocoModel::load("robots/panda_arm_torque.xml");  // throws on error
///   panda->mass_matrix(q, M);                                                // real-time safe
/// \endcode

#include <memory>
#include <string>

#include "robosmc/model/payload.hpp"
#include "robosmc/model/robot_model.hpp"

struct mjModel_;
struct mjData_;

namespace robosmc {

struct MujocoModelOptions {
  /// Site whose position is the end effector; when the model has no such site, `ee_body` is used.
  std::string ee_site = "ee";
  /// Body whose origin is the end effector when `ee_site` is absent; empty: no fallback.
  std::string ee_body = "";
};

class MujocoModel final : public RobotModel {
 public:
  /// Loads an MJCF or URDF file with mj_loadXML. Not real-time safe. Throws std::runtime_error
  /// naming the file and MuJoCo's error text when the file is missing or does not compile, or when
  /// a joint is not a hinge or slide; throws when a named ee_body does not exist. May be called
  /// from several threads at once (the loads take turns; tests/model/thread_safety_test.cpp).
  static std::unique_ptr<MujocoModel> load(const std::string& path,
                                           const MujocoModelOptions& options = {});
  ~MujocoModel() override;
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  std::string name() const override;  ///< the MJCF model name
  /// Copies the mjModel (mj_copyModel), makes new mjData, keeps friction and limits as set.
  std::unique_ptr<RobotModel> clone() const override;
  const std::string& path() const noexcept { return path_; }

  void mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) override;
  void coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) override;
  void gravity(const Vector& q, Eigen::Ref<Vector> g) override;
  void bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) override;
  double potential_energy(const Vector& q) override;

  bool has_end_effector() const noexcept override { return ee_site_ >= 0 || ee_body_ >= 0; }
  /// `site_xpos` of the end-effector site (or `xpos` of the body) after mj_kinematics [m].
  Eigen::Vector3d end_effector_position(const Vector& q) override;
  /// The same position read from `data`, whose kinematics are current (e.g. after mj_forward):
  /// how a plant gets it from its own step for free. NaN without an end effector.
  Eigen::Vector3d end_effector_position_in(const mjData_* data) const noexcept;

  /// Fixes a rigid payload to the end effector: the body of the `ee_site` (the payload's offset
  /// and inertia are in the site's frame) or the `ee_body` (in the body's frame) gets the union's
  /// mass, centre of mass and inertia (payload.hpp's combine(), in the body frame). MuJoCo keeps
  /// a body's inertia principal (`body_inertia` in the frame `body_iquat`), so the full 3×3 sum
  /// is diagonalised again; `body_sameframe`, `body_simple` and `dof_simplenum` follow as the
  /// compiler sets them, and mj_setConst recomputes what depends on the masses (subtree masses,
  /// `dof_M0`, inverse weights, `actuator_acc0`, `stat`). The result equals the model whose file
  /// has the payload as a body fixed at the site. An empty payload (mass 0) changes nothing, bit
  /// for bit; each call adds one more. On error nothing changes: an invalid payload
  /// (Payload::validate), no end effector, or an end effector on the world body. Not real-time
  /// safe; call it before simulating (mj_data() is not reset).
  MaybeError attach_payload(const Payload& payload);

  /// The compiled model, for a MuJoCo plant (timestep, integrator, actuators, keyframes). The
  /// queries keep the kinematics of the last q: change no kinematic or inertial parameter here
  /// (a payload: attach_payload).
  const mjModel_* mj_model() const noexcept { return model_; }
  mjModel_* mj_model() noexcept { return model_; }
  /// Simulation data owned by this object for a plant to step; the queries never touch it.
  mjData_* mj_data() noexcept { return data_; }
  const mjData_* mj_data() const noexcept { return data_; }

 private:
  MujocoModel(mjModel_* model, std::string path, const MujocoModelOptions& options);
  void set_position(const Vector& q);                  // qpos, mj_kinematics, mj_comPos on scratch_
  void set_kinematics(const Vector& q);                // qpos, mj_kinematics on scratch_
  void rne(const Vector& qdot, Eigen::Ref<Vector> h);  // qvel, mj_comVel, mj_rne on scratch_

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;     // for the caller (simulation)
  mjData_* scratch_ = nullptr;  // for the queries
  std::string path_;
  MujocoModelOptions options_;
  int ee_site_ = -1;
  int ee_body_ = -1;
  // what scratch_ holds: kinematics (and mj_comPos) at scratch_q_, and whether its velocity
  // quantities are those of q̇ = 0 (zero at any q), so that a query repeated at the same q (the
  // mass matrix then the bias of computed torque) or at rest (gravity) skips the recomputation
  Vector scratch_q_;
  bool kinematics_valid_ = false, com_valid_ = false, zero_velocity_ = false;
  // workspace
  Matrix full_m_;  // row-major copy from mj_fullM (symmetric, so read as column-major)
  Vector v_, hp_, hm_;
};

}  // namespace robosmc
