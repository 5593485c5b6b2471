// Galicki 2015's finite-time TSM controller, eq. (12), (14)–(17), (25)–(26).
#include "robosmc/control/galicki_tsm.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace robosmc {
namespace {

// the real branch x^p = sign(x)|x|^p (Galicki 2015, Section 1)
inline Real rpow(Real x, Real p) noexcept { return std::copysign(std::pow(std::abs(x), p), x); }

MaybeError require_greater(std::string_view name, double v, double lo, std::string_view why) {
  if (std::isfinite(v) && v > lo) return std::nullopt;
  return Error{std::string(name) + " = " + format_number(v) + " must be > " + format_number(lo) + " (" +
               std::string(why) + ")"};
}

}  // namespace

MaybeError GalickiTsmGains::validate(Eigen::Index) const {
  return first_error(require_greater("lambda0", lambda0, 0.0, "Theorem 1"),
                     require_greater("lambda1", lambda1, 0.0, "Theorem 1"),
                     require_greater("lambda2", lambda2, 0.0, "Theorem 1"),
                     require_greater("Lambda", Lambda, 0.0, "Theorem 1"),
                     require_greater("kappa", kappa, 1.0, "Theorem 1"));
}

MaybeError GalickiTsmParams::validate(Eigen::Index dof) const {
  if (auto e = first_error(
          GalickiTsmGains{lambda0, lambda1, lambda2, Lambda, kappa}.validate(dof),
          require_in("beta", beta, 0.0, 1.0, true, true), require_nonnegative("c1", c1),
          require_nonnegative("c2", c2), require_nonnegative("c3", c3),
          require_nonnegative("c4", c4), require_nonnegative("c5", c5),
          require_nonnegative("alpha0_const", alpha0_const),
          require_nonnegative("alpha0_position", alpha0_position),
          require_nonnegative("alpha0_velocity", alpha0_velocity),
          require_nonnegative("alpha1_const", alpha1_const),
          require_nonnegative("alpha1_velocity", alpha1_velocity),
          require_nonnegative("alpha1_acceleration", alpha1_acceleration),
          require_positive("sample_time", sample_time), require_positive("gamma", gamma),
          require_nonnegative("switch_time", switch_time)))
    return e;
  if (std::isnan(m_inv_min) != std::isnan(m_inv_max))
    return Error{"m_inv_min and m_inv_max must both be given or both be NaN (from the model)"};
  if (!std::isnan(m_inv_min)) {
    if (auto e = require_positive("m_inv_min", m_inv_min)) return e;
    if (!(m_inv_max >= m_inv_min) || !std::isfinite(m_inv_max))
      return Error{"m_inv_max = " + format_number(m_inv_max) + " must be finite and >= m_inv_min = " +
                   format_number(m_inv_min)};
  }
  if (!std::isnan(lipschitz))
    if (auto e = require_positive("lipschitz", lipschitz)) return e;
  if (initial_acceleration.size())
    if (auto e = first_error(require_size("initial_acceleration", initial_acceleration, dof),
                             require_finite("initial_acceleration", initial_acceleration)))
      return e;
  if (initial_torque.size())
    if (auto e = first_error(require_size("initial_torque", initial_torque, dof),
                             require_finite("initial_torque", initial_torque)))
      return e;
  return validate_anti_windup(torque_limit, anti_windup, anti_windup_gain, sample_time, dof);
}

MaybeError GalickiTsmController::configure(const GalickiTsmParams& params,
                                           std::unique_ptr<RobotModel> model) {
  if (!model) return Error{"galicki_tsm needs the controller's nominal model"};
  const Eigen::Index n = model->dof();
  if (auto e = params.validate(n)) return e;
  M_ = Mp_ = Mm_ = Matrix::Zero(n, n);

  // λmin, λmax of M⁻¹ over the workspace: given, or sampled from the nominal model
  double lo = params.m_inv_min, hi = params.m_inv_max;
  if (std::isnan(lo)) {
    std::mt19937 rng(20150101u);
    lo = std::numeric_limits<double>::infinity();
    hi = 0.0;
    Vector q(n);
    for (int k = 0; k < 512; ++k) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const double a = std::isfinite(model->q_min()[i]) ? model->q_min()[i] : -M_PI;
        const double b = std::isfinite(model->q_max()[i]) ? model->q_max()[i] : M_PI;
        q[i] = k == 0 ? 0.5 * (a + b) : std::uniform_real_distribution<double>(a, b)(rng);
      }
      model->mass_matrix(q, M_);
      Eigen::SelfAdjointEigenSolver<Matrix> eig(M_, Eigen::EigenvaluesOnly);
      if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0))
        return Error{"galicki_tsm: the nominal model's M(q) is not positive definite"};
      lo = std::min(lo, 1.0 / eig.eigenvalues().maxCoeff());
      hi = std::max(hi, 1.0 / eig.eigenvalues().minCoeff());
    }
  }
  m_inv_min_ = lo;
  m_inv_max_ = hi;
  m_hat_ = 2.0 / (lo + hi);         // Galicki 2015, below eq. (9)
  rho_ = (hi - lo) / (hi + lo);     // ρ < 1 whenever λmin > 0
  if (!(rho_ < 1.0)) return Error{"rho = " + format_number(rho_) + " must be < 1 (eq. (9))"};

  if (params.source == DerivativeSource::differentiator) {
    LevantParams lp;
    lp.order = 2;
    lp.lipschitz = std::isnan(params.lipschitz) ? 1.0 : params.lipschitz;
    if (params.differentiator_gains == DifferentiatorGains::printed)
      lp.lambda = levant_recursive_coefficients(2);  // (1.1, 1.5, 2) as Galicki prints (25)
    lp.discretization = params.differentiator_discretization;
    lp.sample_time = params.sample_time;
    if (auto e = diff_.configure(lp, n)) return with_context(e, "differentiator: ");
  }

  params_ = params;
  set_gains({params.lambda0, params.lambda1, params.lambda2, params.Lambda, params.kappa});
  g_.beta = real(params.beta);
  g_.c1 = real(params.c1);
  g_.c2 = real(params.c2);
  g_.c3 = real(params.c3);
  g_.c4 = real(params.c4);
  g_.c5 = real(params.c5);
  g_.alpha0_const = real(params.alpha0_const);
  g_.alpha0_position = real(params.alpha0_position);
  g_.alpha0_velocity = real(params.alpha0_velocity);
  g_.alpha1_const = real(params.alpha1_const);
  g_.alpha1_velocity = real(params.alpha1_velocity);
  g_.alpha1_acceleration = real(params.alpha1_acceleration);
  g_.h = real(params.sample_time);
  g_.gamma = real(params.gamma);
  g_.anti_windup_gain = real(params.anti_windup_gain);
  g_.m_inv_min = real(m_inv_min_);
  g_.m_inv_max = real(m_inv_max_);
  g_.m_hat = real(m_hat_);
  g_.rho = real(rho_);
  torque_limit_ = params.torque_limit.cast<Real>();
  model_ = std::move(model);
  llt_ = Eigen::LLT<Matrix>(n);
  in_.resize(n);
  for (RealVector* x : {&v_, &integral_, &q0_, &qd_, &qdd_, &e_, &ed_, &edd_, &w_, &s_, &un_, &ur_,
                        &vdot_, &F_real_, &tu_, &dq_})
    *x = RealVector::Zero(n);
  for (Vector* x : {&q_prev_, &qdot_prev_, &qd_model_, &qdd_model_, &F_, &a_now_, &a_prev_, &tmp_,
                    &qp_, &qm_, &vp_, &vm_, &hp_, &hm_, &applied_})
    *x = Vector::Zero(n);
  diff_init_ = {RealVector::Zero(n), RealVector::Zero(n)};
  std::vector<std::string> names;
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("s_" + std::to_string(i));
  names.push_back("K");
  names.push_back("ur_norm");
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("qdot_hat_" + std::to_string(i));
  for (Eigen::Index i = 1; i <= n; ++i) names.push_back("qddot_hat_" + std::to_string(i));
  names.push_back("L");
  set_dof(n, std::move(names));
  std::vector<std::string> truth;
  for (Eigen::Index i = 1; i <= n; ++i) truth.push_back("qdot_" + std::to_string(i));
  for (Eigen::Index i = 1; i <= n; ++i) truth.push_back("qddot_" + std::to_string(i));
  set_truth_signal_names(std::move(truth));
  return std::nullopt;
}

void GalickiTsmController::model_acceleration(const Vector& q, const Vector& qdot,
                                              const Vector& tau, Vector& qddot) noexcept {
  // nominal q̈ = M⁻¹(τ − C q̇ − g), friction left out (unknown to the law)
  model_->mass_matrix(q, M_);
  model_->bias(q, qdot, hp_);
  tmp_ = tau - hp_;
  llt_.compute(M_);
  qddot = llt_.solve(tmp_);
}

void GalickiTsmController::model_rate(const Vector& q, const Vector& qdot,
                                      const Vector& qddot) noexcept {
  // F̂ = d/dt [M(q) q̈ + h(q, q̇)] with q̈ frozen, by central differences along (q̇, q̈)
  const double eps = 1e-6 / (1.0 + qdot.norm() + qddot.norm());
  qp_ = q + eps * qdot;
  qm_ = q - eps * qdot;
  vp_ = qdot + eps * qddot;
  vm_ = qdot - eps * qddot;
  model_->mass_matrix(qp_, Mp_);
  model_->mass_matrix(qm_, Mm_);
  model_->bias(qp_, vp_, hp_);
  model_->bias(qm_, vm_, hm_);
  Mp_ -= Mm_;
  F_.noalias() = Mp_ * qddot;
  F_ += hp_ - hm_;
  F_ /= 2.0 * eps;
}

void GalickiTsmController::do_reset(const JointState& x0, double t0) noexcept {
  if (params_.initial_torque.size())
    v_ = params_.initial_torque.cast<Real>();
  else
    v_.setZero();
  start(x0, t0);
}

void GalickiTsmController::set_gains(const GalickiTsmGains& next) noexcept {
  params_.lambda0 = next.lambda0;
  params_.lambda1 = next.lambda1;
  params_.lambda2 = next.lambda2;
  params_.Lambda = next.Lambda;
  params_.kappa = next.kappa;
  g_.lambda2 = real(next.lambda2);
  g_.Lambda = real(next.Lambda);
  g_.kappa = real(next.kappa);
  g_.l1 = real(std::pow(next.lambda1, 0.6));  // λ1^{3/5} and λ0^{9/7} of (12)
  g_.l0 = real(std::pow(next.lambda0, 9.0 / 7.0));
}

bool GalickiTsmController::seed_command(const JointState& x, double t, const Vector& tau) noexcept {
  v_ = tau.cast<Real>();
  start(x, t);
  return true;
}

void GalickiTsmController::start(const JointState& x0, double t0) noexcept {
  t0_ = t0;
  first_ = true;
  q0_ = x0.q.cast<Real>();
  q_prev_ = x0.q;
  qdot_prev_ = x0.qdot;
  integral_.setZero();
  applied_ = v_.cast<double>();
  gain_ = ur_norm_ = 0;
  limited_ = false;
  s_.setZero();
  qd_ = x0.qdot.cast<Real>();
  // the "good initial guess" of the paper: the nominal q̈ at the initial state and torque
  if (params_.initial_acceleration.size())
    qdd_model_ = params_.initial_acceleration;
  else
    model_acceleration(x0.q, x0.qdot, applied_, qdd_model_);
  qdd_ = qdd_model_.cast<Real>();
  (void)saturate(params_.torque_limit, applied_);
  L_ = std::isnan(params_.lipschitz) ? Real(1) : real(params_.lipschitz);
  if (params_.source == DerivativeSource::differentiator) {
    diff_init_[0] = qd_;
    diff_init_[1] = qdd_;
    diff_.reset(q0_, std::span<const RealVector>(diff_init_.data(), 2));
  }
}

Status GalickiTsmController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  const auto& x = in.measured;
  in_.assign(in);
  const RealInput& xr = in_;
  const GalickiTsmParams& p = params_;
  const RealParams& g = g_;
  const Real h = g.h;

  // ---- q̇, q̈: exact (Theorem 1) or the differentiator (Theorem 2, eq. (25)); the nominal
  // model (F̂, q̈) computes in double
  if (p.source == DerivativeSource::differentiator) {
    // the differentiator's status is not the command's: q is finite and of size dof() here,
    // and it holds a finite state whatever happens
    if (!first_) (void)diff_.update(xr.q, L_);
    qd_ = diff_.z(1);
    qdd_ = diff_.z(2);
    qd_model_ = qd_.cast<double>();
    qdd_model_ = qdd_.cast<double>();
  } else {
    qd_model_ = x.qdot;
    if (!first_) {
      // model q̈ with the held command, plus the unknown part's mean over the last sample
      // the command the plant got: v, or sat(v) with torque limits
      model_acceleration(x.q, x.qdot, applied_, a_now_);
      model_acceleration(q_prev_, qdot_prev_, applied_, a_prev_);
      qdd_model_ = (x.qdot - qdot_prev_) / p.sample_time + 0.5 * (a_now_ - a_prev_);
    }
    q_prev_ = x.q;
    qdot_prev_ = x.qdot;
    qd_ = qd_model_.cast<Real>();
    qdd_ = qdd_model_.cast<Real>();
  }
  first_ = false;

  // ---- manifold (12) and nominal law (15)
  e_ = xr.q - xr.q_d;
  ed_ = qd_ - xr.qdot_d;
  edd_ = qdd_ - xr.qddot_d;
  for (Eigen::Index i = 0; i < e_.size(); ++i)
    w_[i] = g.lambda2 * rpow(edd_[i], Real(0.6)) +
            g.lambda2 * g.l1 *
                rpow(rpow(ed_[i], Real(9.0 / 7.0)) + g.l0 * e_[i], Real(1.0 / 3.0));
  s_ = edd_ + integral_;
  for (Eigen::Index i = 0; i < e_.size(); ++i)
    un_[i] = xr.qdddot_d[i] - w_[i] - g.Lambda * rpow(s_[i], g.beta);  // eq. (15)

  // ---- bounds: F̂, E (5), W (10), α0, α1 (Section 4)
  model_rate(x.q, qd_model_, qdd_model_);
  F_real_ = F_.cast<Real>();
  const Real nqd = qd_.norm(), nqdd = qdd_.norm();
  dq_ = xr.q - q0_;
  const Real alpha0 = g.alpha0_const + g.alpha0_position * dq_.norm() + g.alpha0_velocity * nqd;
  const Real alpha1 = g.alpha1_const + g.alpha1_velocity * nqd + g.alpha1_acceleration * nqdd;
  const Real E = g.c3 * nqd * nqdd + g.c4 * nqd * nqd * nqd + g.c5 * nqd + alpha1;
  const Real nF = F_real_.norm();
  const Real W = g.m_inv_max * (nF + E);
  const Real nun = un_.norm();

  // ---- robust term (16): literal unit vector or its implicit discretization
  const Real amp = g.kappa / (1 - g.rho);
  gain_ = amp * (g.rho * nun + W);
  const Real ns = s_.norm();
  const Real denom =
      p.robust_term == RobustTermDiscretization::literal ? ns : std::max(ns, g.gamma * h * gain_);
  if (denom > 0)
    ur_ = (-gain_ / denom) * s_;
  else
    ur_.setZero();
  ur_norm_ = ur_.norm();

  // ---- dynamic computed torque (17), concatenated with v′ for t − t0 < T′ (26)
  vdot_ = g.m_hat * (un_ + ur_) + F_real_;
  if (in.t - t0_ >= p.switch_time) {
    if (p.torque_limit.size()) {
      protected_step(h);
    } else {
      v_ += h * vdot_;      // eq. (17): v = ∫ v̇
      integral_ += h * w_;  // eq. (12): I = ∫ w
    }
  }

  // ---- the differentiator's gain for the next step: L = L′ + L″ (Section 3)
  if (std::isnan(p.lipschitz)) {
    const Real Lp = g.m_inv_max * ((nun * (1 + amp) + W) / g.m_inv_min + nF);
    const Real Lpp =
        g.m_inv_max * (g.c3 * nqd * g.m_inv_max * (v_.norm() + g.c1 * nqd * nqd + g.c2 + alpha0) +
                       g.c4 * nqd * nqd * nqd + g.c5 * nqd + alpha1);
    L_ = Lp + Lpp;
  }
  applied_ = v_.cast<double>();
  if (!p.torque_limit.size()) {
    tau = applied_;
    return Status::ok;
  }
  // saturated: the command was clipped, or the law's own τ_u was beyond a limit
  const bool clipped = saturate(p.torque_limit, applied_);
  tau = applied_;
  return clipped || limited_ ? Status::saturated : Status::ok;
}

void GalickiTsmController::protected_step(Real h) noexcept {
  const GalickiTsmParams& p = params_;
  tu_ = v_ + h * vdot_;  // the unsaturated command τ_u of eq. (17)
  limited_ = false;
  for (Eigen::Index i = 0; i < v_.size(); ++i) {
    const Real lim = torque_limit_[i], tu = tu_[i];
    limited_ = limited_ || std::abs(tu) > lim;
    switch (p.anti_windup) {
      case AntiWindup::none:
        v_[i] = tu;
        integral_[i] += h * w_[i];
        break;
      case AntiWindup::clamp:
        // eq. (17): v stops at the limit while v̇ pushes τ_u further past it
        v_[i] = clamp_holds(tu, lim, vdot_[i]) ? std::clamp(tu, -lim, lim) : tu;
        // eq. (12): I's increment h w lowers the command (u_n has −Λ s^β, s = ë + I)
        if (!clamp_holds(tu, lim, -w_[i])) integral_[i] += h * w_[i];
        break;
      case AntiWindup::back_calculation: {
        const Real k_aw = g_.anti_windup_gain;
        const Real excess = std::clamp(tu, -lim, lim) - tu;  // τ − τ_u
        v_[i] = tu + h * k_aw * excess;                              // eq. (17)
        integral_[i] += h * (w_[i] - k_aw * excess / g_.m_hat);      // eq. (12)
        break;
      }
    }
  }
}

void GalickiTsmController::truth_signals(const JointState& x, const Vector& qddot, const Vector&,
                                         Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = x.qdot;
  out.segment(n, n) = qddot;
}

void GalickiTsmController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = s_.cast<double>();
  out[n] = static_cast<double>(gain_);
  out[n + 1] = static_cast<double>(ur_norm_);
  out.segment(n + 2, n) = qd_.cast<double>();
  out.segment(2 * n + 2, n) = qdd_.cast<double>();
  out[3 * n + 2] = static_cast<double>(L_);
}

}  // namespace robosmc
