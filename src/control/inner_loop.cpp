#include "robosmc/control/inner_loop.hpp"

#include <cmath>

#include "robosmc/control/anti_windup.hpp"

namespace robosmc {

MaybeError InnerLoopParams::validate() const {
  if (!std::isfinite(scale)) return Error{"inner_loop.scale must be finite"};
  return std::nullopt;
}

MaybeError InnerLoopController::configure_inner_loop(const InnerLoopParams& params,
                                                     std::unique_ptr<RobotModel> model,
                                                     std::vector<std::string> signal_names) {
  if (!model) return Error{"the inner loop tau = B(q) u + n_hat needs the controller's model"};
  if (auto err = params.validate()) return err;
  const Eigen::Index n = model->dof();
  inner_ = params;
  model_ = std::move(model);
  B_ = Matrix::Zero(n, n);
  llt_ = Eigen::LLT<Matrix>(n);
  u_ = n_hat_ = rhs_ = Vector::Zero(n);
  limit_ = Vector();
  set_dof(n, std::move(signal_names));
  return std::nullopt;
}

void InnerLoopController::model_terms(const Vector& q, const Vector& qdot) noexcept {
  // n_hat: the modelled part of n(q, q̇), Ferrara 2015 eq. (33)
  n_hat_.setZero();
  if (inner_.coriolis_gravity) model_->bias(q, qdot, n_hat_);
  const Vector& fv = model_->viscous_friction();
  const Vector& fs = model_->coulomb_friction();
  for (Eigen::Index i = 0; i < n_hat_.size(); ++i) {
    if (inner_.viscous_friction) n_hat_[i] += fv[i] * qdot[i];
    if (inner_.static_friction) n_hat_[i] += fs[i] * ((qdot[i] > 0.0) - (qdot[i] < 0.0));
  }
  model_->mass_matrix(q, B_);
}

bool InnerLoopController::seed_command(const JointState& x, double, const Vector& tau) noexcept {
  model_terms(x.q, x.qdot);
  rhs_ = tau - inner_.scale * n_hat_;  // τ − n̂ of (33)
  llt_.compute(B_);
  u_ = llt_.solve(rhs_);
  return seed_acceleration(u_);
}

Status InnerLoopController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  const Status status = acceleration(in, u_);
  model_terms(in.measured.q, in.measured.qdot);
  tau.noalias() = B_ * u_;
  tau += inner_.scale * n_hat_;
  if (!limit_.size()) return status;
  tau_u_ = tau;
  tau_sat_ = tau;
  if (!saturate(limit_, tau_sat_)) return status;
  on_saturation(B_, tau_u_, tau_sat_);
  tau = tau_sat_;
  return worst(status, Status::saturated);
}

MaybeError InnerLoopPdParams::validate(Eigen::Index dof) const {
  return first_error(require_size("kp", kp, dof), require_size("kd", kd, dof),
                     require_positive("kp", kp), require_nonnegative("kd", kd),
                     inner_loop.validate());
}

MaybeError InnerLoopPdController::configure(const InnerLoopPdParams& params,
                                            std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"inner_loop_pd needs the controller's model"};
  if (auto err = params.validate(model->dof())) return err;
  params_ = params;
  return configure_inner_loop(params.inner_loop, std::move(model));
}

Status InnerLoopPdController::acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept {
  const auto& x = in.measured;
  const auto& r = in.reference;
  u = params_.kp.cwiseProduct(r.q - x.q) + params_.kd.cwiseProduct(r.qdot - x.qdot);
  if (params_.feedforward) u += r.qddot;
  return Status::ok;
}

}  // namespace robosmc
