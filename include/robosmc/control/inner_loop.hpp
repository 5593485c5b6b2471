#pragma once
/// \file
/// The inverse-dynamics inner loop of Ferrara & Incremona 2015 (Sec. IV-B, Fig. 6), shared by the
/// PD, SSOSM and ISSOSM outer loops:
/// \f[ \tau = B(q)\,u + \hat n(q,\dot q) \quad\text{(33)}, \qquad
///     \ddot q = u + B^{-1}\tilde n = u - \eta \quad\text{(34)}, \f]
/// with B the controller's model's inertia (exact when the controller uses the plant's model, as
/// the paper assumes) and \f$\hat n = \kappa\,[C(q,\dot q)\dot q + g(q) + F_v\dot q]\f$ (+
/// \f$F_s\,\mathrm{sgn}(\dot q)\f$ only when asked): the paper neglects the static friction in the
/// design while the plant has it (Sec. IV-A). The scale κ (default 1) is a configurable mismatch.
///
/// Torque limits (optional, set_torque_limit()): τ is clipped to ±limit per joint and the
/// sample reports Status::saturated; the derived class is told (on_saturation()) so that it can
/// protect its integrators (control/anti_windup.hpp).
///
/// A derived class writes the outer law — the joint acceleration command u — in acceleration();
/// this class turns it into torque. Real-time safe like every Controller.

#include <Eigen/Cholesky>
#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

/// What n̂ contains (Ferrara 2015, eq. (33)).
struct InnerLoopParams {
  bool coriolis_gravity = true;   ///< include C(q,q̇)q̇ + g(q) of the model
  bool viscous_friction = true;   ///< include F_v q̇ of the model
  bool static_friction = false;   ///< include F_s sgn(q̇); left out by default, as in the paper
  double scale = 1.0;             ///< κ: n̂ = κ·(the terms above) [-], finite

  MaybeError validate() const;
};

class InnerLoopController : public Controller {
 public:
  /// The last acceleration command u [rad/s²] (size dof()).
  const Vector& acceleration_command() const noexcept { return u_; }
  const InnerLoopParams& inner_loop() const noexcept { return inner_; }

 protected:
  /// Called by the derived configure(): validates, takes the model (required) and sizes buffers.
  MaybeError configure_inner_loop(const InnerLoopParams& params, std::unique_ptr<RobotModel> model,
                                  std::vector<std::string> signal_names = {});
  /// The outer law: writes u (size dof()). Must not allocate.
  virtual Status acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept = 0;
  /// After configure_inner_loop(): |τ_i| <= limit_i (> 0, +inf: none; empty: no limits, the
  /// default). Checked by the caller. Not real-time safe.
  void set_torque_limit(const Vector& limit) {
    limit_ = limit;
    tau_u_ = tau_sat_ = Vector::Zero(dof());
  }
  /// Called when this sample's τ_u = B u + n̂ was clipped to τ: `B` is B(q) of (33). Must not
  /// allocate. The default does nothing.
  virtual void on_saturation(const Matrix& B, const Vector& tau_u, const Vector& tau) noexcept {
    (void)B, (void)tau_u, (void)tau;
  }
  /// take_over(): the acceleration command that gives τ through (33), u = B(q)⁻¹(τ − n̂), for an
  /// outer law that integrates u to start from (returns true). The default (PD: no integrator)
  /// returns false. Must not allocate.
  virtual bool seed_acceleration(const Vector& u) noexcept {
    (void)u;
    return false;
  }

 private:
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept final;
  bool seed_command(const JointState& x, double t, const Vector& tau) noexcept final;
  // B(q) and n̂(q, q̇) of (33) into B_, n_hat_
  void model_terms(const Vector& q, const Vector& qdot) noexcept;

  InnerLoopParams inner_;
  std::unique_ptr<RobotModel> model_;
  Matrix B_;
  Eigen::LLT<Matrix> llt_;  // B(q) = LLᵀ for seed_command()
  Vector u_, n_hat_, rhs_;  // rhs_: τ − n̂ in seed_command()
  Vector limit_, tau_u_, tau_sat_;  // torque limits (empty: none), τ_u and τ of a clipped sample
};

/// PD outer loop on the inner loop (the paper's baseline, "classical PD control [36]"):
/// \f[ u = \ddot q_d + K_p e + K_d \dot e, \qquad e = q_d - q, \f]
/// so that ë + K_d ė + K_p e = η. The paper gives no gains; the default K_p = 100 s⁻²,
/// K_d = 20 s⁻¹ (a double pole at −10 rad/s) matches the bandwidth m_i = 10 s⁻¹ of the sliding
/// surfaces s = m e + ė of Table I.
struct InnerLoopPdParams {
  /// The tool's defaults: a double pole at −10 rad/s (kp = 100, kd = 20, the bandwidth m = 10
  /// of Ferrara's Table I sliding surfaces) on every joint, with feed-forward.
  static InnerLoopPdParams defaults(Eigen::Index dof) {
    InnerLoopPdParams p;
    p.kp = Vector::Constant(dof, 100.0);
    p.kd = Vector::Constant(dof, 20.0);
    return p;
  }

  Vector kp;                    ///< [1/s²] per joint, > 0
  Vector kd;                    ///< [1/s] per joint, >= 0
  bool feedforward = true;      ///< include q̈_d in u
  InnerLoopParams inner_loop;

  MaybeError validate(Eigen::Index dof) const;
};

class InnerLoopPdController final : public InnerLoopController {
 public:
  /// `model` (required) gives B and n̂. Not real-time safe.
  MaybeError configure(const InnerLoopPdParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "inner_loop_pd"; }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept override;

 private:
  InnerLoopPdParams params_;
};

}  // namespace robosmc
