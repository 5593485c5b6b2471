// Baseline controllers: zero torque, PD (+ gravity compensation), computed torque.
#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/zero_torque.hpp"

namespace robosmc {

MaybeError ZeroTorqueController::configure(Eigen::Index dof) {
  if (dof <= 0) return Error{"dof = " + std::to_string(dof) + " must be > 0"};
  set_dof(dof);
  return std::nullopt;
}

MaybeError PdGains::validate(Eigen::Index dof) const {
  return first_error(require_size("kp", kp, dof), require_size("kd", kd, dof),
                     require_positive("kp", kp), require_nonnegative("kd", kd));
}

MaybeError PdParams::validate(Eigen::Index dof) const { return PdGains{kp, kd}.validate(dof); }

MaybeError PdController::configure(const PdParams& params, std::unique_ptr<RobotModel> model) {
  if (auto err = params.validate(params.kp.size())) return err;
  if (params.gravity_compensation) {
    if (!model) return Error{"gravity_compensation needs a model"};
    if (model->dof() != params.kp.size())
      return Error{"model has " + std::to_string(model->dof()) + " joints, gains have " +
                   std::to_string(params.kp.size())};
  }
  params_ = params;
  model_ = std::move(model);
  g_ = Vector::Zero(params.kp.size());
  kp_ = params.kp.cast<Real>();
  kd_ = params.kd.cast<Real>();
  tau_ = RealVector::Zero(params.kp.size());
  in_.resize(params.kp.size());
  set_dof(params.kp.size());
  return std::nullopt;
}

Status PdController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  in_.assign(in);
  const RealInput& x = in_;
  tau_ = kp_.cwiseProduct(x.q_d - x.q) + kd_.cwiseProduct(x.qdot_d - x.qdot);
  tau = tau_.cast<double>();
  if (params_.gravity_compensation) {
    model_->gravity(in.measured.q, g_);
    tau += g_;
  }
  return Status::ok;
}

MaybeError ComputedTorqueParams::validate(Eigen::Index dof) const {
  return first_error(require_size("kp", kp, dof), require_size("kd", kd, dof),
                     require_positive("kp", kp), require_nonnegative("kd", kd));
}

MaybeError ComputedTorqueController::configure(const ComputedTorqueParams& params,
                                               std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"computed torque needs the controller's model"};
  if (auto err = params.validate(model->dof())) return err;
  params_ = params;
  model_ = std::move(model);
  a_ = Vector::Zero(model_->dof());
  kp_ = params.kp.cast<Real>();
  kd_ = params.kd.cast<Real>();
  a_real_ = RealVector::Zero(model_->dof());
  in_.resize(model_->dof());
  set_dof(model_->dof());
  return std::nullopt;
}

Status ComputedTorqueController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  in_.assign(in);
  const RealInput& x = in_;
  // commanded acceleration: feedforward plus PD on the error; the model's inverse dynamics in
  // double
  a_real_ = x.qddot_d + kp_.cwiseProduct(x.q_d - x.q) + kd_.cwiseProduct(x.qdot_d - x.qdot);
  a_ = a_real_.cast<double>();
  model_->inverse_dynamics(in.measured.q, in.measured.qdot, a_, tau);
  return Status::ok;
}

}  // namespace robosmc
