#pragma once
/// \file
/// Plants: the simulated robot, integrated between control samples with the torque held (ZOH).
///
/// - AnalyticPlant integrates an analytic RobotModel with classic RK4 at h/k (k substeps), or
///   with Dormand–Prince 5(4) under error control, Coulomb friction's switches located as events
///   and a joint that stops against its static friction held (stick–slip).
/// - MujocoPlant steps a MuJoCo model with MuJoCo's own integrator (the model file's choice)
///   at timestep h/k.
/// Both evaluate the external perturbations (torque disturbances and acceleration-level
/// perturbations) at every integrator stage / step.

#include <limits>
#include <memory>
#include <string>
#include <vector>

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

/// What a plant's integrator has done since reset() (an error-controlled one; zeros otherwise).
struct IntegratorCounts {
  long steps = 0;        ///< accepted steps
  long rejected = 0;     ///< steps rejected by the error test
  long evaluations = 0;  ///< derivative evaluations
  long events = 0;       ///< friction events located (a stop, a reversal, a breakaway)
  long forced = 0;       ///< steps accepted at the shortest step with the error test failed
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
  virtual IntegratorCounts integrator_counts() const noexcept { return {}; }
  /// True when advance() computes the end-effector position of the state it starts from on the
  /// way (MuJoCo's step computes the kinematics anyway), so the caller need not: then
  /// step_start_end_effector() holds it [m] after each advance().
  virtual bool end_effector_from_step() const noexcept { return false; }
  virtual Eigen::Vector3d step_start_end_effector() const noexcept {
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
};

/// How an AnalyticPlant integrates between samples.
struct AnalyticIntegrator {
  enum class Type {
    rk4,    ///< classic RK4 at h/k; friction's sign(q̇) evaluated at every stage as it falls
    dopri5  ///< Dormand–Prince 5(4), error-controlled, with friction events (see AnalyticPlant)
  };
  Type type = Type::rk4;  ///< a plant built in code starts as rk4; a scenario's default is dopri5
  /// dopri5: the error allowed per step, relative and absolute alike: |err_i| <= tol (1 + |y_i|)
  /// in the RMS over q and q̇ (Hairer, Nørsett & Wanner, Solving ODEs I, II.4). In (0, 1e-3].
  double tolerance = 1e-10;

  MaybeError validate() const;
};

/// q̈ = M⁻¹(τ + d − C q̇ − g − friction) + a, integrated by RK4 at h/k, or by dopri5:
///
/// Dormand–Prince 5(4) with its error estimate, a step-size controller (factor 0.9 err^(−1/5),
/// within [0.2, 5]) and its fourth-order dense output; the step size carries over from sample to
/// sample and every sample ends on a step; a step is at most h/k (k = substeps, default 1 here). Coulomb friction F_c sign(q̇) makes the right-hand side
/// discontinuous, which an error-controlled method steps through badly; so each joint with
/// F_c > 0 is in a mode held through a step: sliding forwards (friction −F_c), backwards (+F_c),
/// or stuck (q̇_i = 0 held, the friction torque whatever keeps q̈_i = 0, as Filippov's solution).
/// The events that change a mode are found on the dense output (Illinois' method, to 1e-15 s)
/// and a step is cut there: a sliding joint's q̇_i reaching 0 (then it sticks if the friction
/// torque that holds it is within ±F_c, or reverses), and a stuck joint's holding torque
/// reaching ±F_c (breakaway). Static and sliding friction are the model's one F_c. A step is
/// never shorter than 1e-9 h: one that is is accepted as it is, and counted.
class AnalyticPlant final : public Plant {
 public:
  explicit AnalyticPlant(std::unique_ptr<RobotModel> model);
  RobotModel& model() noexcept override { return *model_; }
  std::string integrator() const override;
  MaybeError set_timing(double sample_time, int substeps) override;
  /// Not real-time safe. On error nothing changes.
  MaybeError set_integrator(const AnalyticIntegrator& integrator);
  const AnalyticIntegrator& integrator_settings() const noexcept { return integrator_; }
  /// 10 for rk4 (RK4 at h/10); 1 for dopri5 (steps up to h, as its error control allows).
  int default_substeps(double) const override {
    return integrator_.type == AnalyticIntegrator::Type::rk4 ? 10 : 1;
  }
  void reset(const JointState& x0) override;
  const JointState& state() const noexcept override { return x_; }
  void advance(double t, const Vector& tau, const ExternalInput& external) noexcept override;
  void acceleration(double t, const Vector& tau, const ExternalInput& external,
                    Eigen::Ref<Vector> qddot) noexcept override;
  IntegratorCounts integrator_counts() const noexcept override { return counts_; }
  /// dopri5: joint i's friction mode, +1 / −1 sliding forwards / backwards, 0 stuck (also 0
  /// where F_c = 0 and q̇_i = 0). Meaningful after an advance().
  double friction_mode(Eigen::Index i) const noexcept { return mode_[i]; }

 private:
  void derivative(double t, const JointState& x, const Vector& tau, const ExternalInput& external,
                  Eigen::Ref<Vector> qddot) noexcept;
  void advance_rk4(double t, const Vector& tau, const ExternalInput& external) noexcept;
  void advance_dopri5(double t, const Vector& tau, const ExternalInput& external) noexcept;
  // dopri5: y = (q, q̇); dy = (q̇, q̈) with the friction modes held
  void rhs(double t, const Vector& y, const Vector& tau, const ExternalInput& external,
           Eigen::Ref<Vector> dy) noexcept;
  // one Dormand–Prince step of size h from (t, y0_) with k_[0] = f(t, y0_): y1_, k_[1..6], the
  // error estimate; returns the error norm
  double dopri_step(double t, double h, const Vector& tau, const ExternalInput& external) noexcept;
  void dense(double theta, Eigen::Ref<Vector> y) const noexcept;  // y at t + theta h, after a step
  // the modes made consistent at (t, y0_): stuck joints whose holding torque exceeds F_c slide;
  // true when dy_ then holds the right-hand side under the final modes (its last evaluation)
  bool resolve_modes(double t, const Vector& y, const Vector& tau,
                     const ExternalInput& external) noexcept;
  // g_i(t, y) >= 0 while joint i keeps its mode; evaluates the right-hand side for a stuck joint
  double event_function(Eigen::Index i, double t, const Vector& y, const Vector& tau,
                        const ExternalInput& external) noexcept;

  std::unique_ptr<RobotModel> model_;
  AnalyticIntegrator integrator_;
  double dt_ = 0.0, sample_time_ = 0.0;
  int substeps_ = 1;
  JointState x_, stage_;
  Vector k1q_, k2q_, k3q_, k4q_, k1v_, k2v_, k3v_, k4v_;
  Vector torque_, accel_;
  // dopri5
  Vector y0_, y1_, yt_, dy_, err_, mode_, hold_, mode_save_, g1_;
  Matrix k_;         // 2n × 7 stages
  Matrix dense_;     // 2n × 5 dense-output coefficients of the last step
  Matrix m_, minv_;  // M(q) and M⁻¹(q) for the stuck joints' holding torques
  Matrix a_ss_;      // (M⁻¹)_SS
  Eigen::LLT<Matrix> llt_;
  std::vector<Eigen::Index> stuck_;  // the joints stuck at the last evaluation (capacity n)
  double h_ = 0.0;  // the step size the controller proposes next
  bool modes_ready_ = false;
  IntegratorCounts counts_;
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
  /// Euler and RK4 models: mj_step is taken as its parts (the same operations) and the end
  /// effector read off the first substep's mj_forward; an implicit-integrator model steps by
  /// mj_step and says false.
  bool end_effector_from_step() const noexcept override;
  Eigen::Vector3d step_start_end_effector() const noexcept override { return step_start_ee_; }

 private:
  /// qfrc_applied = τ + d(t, x) + M(q) a(t, x) for the current state.
  void apply(double t, const Vector& tau, const ExternalInput& external) noexcept;
  std::unique_ptr<MujocoModel> model_;
  double file_timestep_ = 0.0;  // the model file's own timestep [s]
  mjData_* data_ = nullptr;     // the simulated state (the model's own mjData serves queries)
  int substeps_ = 1;
  JointState x_;
  Vector torque_, accel_, m_accel_;
  Eigen::Vector3d step_start_ee_ = Eigen::Vector3d::Zero();
};

}  // namespace robosmc
