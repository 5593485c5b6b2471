#include "robosmc/control/suboptimal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "sign.hpp"

namespace robosmc {
namespace {

using control_detail::sgn;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ---- condition (13) ----------------------------------------------------------------------------

double suboptimal_u_max_bound(double alpha_star, double f0, double g1, double g2) noexcept {
  // Ferrara 2015, eq. (13)
  return std::max(f0 / (alpha_star * g1), 4.0 * f0 / (3.0 * g1 - alpha_star * g2));
}

MaybeError check_suboptimal_condition(double alpha_star, double u_max, double f0, double g1,
                                      double g2, std::string_view label) {
  const std::string l(label);
  if (!(g1 > 0.0) || !(g2 >= g1) || !std::isfinite(g2))
    return Error{"g1 = " + format_number(g1) + ", g2 = " + format_number(g2) + " must satisfy 0 < g1 <= g2 (eq. (3))"};
  if (!(f0 >= 0.0) || !std::isfinite(f0))
    return Error{"perturbation_bound" + l + " = " + format_number(f0) + " must be >= 0 and finite"};
  const double alpha_limit = std::min(1.0, 3.0 * g1 / g2);
  const bool open_top = 3.0 * g1 / g2 <= 1.0;  // (0, 3 G1/G2) is open at its end
  if (!(alpha_star > 0.0) || alpha_star > alpha_limit || (open_top && alpha_star >= alpha_limit))
    return Error{"alpha_star" + l + " = " + format_number(alpha_star) + " must be in (0, 1] ∩ (0, 3 g1/g2 = " +
                 format_number(3.0 * g1 / g2) + ")"};
  const double bound = suboptimal_u_max_bound(alpha_star, f0, g1, g2);
  if (!(u_max > bound) || !std::isfinite(u_max))
    return Error{"u_max" + l + " = " + format_number(u_max) + " must be > max(F0/(alpha* g1), 4 F0/(3 g1 - " +
                 "alpha* g2)) = " + format_number(bound) + " (eq. (13) with F0 = " + format_number(f0) + ")"};
  return std::nullopt;
}

MaybeError check_issosm_condition(double alpha_star, double u_max, double f0, double g1, double g2,
                                  const TransientFunction& phi, std::string_view label) {
  // the perturbation of Σ̈ = s̈ − φ̈ is F − φ̈ (NOTES.md §3)
  return check_suboptimal_condition(alpha_star, u_max, f0 + phi.max_abs_second_derivative(), g1,
                                    g2, label);
}

// ---- the scalar algorithm ----------------------------------------------------------------------

MaybeError SuboptimalAlgorithmParams::validate() const {
  if (!(alpha_star > 0.0 && alpha_star <= 1.0))
    return Error{"alpha_star = " + format_number(alpha_star) + " must be in (0, 1]"};
  return first_error(require_positive("u_max", u_max), require_nonnegative("dead_band", dead_band));
}

MaybeError SuboptimalAlgorithm::configure(const SuboptimalAlgorithmParams& params) {
  if (auto err = params.validate()) return err;
  p_ = params;
  alpha_star_ = real(params.alpha_star);
  u_max_ = real(params.u_max);
  dead_band_ = real(params.dead_band);
  reset(0);
  return std::nullopt;
}

void SuboptimalAlgorithm::reset(Real xi1_t0) noexcept {
  xi_max_ = xi1_t0;  // step 3
  extremum_ = xi1_t0;
  direction_ = 0;
  alpha_ = 1;
  latched_ = false;
}

Real SuboptimalAlgorithm::update(Real xi1, Real xi2_estimate) noexcept {
  // step 4: α* between ½ξ_max and ξ_max, else 1
  alpha_ = (xi1 - Real(0.5) * xi_max_) * (xi_max_ - xi1) > 0 ? alpha_star_ : Real(1);
  // step 5: latch ξ_max at an extremum of ξ1
  latched_ = false;
  if (p_.peak_detection == PeakDetection::derivative_sign) {
    const int d = static_cast<int>(sgn(xi2_estimate));
    if (d != 0) {
      if (direction_ != 0 && d != direction_) {
        xi_max_ = xi1;
        latched_ = true;
      }
      direction_ = d;
    }
  } else {
    // running extremum since the last reversal; a retreat beyond the dead-band is a reversal
    if (direction_ >= 0 && xi1 > extremum_) extremum_ = xi1;
    if (direction_ <= 0 && xi1 < extremum_) extremum_ = xi1;
    if (direction_ == 0) {
      if (std::abs(xi1 - xi_max_) > dead_band_) direction_ = xi1 > xi_max_ ? 1 : -1;
    } else if (static_cast<Real>(direction_) * (extremum_ - xi1) > dead_band_) {
      xi_max_ = extremum_;
      latched_ = true;
      direction_ = -direction_;
      extremum_ = xi1;
    }
  }
  // step 6: eq. (12)
  return -alpha_ * u_max_ * sgn(xi1 - Real(0.5) * xi_max_);
}

// ---- the transient function --------------------------------------------------------------------

void TransientFunction::design(double s0, double sdot0, double t0, double tf) noexcept {
  // Ferrara 2015, eqs. (19)–(20)
  const double T = tf - t0;
  t0_ = t0;
  tf_ = tf;
  c0_ = s0 / (T * T);
  c1_ = sdot0 / (T * T) + 2.0 * s0 / (T * T * T);
}

double TransientFunction::value(double t) const noexcept {
  if (t > tf_) return 0.0;
  const double d = t - tf_;
  return d * d * (c0_ + c1_ * (t - t0_));  // eq. (18)
}

double TransientFunction::derivative(double t) const noexcept {
  if (t > tf_) return 0.0;
  const double d = t - tf_;
  return 2.0 * d * (c0_ + c1_ * (t - t0_)) + c1_ * d * d;
}

double TransientFunction::second_derivative(double t) const noexcept {
  if (t > tf_) return 0.0;
  return 2.0 * (c0_ + c1_ * (t - t0_)) + 4.0 * c1_ * (t - tf_);
}

double TransientFunction::max_abs_second_derivative() const noexcept {
  return std::max(std::abs(second_derivative(t0_)), std::abs(second_derivative(tf_)));
}

// ---- the joint-space controllers ---------------------------------------------------------------

SuboptimalParams SuboptimalParams::uniform(Eigen::Index n, double m, double alpha_star,
                                           double u_max) {
  SuboptimalParams p;
  p.m = Vector::Constant(n, m);
  p.alpha_star = Vector::Constant(n, alpha_star);
  p.u_max = Vector::Constant(n, u_max);
  return p;
}

SuboptimalParams SuboptimalParams::table_one() {
  SuboptimalParams p = uniform(3);
  p.u_max = Vector{{630.0, 2130.0, 10250.0}};  // Ferrara 2015, Table I
  return p;
}

SuboptimalParams SuboptimalParams::table_two() {
  SuboptimalParams p = uniform(3);
  p.u_max = Vector{{630.0, 1820.0, 15230.0}};  // Ferrara 2015, Table II
  return p;
}

MaybeError SuboptimalParams::validate(Eigen::Index dof) const {
  if (auto err = first_error(
          require_size("m", m, dof), require_positive("m", m), require_size("alpha_star", alpha_star, dof),
          require_size("u_max", u_max, dof), require_positive("u_max", u_max),
          require_nonnegative("t0", t0), inner_loop.validate()))
    return err;
  if (!(tf > t0) || !std::isfinite(tf))
    return Error{"tf = " + format_number(tf) + " must be > t0 = " + format_number(t0)};
  if (dead_band.size())
    if (auto err = first_error(require_size("dead_band", dead_band, dof),
                               require_nonnegative("dead_band", dead_band)))
      return err;
  if (lipschitz.size())
    if (auto err = first_error(require_size("lipschitz", lipschitz, dof),
                               require_positive("lipschitz", lipschitz)))
      return err;
  if (perturbation_bound.size())
    if (auto err = require_size("perturbation_bound", perturbation_bound, dof)) return err;
  // the sample time is the controller's, checked in configure(); here only the gain's sign
  if (auto err = validate_anti_windup(torque_limit, anti_windup, anti_windup_gain, 0.0, dof))
    return err;
  for (Eigen::Index i = 0; i < dof; ++i) {
    const double f0 = perturbation_bound.size() ? perturbation_bound[i] : 0.0;
    if (!perturbation_bound.size() && !(u_max[i] > 0.0)) continue;
    // with F0 = 0 this checks α* and G only (U_max > 0 already holds)
    if (auto err = check_suboptimal_condition(alpha_star[i], u_max[i], f0, g1, g2,
                                              "[" + std::to_string(i) + "]"))
      return err;
  }
  return std::nullopt;
}

MaybeError SuboptimalController::configure(const SuboptimalParams& params,
                                           std::unique_ptr<RobotModel> model, double sample_time) {
  if (!model) return Error{std::string(type()) + " needs the controller's model"};
  const Eigen::Index n = model->dof();
  if (auto err = params.validate(n)) return err;
  if (auto err = require_positive("sample_time", sample_time)) return err;
  if (auto err = validate_anti_windup(params.torque_limit, params.anti_windup,
                                      params.anti_windup_gain, sample_time, n))
    return err;
  params_ = params;
  h_ = sample_time;
  lipschitz_ = params.lipschitz.size() ? params.lipschitz : Vector(2.0 * params.u_max);
  algorithm_.assign(size_t(n), SuboptimalAlgorithm{});
  differentiator_.assign(size_t(n), LevantDifferentiator{});
  phi_.assign(size_t(n), TransientFunction{});
  for (Eigen::Index i = 0; i < n; ++i) {
    SuboptimalAlgorithmParams a;
    a.alpha_star = params.alpha_star[i];
    a.u_max = params.u_max[i];
    a.peak_detection = params.peak_detection;
    a.dead_band = params.dead_band.size() ? params.dead_band[i] : 0.0;
    if (auto err = algorithm_[size_t(i)].configure(a))
      return with_context(err, "joint " + std::to_string(i));
    // Levant's first-order differentiator on s, eqs. (21)–(22)
    LevantParams d;
    d.order = 1;
    d.lipschitz = lipschitz_[i];
    d.discretization = params.discretization;
    d.sample_time = sample_time;
    if (auto err = differentiator_[size_t(i)].configure(d))
      return with_context(err, "differentiator " + std::to_string(i));
  }
  s_t0_ = sdot_t0_ = ref_qdot_ = ref_qddot_ = Vector::Zero(n);
  s_ = s_prev_ = xi1_ = sdot_hat_ = u_ = RealVector::Zero(n);
  m_real_ = params.m.cast<Real>();
  h_real_ = real(sample_time);
  in_.resize(n);
  margin_ = Vector::Constant(n, kNaN);
  std::vector<std::string> names;
  for (const char* base : {"s_", "xi1_", "xi_max_", "sdot_hat_", "u_"})
    for (Eigen::Index i = 0; i < n; ++i) names.push_back(base + std::to_string(i + 1));
  std::vector<std::string> truth;
  for (Eigen::Index i = 0; i < n; ++i) truth.push_back("sdot_" + std::to_string(i + 1));
  set_truth_signal_names(std::move(truth));
  du_ = u_prev_ = RealVector::Zero(n);
  du_model_ = push_ = excess_ = Vector::Zero(n);
  llt_ = Eigen::LLT<Matrix>(n);
  if (auto err = configure_inner_loop(params.inner_loop, std::move(model), std::move(names)))
    return err;
  set_torque_limit(params.torque_limit);
  return std::nullopt;
}

void SuboptimalController::do_reset(const JointState&, double) noexcept {
  first_sample_ = true;
  started_ = false;
  s_.setZero();
  s_prev_.setZero();
  xi1_.setZero();
  sdot_hat_.setZero();
  u_.setZero();
  du_.setZero();
  u_prev_.setZero();
  s_t0_.setZero();
  sdot_t0_.setZero();
  margin_.setConstant(kNaN);
  for (auto& a : algorithm_) a.reset(0);
}

bool SuboptimalController::seed_acceleration(const Vector& u) noexcept {
  u_ = u.cast<Real>();
  u_prev_ = u_;
  return true;
}

void SuboptimalController::start(double t) noexcept {
  const bool integral = variant_ == SuboptimalVariant::integral;
  for (size_t i = 0; i < algorithm_.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    Real sdot0 = sdot_hat_[k];
    if (params_.sdot_start != SlidingRateAtStart::differentiator) {
      // Remark 2: restart the differentiator at t0 from s(t0) and the chosen ṡ(t0)
      sdot0 = params_.sdot_start == SlidingRateAtStart::zero ? Real(0)
                                                             : (s_[k] - s_prev_[k]) / h_real_;
      const std::array<Real, 1> z1{sdot0};
      differentiator_[i].reset(s_[k], z1);
      sdot_hat_[k] = sdot0;
    }
    s_t0_[k] = static_cast<double>(s_[k]);
    sdot_t0_[k] = static_cast<double>(sdot0);
    // φ(t0) = s(t0), φ̇(t0) = ṡ(t0): Σ(t0) = 0 (ISSOSM); SSOSM has φ ≡ 0. φ is a function of
    // the time t, designed and evaluated in double
    phi_[i].design(integral ? s_t0_[k] : 0.0, integral ? sdot_t0_[k] : 0.0, t, params_.tf);
    algorithm_[i].reset(s_[k] - real(phi_[i].value(t)));
    const double f0 = params_.perturbation_bound.size() ? params_.perturbation_bound[k] : 0.0;
    const double bound = f0 + (integral ? phi_[i].max_abs_second_derivative() : 0.0);
    margin_[k] = params_.u_max[k] -
                 suboptimal_u_max_bound(params_.alpha_star[k], bound, params_.g1, params_.g2);
  }
  started_ = true;
}

Status SuboptimalController::acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept {
  in_.assign(in);
  const RealInput& x = in_;
  // s = m e + ė, e = q_d − q (36)
  s_ = m_real_.cwiseProduct(x.q_d - x.q) + (x.qdot_d - x.qdot);
  ref_qdot_ = in.reference.qdot;
  ref_qddot_ = in.reference.qddot;
  for (size_t i = 0; i < differentiator_.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    // the differentiator's status is not the command's: s is finite here, and it holds a
    // finite state whatever happens
    if (first_sample_)
      differentiator_[i].reset(s_[k]);
    else
      (void)differentiator_[i].update(s_[k]);
    sdot_hat_[k] = differentiator_[i].z(1);
  }
  if (first_sample_) s_prev_ = s_;
  first_sample_ = false;
  if (!started_ && in.t >= params_.t0 - 0.5 * h_) start(in.t);
  if (started_) {
    u_prev_ = u_;  // what clamp restores (exactly) on a joint it holds
    for (size_t i = 0; i < algorithm_.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      // ξ1 = Σ = s − φ, its rate from the estimate of ṡ (Remark 1)
      xi1_[k] = s_[k] - real(phi_[i].value(in.t));
      const Real xi2 = sdot_hat_[k] - real(phi_[i].derivative(in.t));
      // s̈ = … − w (38): the plant's g is −1, so u̇ is the algorithm's w with the sign flipped
      du_[k] = -h_real_ * algorithm_[i].update(xi1_[k], xi2);
      u_[k] += du_[k];  // u = ∫ w dt (39)
    }
  } else {
    xi1_ = s_;
  }
  s_prev_ = s_;
  u = u_.cast<double>();
  return Status::ok;
}

void SuboptimalController::on_saturation(const Matrix& B, const Vector& tau_u,
                                        const Vector& tau) noexcept {
  if (!started_) return;  // u = 0 is held before t0: nothing integrates yet
  switch (params_.anti_windup) {
    case AntiWindup::none: return;
    case AntiWindup::clamp:
      // eq. (39): u_i holds while this sample's increment pushes τ_i further past its limit;
      // its effect on the torque through (33) is (B Δu)_i
      du_model_ = du_.cast<double>();  // a product with a cast would allocate its temporary
      push_.noalias() = B * du_model_;
      for (Eigen::Index i = 0; i < u_.size(); ++i)
        if (clamp_holds(tau_u[i], params_.torque_limit[i], push_[i])) u_[i] = u_prev_[i];
      return;
    case AntiWindup::back_calculation:
      // eq. (39) with u̇ = w + k_aw B⁻¹(τ − τ_u): the excess torque in u's units through (33)
      push_ = tau - tau_u;
      llt_.compute(B);
      excess_ = llt_.solve(push_);
      u_ += real(h_ * params_.anti_windup_gain) * excess_.cast<Real>();
      return;
  }
}

void SuboptimalController::truth_signals(const JointState& x, const Vector& qddot, const Vector&,
                                        Eigen::Ref<Vector> out) const noexcept {
  out = params_.m.cwiseProduct(ref_qdot_ - x.qdot) + (ref_qddot_ - qddot);  // ṡ of (36)
}

void SuboptimalController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.segment(0, n) = s_.cast<double>();
  out.segment(n, n) = xi1_.cast<double>();
  for (Eigen::Index i = 0; i < n; ++i) out[2 * n + i] = static_cast<double>(algorithm_[size_t(i)].xi_max());
  out.segment(3 * n, n) = sdot_hat_.cast<double>();
  out.segment(4 * n, n) = u_.cast<double>();
}

}  // namespace robosmc
