#pragma once
/// \file
/// Joint-space PD control with optional gravity compensation:
/// \f[ \tau = K_p (q_d - q) + K_d (\dot q_d - \dot q) \;[+\; \hat g(q)] \f]
/// where \f$\hat g\f$ is the gravity torque of the controller's own (nominal) model.
///
/// \code
///   robosmc::PdParams p;
///   p.kp = Vector::Constant(2, 100.0);
///   p.kd = Vector::Constant(2, 20.0);
///   robosmc::PdController pd;
///   if (auto err = pd.configure(p)) throw std::runtime_error(err->message);
/// \endcode

#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct PdParams {
  /// The tool's defaults: kp = 100, kd = 20 on every joint (ω = 10 rad/s, ζ = 1 on a unit
  /// inertia), no gravity compensation.
  static PdParams defaults(Eigen::Index dof) {
    return {Vector::Constant(dof, 100.0), Vector::Constant(dof, 20.0), false};
  }

  Vector kp;                          ///< proportional gains per joint [N·m/rad], > 0
  Vector kd;                          ///< derivative gains per joint [N·m·s/rad], >= 0
  bool gravity_compensation = false;  ///< add ĝ(q) of the controller's model

  /// Checks sizes against `dof` and signs; the message names the gain and index.
  MaybeError validate(Eigen::Index dof) const;
};

/// The gains PD can change while it runs (control/live_gains.hpp).
struct PdGains {
  Vector kp;  ///< [N·m/rad], > 0
  Vector kd;  ///< [N·m·s/rad], >= 0
  /// The rules of PdParams::validate for these two.
  MaybeError validate(Eigen::Index dof) const;
};

class PdController final : public Controller {
 public:
  /// `model` is required when gravity_compensation is set. Not real-time safe.
  MaybeError configure(const PdParams& params, std::unique_ptr<RobotModel> model = nullptr);
  std::string_view type() const noexcept override { return "pd"; }
  const PdParams& params() const noexcept { return params_; }

  // live gains (control/live_gains.hpp)
  using Gains = PdGains;
  PdGains gains() const { return {params_.kp, params_.kd}; }
  /// Real-time safe for gains of dof() entries (Gains::validate).
  void set_gains(const PdGains& g) noexcept {
    params_.kp = g.kp;
    params_.kd = g.kd;
    kp_ = g.kp.cast<Real>();  // into the Real copies the law uses: no temporary
    kd_ = g.kd.cast<Real>();
  }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  PdParams params_;
  std::unique_ptr<RobotModel> model_;
  Vector g_;                  // the model's gravity (double)
  RealVector kp_, kd_, tau_;  // the gains and the law's torque in Real
  RealInput in_;
};

}  // namespace robosmc
