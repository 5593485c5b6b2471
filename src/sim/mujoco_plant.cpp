#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>

#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/sim/plant.hpp"

namespace robosmc {

MujocoPlant::MujocoPlant(std::unique_ptr<MujocoModel> model) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("MujocoPlant needs a model");
  const Eigen::Index n = model_->dof();
  x_ = JointState(n);
  torque_ = Vector::Zero(n);
  accel_ = Vector::Zero(n);
  m_accel_ = Vector::Zero(n);
  file_timestep_ = model_->mj_model()->opt.timestep;
  // the plant steps its own mjData, so model queries never disturb the simulated state
  data_ = mj_makeData(model_->mj_model());
  if (!data_) throw std::runtime_error("MuJoCo could not allocate mjData for " + model_->path());
}

MujocoPlant::~MujocoPlant() { mj_deleteData(data_); }

RobotModel& MujocoPlant::model() noexcept { return *model_; }

std::string MujocoPlant::integrator() const {
  switch (model_->mj_model()->opt.integrator) {
    case mjINT_EULER: return "mujoco_euler";
    case mjINT_RK4: return "mujoco_rk4";
    case mjINT_IMPLICIT: return "mujoco_implicit";
  }
  return "mujoco";
}

int MujocoPlant::default_substeps(double sample_time) const {
  // keep the model file's own timestep as closely as a whole number of steps allows
  return std::max(1, static_cast<int>(std::lround(sample_time / file_timestep_)));
}

MaybeError MujocoPlant::set_timing(double sample_time, int substeps) {
  if (auto err = require_positive("sample_time", sample_time)) return err;
  if (substeps < 1) return Error{"substeps = " + std::to_string(substeps) + " must be >= 1"};
  substeps_ = substeps;
  model_->mj_model()->opt.timestep = sample_time / substeps;
  return std::nullopt;
}

void MujocoPlant::reset(const JointState& x0) {
  mjModel* m = model_->mj_model();
  mjData* d = data_;
  mj_resetData(m, d);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = x0.q[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = x0.qdot[i];
  mj_forward(m, d);
  x_ = x0;
}

void MujocoPlant::apply(double t, const Vector& tau, const ExternalInput& external) noexcept {
  mjModel* m = model_->mj_model();
  mjData* d = data_;
  torque_.setZero();
  accel_.setZero();
  external.evaluate(t, x_, torque_, accel_);
  torque_ += tau;
  if (accel_.squaredNorm() != 0.0) {
    // M(q)·a at the current state: refresh the position-dependent quantities first
    mj_fwdPosition(m, d);
    mj_mulM(m, d, m_accel_.data(), accel_.data());
    torque_ += m_accel_;
  }
  for (Eigen::Index i = 0; i < x_.dof(); ++i) d->qfrc_applied[i] = torque_[i];
}

void MujocoPlant::advance(double t, const Vector& tau, const ExternalInput& external) noexcept {
  mjModel* m = model_->mj_model();
  mjData* d = data_;
  const double h = m->opt.timestep;
  const bool split = m->opt.integrator == mjINT_EULER || m->opt.integrator == mjINT_RK4;
  for (int s = 0; s < substeps_; ++s) {
    apply(t + s * h, tau, external);
    if (!split) {
      mj_step(m, d);
    } else {
      // mj_step's parts, so that the end effector of the step's start is read off its own
      // kinematics instead of a second mj_kinematics (tests/sim/mujoco_plant_test.cpp: the same
      // states bit for bit as mj_step)
      mj_checkPos(m, d);
      mj_checkVel(m, d);
      mj_forward(m, d);
      mj_checkAcc(m, d);
      if (mjENABLED(mjENBL_FWDINV)) mj_compareFwdInv(m, d);
      if (s == 0 && model_->has_end_effector())
        step_start_ee_ = model_->end_effector_position_in(d);
      if (m->opt.integrator == mjINT_RK4)
        mj_RungeKutta(m, d, 4);
      else
        mj_Euler(m, d);
    }
    for (Eigen::Index i = 0; i < x_.dof(); ++i) {
      x_.q[i] = d->qpos[i];
      x_.qdot[i] = d->qvel[i];
    }
  }
}

bool MujocoPlant::end_effector_from_step() const noexcept {
  const int integrator = model_->mj_model()->opt.integrator;
  return model_->has_end_effector() && (integrator == mjINT_EULER || integrator == mjINT_RK4);
}

void MujocoPlant::acceleration(double t, const Vector& tau, const ExternalInput& external,
                               Eigen::Ref<Vector> qddot) noexcept {
  apply(t, tau, external);
  mj_forward(model_->mj_model(), data_);
  for (Eigen::Index i = 0; i < x_.dof(); ++i) qddot[i] = data_->qacc[i];
}

}  // namespace robosmc
