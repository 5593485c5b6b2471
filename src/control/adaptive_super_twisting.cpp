// Shtessel, Taleb & Plestan 2012's adaptive-gain super-twisting controller on the inner loop.
#include "robosmc/control/adaptive_super_twisting.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace robosmc {

MaybeError AdaptiveSuperTwistingParams::validate() const {
  if (auto e =
          first_error(require_positive("Lambda", Lambda), require_positive("mu", mu),
                      require_positive("alpha_min", alpha_min), require_positive("omega1", omega1),
                      require_positive("gamma1", gamma1), require_positive("eta", eta),
                      require_positive("epsilon", epsilon), require_positive("lambda", lambda),
                      require_positive("sample_time", sample_time), inner_loop.validate()))
    return e;
  if (!(alpha0 >= alpha_min) || !std::isfinite(alpha0))
    return Error{"alpha0 = " + format_number(alpha0) +
                 " must be >= alpha_min = " + format_number(alpha_min) + " and finite"};
  return std::nullopt;
}

MaybeError AdaptiveSuperTwistingController::configure(const AdaptiveSuperTwistingParams& params,
                                                      std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"adaptive_super_twisting needs the controller's nominal model"};
  if (auto e = params.validate()) return e;
  const Eigen::Index n = model->dof();
  params_ = params;
  s_ = v_ = alpha_ = beta_ = alpha_next_ = s_prev_ = w_prev_ = Vector::Zero(n);
  std::vector<std::string> names;
  for (const char* prefix : {"s_", "alpha_", "beta_"})
    for (Eigen::Index i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
  return configure_inner_loop(params.inner_loop, std::move(model), std::move(names));
}

void AdaptiveSuperTwistingController::do_reset(const JointState&, double) noexcept {
  s_.setZero();
  v_.setZero();
  s_prev_.setZero();
  w_prev_.setZero();
  alpha_.setZero();
  beta_.setZero();
  alpha_next_.setConstant(params_.alpha0);
  first_ = true;
}

Status AdaptiveSuperTwistingController::acceleration(const ControlInput& in,
                                                     Eigen::Ref<Vector> u) noexcept {
  const auto& x = in.measured;
  const auto& r = in.reference;
  const AdaptiveSuperTwistingParams& p = params_;
  const double h = p.sample_time;
  const double rate = p.omega1 * std::sqrt(0.5 * p.gamma1);
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    const double ed = x.qdot[i] - r.qdot[i];
    s_[i] = ed + p.Lambda * (x.q[i] - r.q[i]);  // s = ė + Λ e
    // the gains of this sample: α_k and β_k = 2εα_k + λ + 4ε² (Shtessel et al. 2012)
    alpha_[i] = alpha_next_[i];
    beta_[i] = 2.0 * p.epsilon * alpha_[i] + p.lambda + 4.0 * p.epsilon * p.epsilon;
    const double rho_hat = first_ ? 0.0 : (s_[i] - s_prev_[i]) / h - w_prev_[i];
    const double w =
        super_twisting_step(p.discretization, s_[i], rho_hat, alpha_[i], beta_[i], h, v_[i]);
    u[i] = r.qddot[i] - p.Lambda * ed + w;
    // α̇ = ω1 √(γ1/2) sign(|s| − μ) above the floor α_m, η at it; explicit Euler, not below the
    // floor (the continuous law slides on α = α_m there)
    const double d = std::abs(s_[i]) - p.mu;
    const double alpha_dot =
        alpha_[i] > p.alpha_min ? rate * static_cast<double>((d > 0.0) - (d < 0.0)) : p.eta;
    alpha_next_[i] = std::max(p.alpha_min, alpha_[i] + h * alpha_dot);  // as the continuous law
    s_prev_[i] = s_[i];
    w_prev_[i] = w;
  }
  first_ = false;
  return Status::ok;
}

void AdaptiveSuperTwistingController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = s_;
  out.segment(n, n) = alpha_;
  out.segment(2 * n, n) = beta_;
}

}  // namespace robosmc
