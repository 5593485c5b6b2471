// Adaptive-gain first-order sliding-mode control (Plestan et al. 2010).
#include "robosmc/control/adaptive_smc.hpp"

#include <algorithm>
#include <cmath>

#include "sign.hpp"

namespace robosmc {
namespace {

using control_detail::sgn;

}  // namespace

MaybeError AdaptiveSmcParams::validate() const {
  if (auto e = first_error(require_positive("Lambda", Lambda), require_positive("Kbar", Kbar),
                           require_positive("epsilon", epsilon), require_positive("mu", mu),
                           require_positive("sample_time", sample_time)))
    return e;
  if (!(K0 >= mu) || !std::isfinite(K0))
    return Error{"K0 = " + format_number(K0) + " must be >= mu = " + format_number(mu) +
                 " and finite"};
  return std::nullopt;
}

MaybeError AdaptiveSmcController::configure(const AdaptiveSmcParams& params,
                                            std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"adaptive_smc needs the controller's nominal model"};
  if (auto e = params.validate()) return e;
  const Eigen::Index n = model->dof();
  params_ = params;
  model_ = std::move(model);
  s_ = K_ = K_next_ = a_ = h_ = Vector::Zero(n);
  M_ = Matrix::Zero(n, n);
  implicit_.resize(n);
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("s_" + std::to_string(i));
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("K_" + std::to_string(i));
  set_dof(n, std::move(names));
  return std::nullopt;
}

void AdaptiveSmcController::do_reset(const JointState&, double) noexcept {
  s_.setZero();
  K_.setZero();
  K_next_.setConstant(params_.K0);
  implicit_.reset();
}

Status AdaptiveSmcController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  const auto& x = in.measured;
  const auto& r = in.reference;
  const AdaptiveSmcParams& p = params_;
  // s = ė + Λ e; equivalent control M̂(q̈_d − Λ ė) + ĥ
  s_ = (x.qdot - r.qdot) + p.Lambda * (x.q - r.q);
  a_ = r.qddot - p.Lambda * (x.qdot - r.qdot);
  model_->mass_matrix(x.q, M_);
  model_->bias(x.q, x.qdot, h_);
  tau.noalias() = M_ * a_;
  tau += h_;
  K_ = K_next_;
  if (p.discretization == SwitchingDiscretization::implicit_euler)
    tau -= implicit_.step(M_, s_, p.sample_time, K_, 0.0);  // K Sign(s_{k+1}), predicted
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    if (p.discretization == SwitchingDiscretization::explicit_euler) tau[i] -= K_[i] * sgn(s_[i]);
    // Plestan et al. 2010: K̇ = K̄ |s| sign(|s| − ε) above μ, μ at the floor; explicit Euler,
    // not below the floor (the continuous law slides on K = μ there, K̇ = μ > 0 below it)
    const double a = std::abs(s_[i]);
    const double K_dot = K_[i] > p.mu ? p.Kbar * a * sgn(a - p.epsilon) : p.mu;
    K_next_[i] = std::max(p.mu, K_[i] + p.sample_time * K_dot);
  }
  return Status::ok;
}

void AdaptiveSmcController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = s_;
  out.segment(n, n) = K_;
}

}  // namespace robosmc
