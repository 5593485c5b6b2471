// The super-twisting algorithm on the inner loop: the gain condition, the explicit and the
// implicit step.
#include "robosmc/control/super_twisting.hpp"

#include <cmath>
#include <string>

#include "sign.hpp"

namespace robosmc {
namespace {

using control_detail::sgn;

std::string at(std::string_view name, Eigen::Index i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

}  // namespace

double super_twisting_k2_bound(double k1, double L) noexcept {
  // no negative real eigenvalue of A₊A₋: tr = k1²/4 − k2 >= 0 or tr² < 4 det (header)
  if (k1 * k1 >= 4.0 * L) return L;
  return std::max(L, k1 * k1 / 8.0 + 2.0 * L * L / (k1 * k1));
}

MaybeError check_super_twisting_gains(double k1, double k2, double L, Eigen::Index i) {
  if (!(L > 0.0) || !std::isfinite(L))
    return Error{at("L", i) + " = " + format_number(L) + " must be > 0 and finite"};
  if (!(k1 > 0.0) || !std::isfinite(k1))
    return Error{at("k1", i) + " = " + format_number(k1) + " must be > 0 and finite"};
  const double bound = super_twisting_k2_bound(k1, L);
  if (!(k2 > bound) || !std::isfinite(k2))
    return Error{at("k2", i) + " = " + format_number(k2) + " must be > " + format_number(bound) +
                 " with " + at("k1", i) + " = " + format_number(k1) + ", " + at("L", i) + " = " +
                 format_number(L) +
                 " (strict quadratic Lyapunov function of Moreno & Osorio 2012: k2 > L and "
                 "(k1^2 >= 4 L or k2 > k1^2/8 + 2 L^2/k1^2))"};
  return std::nullopt;
}

double super_twisting_step(SwitchingDiscretization d, double s, double rho_hat, double k1,
                           double k2, double h, double& v) noexcept {
  if (d == SwitchingDiscretization::explicit_euler) {
    // Levant 1993: w_k = −k1 |s_k|^½ sign s_k + v_k, v_{k+1} = v_k − h k2 sign s_k
    const double w = -k1 * std::sqrt(std::abs(s)) * sgn(s) + v;
    v -= h * k2 * sgn(s);
    return w;
  }
  // implicit step on the predicted s_{k+1} (header): p = s_k + h (v_k + ρ̂_k)
  const double p = s + h * (v + rho_hat);
  const double layer = h * h * k2;
  double r = 0.0, sigma = 0.0;
  if (std::abs(p) <= layer) {
    sigma = p / layer;  // σ ∈ Sign(0) absorbs p: s̃ = 0
  } else {
    // r² + h k1 r − c = 0, c = |p| − h² k2 > 0, as 2c/(b + √(b² + 4c)) (no cancellation)
    const double b = h * k1, c = std::abs(p) - layer;
    r = 2.0 * c / (b + std::sqrt(b * b + 4.0 * c));
    sigma = sgn(p);
  }
  v -= h * k2 * sigma;
  return -k1 * r * sigma + v;
}

// ---- parameters ---------------------------------------------------------------------------------

Vector SuperTwistingParams::gain_k1() const {
  return k1.size() ? k1 : Vector(2.0 * L.cwiseSqrt());
}

Vector SuperTwistingParams::gain_k2() const {
  return k2.size() ? k2 : Vector(1.1 * L);
}

MaybeError SuperTwistingParams::validate(Eigen::Index dof) const {
  if (auto e = first_error(require_positive("Lambda", Lambda), require_size("L", L, dof),
                           require_positive("sample_time", sample_time), inner_loop.validate()))
    return e;
  if (k1.size())
    if (auto e = require_size("k1", k1, dof)) return e;
  if (k2.size())
    if (auto e = require_size("k2", k2, dof)) return e;
  const Vector a = gain_k1(), b = gain_k2();
  for (Eigen::Index i = 0; i < dof; ++i)
    if (auto e = check_super_twisting_gains(a[i], b[i], L[i], i)) return e;
  return std::nullopt;
}

// ---- the controller -----------------------------------------------------------------------------

MaybeError SuperTwistingController::configure(const SuperTwistingParams& params,
                                              std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"super_twisting needs the controller's nominal model"};
  const Eigen::Index n = model->dof();
  if (auto e = params.validate(n)) return e;
  params_ = params;
  k1_ = params.gain_k1();
  k2_ = params.gain_k2();
  s_ = v_ = s_prev_ = w_prev_ = Vector::Zero(n);
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("s_" + std::to_string(i));
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("v_" + std::to_string(i));
  return configure_inner_loop(params.inner_loop, std::move(model), std::move(names));
}

void SuperTwistingController::do_reset(const JointState&, double) noexcept {
  s_.setZero();
  v_.setZero();
  s_prev_.setZero();
  w_prev_.setZero();
  first_ = true;
}

Status SuperTwistingController::acceleration(const ControlInput& in,
                                             Eigen::Ref<Vector> u) noexcept {
  const auto& x = in.measured;
  const auto& r = in.reference;
  const double lam = params_.Lambda, h = params_.sample_time;
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    const double ed = x.qdot[i] - r.qdot[i];
    s_[i] = ed + lam * (x.q[i] - r.q[i]);  // s = ė + Λ e
    // the mean of ρ over the last sample: s_k − s_{k−1} = h (w_{k−1} + ρ̄)
    const double rho_hat = first_ ? 0.0 : (s_[i] - s_prev_[i]) / h - w_prev_[i];
    const double w =
        super_twisting_step(params_.discretization, s_[i], rho_hat, k1_[i], k2_[i], h, v_[i]);
    u[i] = r.qddot[i] - lam * ed + w;  // the inner loop's acceleration: ṡ = w + ρ
    s_prev_[i] = s_[i];
    w_prev_[i] = w;
  }
  first_ = false;
  return Status::ok;
}

void SuperTwistingController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = s_;
  out.segment(n, n) = v_;
}

}  // namespace robosmc
