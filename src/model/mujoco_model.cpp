#include "robosmc/model/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace robosmc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// mj_loadXML keeps the last parsed model in a global; MuJoCo 2.2.2 locks it itself (xml_api.cc),
// this lock keeps loads one at a time whatever MuJoCo build is linked
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

std::string joint_name(const mjModel* m, int j) {
  const char* name = mj_id2name(m, mjOBJ_JOINT, j);
  return name && *name ? "'" + std::string(name) + "'" : "#" + std::to_string(j);
}

const char* joint_type(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    case mjJNT_HINGE:
      return "hinge";
  }
  return "unknown";
}

using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// the rotation of a MuJoCo quaternion (w, x, y, z), as mj_kinematics applies it
Eigen::Matrix3d rotation(const mjtNum* quat) {
  RowMatrix3 r;
  mju_quat2Mat(r.data(), quat);
  return r;
}

// the compiler's test for a frame equal to its body's (user_model.cc, IsNullPose)
bool null_pose(const mjtNum* pos, const mjtNum* quat) {
  return pos[0] == 0 && pos[1] == 0 && pos[2] == 0 && quat[0] == 1 && quat[1] == 0 &&
         quat[2] == 0 && quat[3] == 0;
}

}  // namespace

std::unique_ptr<MujocoModel> MujocoModel::load(const std::string& path,
                                               const MujocoModelOptions& options) {
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(load_mutex());
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  }
  if (!m) {
    // MuJoCo's text spans lines ("XML parse error 3:\nError=..."): one line for the CLI
    std::string text = *error ? std::string(error) : std::string("unknown MuJoCo error");
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ') text.pop_back();
    throw std::runtime_error("cannot load robot model '" + path + "': " + text);
  }
  // hinge and slide joints only: one coordinate per degree of freedom
  auto reject = [&](const std::string& why) {
    mj_deleteModel(m);
    throw std::runtime_error("robot model '" + path + "': " + why);
  };
  if (m->nv == 0) reject("has no joints (nv = 0)");
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      reject("joint " + joint_name(m, j) + " is a " + joint_type(m->jnt_type[j]) +
             " joint; only hinge and slide joints are supported (nq = " + std::to_string(m->nq) +
             ", nv = " + std::to_string(m->nv) + ")");
  if (m->nq != m->nv) reject("nq = " + std::to_string(m->nq) + " != nv = " + std::to_string(m->nv));
  if (!options.ee_body.empty() && mj_name2id(m, mjOBJ_BODY, options.ee_body.c_str()) < 0)
    reject("no body named '" + options.ee_body + "' for the end effector");
  return std::unique_ptr<MujocoModel>(new MujocoModel(m, path, options));
}

MujocoModel::MujocoModel(mjModel* model, std::string path, const MujocoModelOptions& options)
    : model_(model), path_(std::move(path)), options_(options) {
  const mjModel* m = model_;
  data_ = mj_makeData(m);
  scratch_ = mj_makeData(m);
  if (!data_ || !scratch_) {
    if (data_) mj_deleteData(data_);
    if (scratch_) mj_deleteData(scratch_);
    mj_deleteModel(model_);
    throw std::runtime_error("robot model '" + path_ + "': mj_makeData failed");
  }
  const int n = m->nv;
  init_dof(n);
  // a value the setters reject (a negative damping, say): free what the destructor would, as it
  // does not run for a constructor that throws
  auto check = [&](MaybeError err) {
    if (!err) return;
    mj_deleteData(scratch_);
    mj_deleteData(data_);
    mj_deleteModel(model_);
    throw std::runtime_error("robot model '" + path_ + "': " + err->message);
  };

  // friction: viscous = dof_damping, Coulomb = dof_frictionloss
  Vector viscous(n), coulomb(n);
  for (int i = 0; i < n; ++i) {
    viscous[i] = m->dof_damping[i];
    coulomb[i] = m->dof_frictionloss[i];
  }
  check(set_friction(viscous, coulomb));

  // joint limits from jnt_range where jnt_limited (hinge/slide: qposadr = dofadr)
  Vector q_min = Vector::Constant(n, -kInf), q_max = Vector::Constant(n, kInf);
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_limited[j]) {
      q_min[m->jnt_dofadr[j]] = m->jnt_range[2 * j];
      q_max[m->jnt_dofadr[j]] = m->jnt_range[2 * j + 1];
    }
  check(set_joint_limits(q_min, q_max));

  // torque limits from the limited actuators that drive a single joint; their forces add up
  Vector tau_max = Vector::Zero(n);
  Eigen::VectorXi limited = Eigen::VectorXi::Zero(n), unlimited = Eigen::VectorXi::Zero(n);
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    double limit = kInf;
    if (m->actuator_ctrllimited[a])
      limit = std::max(std::abs(m->actuator_ctrlrange[2 * a]),
                       std::abs(m->actuator_ctrlrange[2 * a + 1])) *
              std::abs(m->actuator_gear[6 * a]);
    if (m->actuator_forcelimited[a])
      limit = std::min(limit, std::max(std::abs(m->actuator_forcerange[2 * a]),
                                       std::abs(m->actuator_forcerange[2 * a + 1])));
    if (std::isfinite(limit) && limit > 0.0) {
      tau_max[dof] += limit;
      ++limited[dof];
    } else {
      ++unlimited[dof];
    }
  }
  for (int i = 0; i < n; ++i)
    if (limited[i] == 0 || unlimited[i] > 0) tau_max[i] = kInf;
  check(set_torque_limit(tau_max));

  ee_site_ = options_.ee_site.empty() ? -1 : mj_name2id(m, mjOBJ_SITE, options_.ee_site.c_str());
  if (ee_site_ < 0 && !options_.ee_body.empty())
    ee_body_ = mj_name2id(m, mjOBJ_BODY, options_.ee_body.c_str());

  full_m_ = Matrix::Zero(n, n);
  v_ = hp_ = hm_ = Vector::Zero(n);
  scratch_q_ = Vector::Zero(n);
}

MujocoModel::~MujocoModel() {
  mj_deleteData(scratch_);
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

std::string MujocoModel::name() const {
  return std::string(model_->names);
}

std::unique_ptr<RobotModel> MujocoModel::clone() const {
  mjModel* copy = mj_copyModel(nullptr, model_);
  if (!copy) throw std::runtime_error("robot model '" + path_ + "': mj_copyModel failed");
  std::unique_ptr<MujocoModel> c(new MujocoModel(copy, path_, options_));
  // keep what the caller may have changed since loading (valid values: they are this model's)
  (void)c->set_friction(viscous_friction(), coulomb_friction());
  (void)c->set_joint_limits(q_min(), q_max());
  (void)c->set_torque_limit(torque_limit());
  return c;
}

void MujocoModel::set_kinematics(const Vector& q) {
  // the same qpos bit for bit gives the same kinematics: keep them
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(model_->nq);
  if (kinematics_valid_ && std::memcmp(q.data(), scratch_q_.data(), bytes) == 0) return;
  std::copy(q.data(), q.data() + model_->nq, scratch_->qpos);
  std::copy(q.data(), q.data() + model_->nq, scratch_q_.data());
  mj_kinematics(model_, scratch_);
  kinematics_valid_ = true;
  com_valid_ = false;
}

void MujocoModel::set_position(const Vector& q) {
  set_kinematics(q);
  if (com_valid_) return;
  mj_comPos(model_, scratch_);
  com_valid_ = true;
}

void MujocoModel::rne(const Vector& qdot, Eigen::Ref<Vector> h) {
  // q̇ = 0 gives cvel = 0 and cdof_dot = 0 at every q: mj_comVel is needed once, not per query
  // (its ±0 differ at most in the sign of zeros, which mj_rne only adds to other terms)
  const bool at_rest = (qdot.array() == 0.0).all();
  std::copy(qdot.data(), qdot.data() + model_->nv, scratch_->qvel);
  if (!(at_rest && zero_velocity_)) mj_comVel(model_, scratch_);
  zero_velocity_ = at_rest;
  // flg_acc = 0: h = C(q, q̇) q̇ + g(q), MuJoCo's qfrc_bias
  mj_rne(model_, scratch_, 0, scratch_->qfrc_bias);
  std::copy(scratch_->qfrc_bias, scratch_->qfrc_bias + model_->nv, h.data());
}

void MujocoModel::mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) {
  set_position(q);
  // composite rigid body: sparse qM (with armature), expanded to the dense matrix
  mj_crb(model_, scratch_);
  mj_fullM(model_, full_m_.data(), scratch_->qM);
  M = full_m_;
}

void MujocoModel::bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) {
  set_position(q);
  rne(qdot, h);
}

void MujocoModel::gravity(const Vector& q, Eigen::Ref<Vector> g) {
  set_position(q);
  v_.setZero();
  rne(v_, g);
}

void MujocoModel::coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) {
  set_position(q);
  // column j = B(e_j, q̇) with B(u, v) = (h(v + u) − h(v − u)) / 4 the polarised quadratic form;
  // u = s e_j with s ~ |q̇| keeps both terms of the same size
  const double s = std::max(1.0, qdot.lpNorm<Eigen::Infinity>());
  for (Eigen::Index j = 0; j < dof(); ++j) {
    v_ = qdot;
    v_[j] += s;
    rne(v_, hp_);
    v_[j] -= 2.0 * s;
    rne(v_, hm_);
    C.col(j) = (0.25 / s) * (hp_ - hm_);
  }
}

double MujocoModel::potential_energy(const Vector& q) {
  set_kinematics(q);
  if (model_->opt.disableflags & mjDSBL_GRAVITY) return 0.0;
  // V = −Σ_b m_b g·x_b over the bodies' centres of mass (world origin as reference)
  const mjtNum* gvec = model_->opt.gravity;
  double v = 0.0;
  for (int b = 1; b < model_->nbody; ++b) {
    const mjtNum* x = scratch_->xipos + 3 * b;
    v -= model_->body_mass[b] * (gvec[0] * x[0] + gvec[1] * x[1] + gvec[2] * x[2]);
  }
  return v;
}

MaybeError MujocoModel::attach_payload(const Payload& payload) {
  if (auto err = payload.validate()) return err;
  if (payload.empty()) return std::nullopt;
  mjModel* m = model_;
  // the body, and the payload's frame in it: the site's pose, or the body frame itself
  int body = -1;
  Eigen::Vector3d frame_pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d frame_rot = Eigen::Matrix3d::Identity();
  if (ee_site_ >= 0) {
    body = m->site_bodyid[ee_site_];
    frame_pos = Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * ee_site_);
    frame_rot = rotation(m->site_quat + 4 * ee_site_);
  } else if (ee_body_ >= 0) {
    body = ee_body_;
  } else {
    return Error{"payload_mass = " + format_number(payload.mass) +
                 " needs an end effector: the model has no site '" + options_.ee_site +
                 "' and no ee_body is given"};
  }
  if (body == 0)
    return Error{"payload_mass = " + format_number(payload.mass) +
                 ": the end effector is on the world body, where a payload does not move"};
  mjData* d = mj_makeData(m);
  if (!d) return Error{"attach_payload: mj_makeData failed"};

  // both bodies in the body frame: the existing one's principal inertia rotated out of body_iquat
  MassProperties own;
  own.mass = m->body_mass[body];
  own.com = Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * body);
  const Eigen::Matrix3d r_own = rotation(m->body_iquat + 4 * body);
  own.inertia = r_own * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * body).asDiagonal() *
                r_own.transpose();
  MassProperties load;
  load.mass = payload.mass;
  load.com = frame_pos + frame_rot * payload.offset;
  load.inertia = frame_rot * payload.inertia * frame_rot.transpose();
  const MassProperties sum = combine(own, load);

  // principal axes again: eigenvectors as a right-handed rotation, eigenvalues as body_inertia
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sum.inertia);
  RowMatrix3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) *= -1.0;
  m->body_mass[body] = sum.mass;
  Eigen::Map<Eigen::Vector3d>(m->body_ipos + 3 * body) = sum.com;
  Eigen::Map<Eigen::Vector3d>(m->body_inertia + 3 * body) = eig.eigenvalues().cwiseMax(0.0);
  mju_mat2Quat(m->body_iquat + 4 * body, axes.data());
  mju_normalize4(m->body_iquat + 4 * body);

  // the compiler's flags: a moved inertial frame is no longer the body frame, so the body is
  // not simple (diagonal M from dof_M0) any more
  m->body_sameframe[body] = null_pose(m->body_ipos + 3 * body, m->body_iquat + 4 * body);
  if (!m->body_sameframe[body]) m->body_simple[body] = 0;
  int simple = 0;
  for (int i = m->nv - 1; i >= 0; --i)
    m->dof_simplenum[i] = m->body_simple[m->dof_bodyid[i]] ? ++simple : (simple = 0);

  // subtree masses, dof_M0, inverse weights, actuator_acc0, stat: as compiled
  mj_setConst(m, d);
  mj_deleteData(d);
  kinematics_valid_ = com_valid_ = false;
  return std::nullopt;
}

Eigen::Vector3d MujocoModel::end_effector_position(const Vector& q) {
  if (!has_end_effector())
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  set_kinematics(q);
  return end_effector_position_in(scratch_);
}

Eigen::Vector3d MujocoModel::end_effector_position_in(const mjData_* data) const noexcept {
  if (!has_end_effector())
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const mjtNum* x = ee_site_ >= 0 ? data->site_xpos + 3 * ee_site_ : data->xpos + 3 * ee_body_;
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

}  // namespace robosmc
