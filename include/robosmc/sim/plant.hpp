#pragma once
/// \file
/// Plants: the simulated robot, integrated between control samples with the torque held (ZOH).
///
/// - AnalyticPlant integrates an analytic RobotModel with classic RK4 at h/k (k substeps).
/// - MujocoPlant steps a MuJoCo model with MuJoCo's own integrator (the model file's choice)
///   at timestep h/k.
/// Both evaluate the external perturbations (torque disturbances and acceleration-level
/// perturbations) at every integrator stage / step.

#include <memory>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

class MujocoModel;
}  // namespace robosmc
struct mjData_;
namespace robosmc {

/// What acts on the plant besides the commanded torque.
class ExternalInput {
 public:
  virtual ~ExternalInput() = default;
  /// Adds the torque disturbance [N·m] to `torque` and the acceleration perturbation [rad/s²] to
  /// `acceleration` at time t and state x. Both arrive zeroed.
  virtual void evaluate(double t, const JointState& x, Eigen::Ref<Vector> torque,
                        Eigen::Ref<Vector> acceleration) const noexcept = 0;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual RobotModel& model() noexcept = 0;
  Eigen::Index dof() noexcept { return model().dof(); }
  /// "rk4" or MuJoCo's integrator name, for reports.
  virtual std::string integrator() const = 0;

  /// Sets the control sample time h and the number of integrator steps per sample k (> 0).
  /// Not real-time safe.
  virtual MaybeError set_timing(double sample_time, int substeps) = 0;
  /// Substeps used when a scenario gives none.
  virtual int default_substeps(double sample_time) const = 0;

  virtual void reset(const JointState& x0) = 0;
  virtual const JointState& state() const noexcept = 0;
  /// Integrates from t over one sample with `tau` held. No allocation.
  virtual void advance(double t, const Vector& tau, const ExternalInput& external) noexcept = 0;
  /// The true acceleration q̈ at time t in the current state under `tau` and the perturbations.
  /// No allocation.
  virtual void acceleration(double t, const Vector& tau, const ExternalInput& external,
                            Eigen::Ref<Vector> qddot) noexcept = 0;
};

/// RK4 on q̈ = M⁻¹(τ + d − C q̇ − g − friction) + a.
class AnalyticPlant final : public Plant {
 public:
  explicit AnalyticPlant(std::unique_ptr<RobotModel> model);
  RobotModel& model() noexcept override { return *model_; }
  std::string integrator() const override { return "rk4"; }
  MaybeError set_timing(double sample_time, int substeps) override;
  int default_substeps(double) const override { return 10; }
  void reset(const JointState& x0) override;
  const JointState& state() const noexcept override { return x_; }
  void advance(double t, const Vector& tau, const ExternalInput& external) noexcept override;
  void acceleration(double t, const Vector& tau, const ExternalInput& external,
                    Eigen::Ref<Vector> qddot) noexcept override {
    derivative(t, x_, tau, external, qddot);
  }

 private:
  void derivative(double t, const JointState& x, const Vector& tau, const ExternalInput& external,
                  Eigen::Ref<Vector> qddot) noexcept;
  std::unique_ptr<RobotModel> model_;
  double dt_ = 0.0;
  int substeps_ = 1;
  JointState x_, stage_;
  Vector k1q_, k2q_, k3q_, k4q_, k1v_, k2v_, k3v_, k4v_;
  Vector torque_, accel_;
};

/// MuJoCo's mj_step with the command and disturbance applied as qfrc_applied (generalized forces,
/// so actuator ctrlrange is not used: the simulator saturates with the model's torque limits), and
/// the acceleration perturbation as M(q)·a. Joint damping and frictionloss act as in MuJoCo.
class MujocoPlant final : public Plant {
 public:
  explicit MujocoPlant(std::unique_ptr<MujocoModel> model);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;
  RobotModel& model() noexcept override;
  std::string integrator() const override;
  MaybeError set_timing(double sample_time, int substeps) override;
  int default_substeps(double sample_time) const override;
  void reset(const JointState& x0) override;
  const JointState& state() const noexcept override { return x_; }
  void advance(double t, const Vector& tau, const ExternalInput& external) noexcept override;
  /// mj_forward on the simulated state with the torque applied (qacc); leaves qpos, qvel alone.
  void acceleration(double t, const Vector& tau, const ExternalInput& external,
                    Eigen::Ref<Vector> qddot) noexcept override;

 private:
  /// qfrc_applied = τ + d(t, x) + M(q) a(t, x) for the current state.
  void apply(double t, const Vector& tau, const ExternalInput& external) noexcept;
  std::unique_ptr<MujocoModel> model_;
  double file_timestep_ = 0.0;  // the model file's own timestep [s]
  mjData_* data_ = nullptr;     // the simulated state (the model's own mjData serves queries)
  int substeps_ = 1;
  JointState x_;
  Vector torque_, accel_, m_accel_;
};

}  // namespace robosmc
