// Textbook first-order sliding-mode control (the baseline of Galicki 2015's comparison).
#include "robosmc/control/first_order_smc.hpp"

namespace robosmc {

MaybeError FirstOrderSmcParams::validate() const {
  return first_error(require_positive("Lambda", Lambda), require_positive("K", K));
}

MaybeError FirstOrderSmcController::configure(const FirstOrderSmcParams& params,
                                              std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"first_order_smc needs the controller's nominal model"};
  if (auto e = params.validate()) return e;
  const Eigen::Index n = model->dof();
  params_ = params;
  model_ = std::move(model);
  s_ = a_real_ = RealVector::Zero(n);
  a_ = h_ = Vector::Zero(n);
  lambda_ = real(params.Lambda);
  k_ = real(params.K);
  in_.resize(n);
  M_ = Matrix::Zero(n, n);
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("s_" + std::to_string(i));
  set_dof(n, std::move(names));
  return std::nullopt;
}

Status FirstOrderSmcController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  in_.assign(in);
  const RealInput& x = in_;
  const Real lam = lambda_;
  // s = ė + Λ e
  s_ = (x.qdot - x.qdot_d) + lam * (x.q - x.q_d);
  // equivalent control M̂(q̈_d − Λ ė) + ĥ (the model in double), then the switching term
  a_real_ = x.qddot_d - lam * (x.qdot - x.qdot_d);
  a_ = a_real_.cast<double>();
  model_->mass_matrix(in.measured.q, M_);
  model_->bias(in.measured.q, in.measured.qdot, h_);
  tau.noalias() = M_ * a_;
  tau += h_;
  for (Eigen::Index i = 0; i < s_.size(); ++i)
    tau[i] -= static_cast<double>(k_ * (s_[i] > 0 ? Real(1) : (s_[i] < 0 ? Real(-1) : Real(0))));
  return Status::ok;
}

}  // namespace robosmc
