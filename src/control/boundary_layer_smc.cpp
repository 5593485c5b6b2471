// First-order sliding-mode control with a boundary layer (Slotine & Li 1991, §7.2).
#include "robosmc/control/boundary_layer_smc.hpp"

#include <algorithm>

namespace robosmc {

MaybeError BoundaryLayerSmcParams::validate() const {
  return first_error(require_positive("Lambda", Lambda), require_positive("K", K),
                     require_positive("phi", phi), require_positive("sample_time", sample_time));
}

MaybeError BoundaryLayerSmcController::configure(const BoundaryLayerSmcParams& params,
                                                 std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"boundary_layer_smc needs the controller's nominal model"};
  if (auto e = params.validate()) return e;
  const Eigen::Index n = model->dof();
  params_ = params;
  model_ = std::move(model);
  s_ = a_ = h_ = Vector::Zero(n);
  bound_ = Vector::Constant(n, params.K);
  M_ = Matrix::Zero(n, n);
  implicit_.resize(n);
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("s_" + std::to_string(i));
  set_dof(n, std::move(names));
  return std::nullopt;
}

Status BoundaryLayerSmcController::compute(const ControlInput& in,
                                           Eigen::Ref<Vector> tau) noexcept {
  const auto& x = in.measured;
  const auto& r = in.reference;
  const double lam = params_.Lambda;
  // s = ė + Λ e
  s_ = (x.qdot - r.qdot) + lam * (x.q - r.q);
  // equivalent control M̂(q̈_d − Λ ė) + ĥ, then −K sat(s/φ)
  a_ = r.qddot - lam * (x.qdot - r.qdot);
  model_->mass_matrix(x.q, M_);
  model_->bias(x.q, x.qdot, h_);
  tau.noalias() = M_ * a_;
  tau += h_;
  if (params_.discretization == SwitchingDiscretization::implicit_euler) {
    // K sat(s_{k+1}/φ) at the predicted s_{k+1} (implicit_switching.hpp)
    tau -= implicit_.step(M_, s_, params_.sample_time, bound_, params_.phi);
    return Status::ok;
  }
  for (Eigen::Index i = 0; i < s_.size(); ++i)
    tau[i] -= params_.K * std::clamp(s_[i] / params_.phi, -1.0, 1.0);
  return Status::ok;
}

}  // namespace robosmc
