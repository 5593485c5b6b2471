#pragma once
/// \file
/// Computed torque: inverse dynamics of the controller's model with PD on the acceleration
/// (as Drake's InverseDynamicsController does):
/// \f[ a = \ddot q_d + K_p (q_d - q) + K_d (\dot q_d - \dot q), \qquad
///     \tau = \hat M(q)\, a + \hat C(q,\dot q)\dot q + \hat g(q) + \hat F_v \dot q
///            + \hat F_c\,\mathrm{sign}(\dot q) \f]
/// With an exact model the error obeys ë + K_d ė + K_p e = 0; K_p = ω², K_d = 2ζω gives a
/// second-order closed loop of natural frequency ω per joint.

#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct ComputedTorqueParams {
  /// The tool's defaults: ω = 20 rad/s, ζ = 1 on every joint (kp = ω², kd = 2ζω).
  static ComputedTorqueParams defaults(Eigen::Index dof) {
    return {Vector::Constant(dof, 400.0), Vector::Constant(dof, 40.0)};
  }

  Vector kp;  ///< acceleration-level proportional gains [1/s²], > 0
  Vector kd;  ///< acceleration-level derivative gains [1/s], >= 0

  MaybeError validate(Eigen::Index dof) const;
};

class ComputedTorqueController final : public Controller {
 public:
  /// `model` (required) is the controller's nominal model. Not real-time safe.
  MaybeError configure(const ComputedTorqueParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "computed_torque"; }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  ComputedTorqueParams params_;
  std::unique_ptr<RobotModel> model_;
  Vector a_;                  // the commanded acceleration, to the model (double)
  RealVector kp_, kd_, a_real_;  // the gains and the law's acceleration in Real
  RealInput in_;
};

}  // namespace robosmc
