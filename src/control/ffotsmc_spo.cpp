// Wang 2020: FFOTSMC family with the sliding perturbation observer, eqs. (14), (18), (27).
#include "robosmc/control/ffotsmc_spo.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "robosmc/fractional/composite.hpp"
#include "sign.hpp"

namespace robosmc {
namespace {

using control_detail::sgn;

// sig(x)^r = sign(x)|x|^r, real branch (Wang 2020, after eq. (18))
inline Real sig(Real x, Real r) noexcept {
  if (x == 0) return 0;
  return std::copysign(std::pow(std::abs(x), r), x);
}

struct Preset {
  std::string_view name;
  double beta, alpha, r1, r2;
};
// Wang 2020, Table 1
constexpr Preset kPresets[] = {{"SMCSPO", 1.0, 1.0, 1.0, 1.0},
                               {"TSMCSPO", 1.0, 1.0, 0.9, 0.9},
                               {"FOSMCSPO", 1.0, 0.7, 1.0, 1.0},
                               {"FOTSMCSPO", 1.0, 0.7, 0.9, 0.9},
                               {"FFOTSMCSPO", 0.9, 0.7, 0.9, 0.9}};

}  // namespace

std::string_view to_string(FractionalMemory m) noexcept {
  switch (m) {
    case FractionalMemory::window: return "window";
    case FractionalMemory::full: return "full";
    case FractionalMemory::fast: return "fast";
  }
  return "unknown";
}

MaybeError FfotsmcSpoParams::apply_preset(std::string_view name) {
  for (const auto& p : kPresets)
    if (p.name == name) {
      const Eigen::Index n = eta.size();
      beta = Vector::Constant(n, p.beta);
      alpha = Vector::Constant(n, p.alpha);
      r1 = Vector::Constant(n, p.r1);
      r2 = Vector::Constant(n, p.r2);
      return std::nullopt;
    }
  std::string known;
  for (auto k : kWangPresets) known += (known.empty() ? "" : ", ") + std::string(k);
  return Error{"preset = '" + std::string(name) + "' must be one of " + known};
}

MaybeError FfotsmcSpoParams::preset(std::string_view name, Eigen::Index dof,
                                    FfotsmcSpoParams& out) {
  if (dof < 1) return Error{"dof = " + std::to_string(dof) + " must be >= 1"};
  FfotsmcSpoParams p;
  // Wang 2020, §4.1: λ1 = η = 10, k1 = 20, k2 = 0.35, k3 = 0.01
  p.lambda1 = Vector::Constant(dof, 10.0);
  p.eta = Vector::Constant(dof, 10.0);
  p.k1 = Vector::Constant(dof, 20.0);
  p.k2 = Vector::Constant(dof, 0.35);
  p.k3 = Vector::Constant(dof, 0.01);
  p.m_o = Vector::Ones(dof);
  p.c_o = Vector::Zero(dof);
  if (auto err = p.apply_preset(name)) return err;
  out = std::move(p);
  return std::nullopt;
}

SpoParams FfotsmcSpoParams::observer(Eigen::Index j) const {
  SpoParams o;
  o.eta = eta[j];
  o.epsilon0 = epsilon0.size() ? epsilon0[j] : 1e-3;
  // stand-ins (NOTES.md §1): g1/ε0 = 10 η², g2/g1 = 4 η²
  o.g1 = g1.size() ? g1[j] : 10.0 * eta[j] * eta[j] * o.epsilon0;
  o.g2 = g2.size() ? g2[j] : 4.0 * eta[j] * eta[j] * o.g1;
  o.sample_time = sample_time;
  o.method = spo_method;
  o.feed = spo_feed;
  o.substeps = spo_substeps;
  return o;
}

MaybeError FfotsmcSpoGains::validate(Eigen::Index n) const {
  return first_error(require_size("lambda1", lambda1, n), require_size("k1", k1, n),
                     require_size("k2", k2, n), require_size("k3", k3, n),
                     require_positive("lambda1", lambda1), require_positive("k1", k1),
                     require_positive("k2", k2), require_positive("k3", k3));
}

MaybeError FfotsmcSpoParams::validate(Eigen::Index n) const {
  if (n <= 0) return Error{"dof = " + std::to_string(n) + " must be > 0"};
  if (auto err = first_error(
          require_size("beta", beta, n), require_size("alpha", alpha, n),
          require_size("r1", r1, n), require_size("r2", r2, n),
          require_size("lambda1", lambda1, n), require_size("eta", eta, n),
          require_size("k1", k1, n), require_size("k2", k2, n), require_size("k3", k3, n),
          require_size("m_o", m_o, n), require_size("c_o", c_o, n),
          require_in("beta", beta, 0.5, 1.0, true, false),
          require_in("alpha", alpha, 0.0, 1.0, true, false),
          require_in("r1", r1, 0.0, 1.0, true, false), require_in("r2", r2, 0.0, 1.0, true, false),
          require_positive("lambda1", lambda1), require_positive("eta", eta),
          require_positive("k1", k1), require_positive("k2", k2), require_positive("k3", k3),
          require_positive("m_o", m_o), require_nonnegative("c_o", c_o),
          require_positive("sample_time", sample_time)))
    return err;
  for (const auto* v : {&g1, &g2, &epsilon0})
    if (v->size() && v->size() != n)
      return Error{std::string(v == &g1 ? "g1" : v == &g2 ? "g2" : "epsilon0") + " has " +
                   std::to_string(v->size()) + " elements, expected " + std::to_string(n) +
                   " (or none for the stand-in)"};
  if (torque_limit.size()) {
    if (auto err = first_error(require_size("torque_limit", torque_limit, n),
                               require_positive("torque_limit", torque_limit)))
      return err;
  }
  if (anti_windup == AntiWindup::back_calculation)
    return Error{"anti_windup = back_calculation is not offered by ffotsmc_spo (its fractional "
                 "operators keep no state to correct): use none or clamp"};
  if (auto err = validate_anti_windup(torque_limit, anti_windup, anti_windup_gain, sample_time, n))
    return err;
  if (memory == FractionalMemory::window && (window_terms < 1 || window_terms > 100000))
    return Error{"window_terms = " + std::to_string(window_terms) + " must be in [1, 100000]"};
  if (memory != FractionalMemory::window)
    if (auto err = require_positive("memory_duration", memory_duration)) return err;
  // checked here under its own name (the observer's message says "substeps")
  if (spo_substeps < 1 || spo_substeps > 1000)
    return Error{"spo_substeps = " + std::to_string(spo_substeps) + " must be in [1, 1000]"};
  for (Eigen::Index j = 0; j < n; ++j)
    if (auto err = observer(j).validate())
      return Error{"observer of joint " + std::to_string(j) + ": " + err->message};
  return std::nullopt;
}

MaybeError FfotsmcSpoController::Operators::configure(const std::vector<GlParams>& joints,
                                                      bool use_fast, double tolerance) {
  fast = use_fast;
  if (fast) {
    std::vector<SoeParams> channels(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const GlParams& p = joints[j];
      channels[j].order = p.order;
      channels[j].sample_time = p.sample_time;
      channels[j].tolerance = tolerance;
      channels[j].max_history =
          static_cast<std::size_t>(std::lround(p.memory.max_duration / p.sample_time)) + 1;
      channels[j].caputo = p.caputo;
    }
    soe_in = soe_out = Vector::Zero(static_cast<Eigen::Index>(joints.size()));
    return soe.configure(channels, std::nullopt, "joint");
  }
  gl.assign(joints.size(), GrunwaldLetnikov{});
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (auto err = gl[j].configure(joints[j]))
      return with_context(err, "joint " + std::to_string(j) + ": ");
  return std::nullopt;
}

void FfotsmcSpoController::Operators::reset(const RealVector& initial) noexcept {
  if (fast) {
    soe_in = initial.cast<double>();
    soe.reset(std::span<const double>(soe_in.data(), static_cast<std::size_t>(soe_in.size())));
    return;
  }
  for (std::size_t j = 0; j < gl.size(); ++j) gl[j].reset(initial[static_cast<Eigen::Index>(j)]);
}

void FfotsmcSpoController::Operators::reset(Real initial) noexcept {
  if (fast) {
    soe.reset(static_cast<double>(initial));
    return;
  }
  for (auto& op : gl) op.reset(initial);
}

void FfotsmcSpoController::Operators::update(const RealVector& samples,
                                             RealVector& out) noexcept {
  if (fast) {
    soe_in = samples.cast<double>();
    soe.update(std::span<const double>(soe_in.data(), static_cast<std::size_t>(soe_in.size())),
               std::span<double>(soe_out.data(), static_cast<std::size_t>(soe_out.size())));
    out = soe_out.cast<Real>();
    return;
  }
  for (std::size_t j = 0; j < gl.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    out[i] = gl[j].update(samples[i]);
  }
}

MaybeError FfotsmcSpoController::configure(const FfotsmcSpoParams& params,
                                           std::unique_ptr<RobotModel> model) {
  if (auto err = params.validate(params.eta.size())) return err;
  const Eigen::Index n = params.eta.size();
  if (params.model_feedforward && !model)
    return Error{"model_feedforward = true needs the controller's nominal model"};
  if (params.model_feedforward && model->dof() != n)
    return Error{"model_feedforward: the nominal model has " + std::to_string(model->dof()) +
                 " joints, the gains " + std::to_string(n)};
  const double h = params.sample_time;
  const bool fast = params.memory == FractionalMemory::fast;
  const GlMemory memory = params.memory == FractionalMemory::window
                              ? GlMemory::window(params.window_terms)
                              : GlMemory::full(params.memory_duration);
  std::vector<SlidingPerturbationObserver> spo(static_cast<std::size_t>(n));
  std::vector<GlParams> ps(spo.size()), pr(spo.size()), pc(spo.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (auto err = spo[u].configure(params.observer(j)))
      return with_context(err, "joint " + std::to_string(j) + ": ");
    ps[u].order = params.alpha[j];  // Caputo D^α e, eq. (18) with Property 2
    ps[u].sample_time = h;
    ps[u].memory = memory;
    ps[u].caputo = true;
    pr[u] = ps[u];  // Riemann–Liouville D^{2−β−α}, eq. (27)
    pr[u].order = 2.0 - params.beta[j] - params.alpha[j];
    pr[u].caputo = false;
    pc[u] = composite_gl_params(params.alpha[j], h, memory);  // D¹D^{−α}D¹
    pc[u].caputo = true;
  }
  Operators surface, reaching, composite;
  if (auto err = surface.configure(ps, fast, params.fast_tolerance))
    return with_context(err, "D^alpha: ");
  if (auto err = reaching.configure(pr, fast, params.fast_tolerance))
    return with_context(err, "D^(2-beta-alpha): ");
  if (auto err = composite.configure(pc, fast, params.fast_tolerance))
    return with_context(err, "D^1 D^-alpha D^1: ");
  params_ = params;
  spo_ = std::move(spo);
  surface_ = std::move(surface);
  reaching_ = std::move(reaching);
  composite_ = std::move(composite);
  lambda1_ = params.lambda1.cast<Real>();
  r1_ = params.r1.cast<Real>();
  r2_ = params.r2.cast<Real>();
  k1_ = params.k1.cast<Real>();
  k2_ = params.k2.cast<Real>();
  k3_ = params.k3.cast<Real>();
  eta_ = params.eta.cast<Real>();
  m_o_ = params.m_o.cast<Real>();
  c_o_ = params.c_o.cast<Real>();
  torque_limit_ = params.torque_limit.cast<Real>();
  in_.resize(n);
  s_ = RealVector::Zero(n);
  psi_hat_ = RealVector::Zero(n);
  ubar_ = RealVector::Zero(n);
  std::vector<std::string> names;
  for (Eigen::Index j = 1; j <= n; ++j) names.push_back("s_" + std::to_string(j));
  for (Eigen::Index j = 1; j <= n; ++j) names.push_back("psi_hat_" + std::to_string(j));
  set_dof(n, std::move(names));
  for (RealVector* v : {&e_, &f_, &reach_in_, &reach_, &composite_out_, &reach_held_, &sat_dir_})
    *v = RealVector::Zero(n);
  accel_ = tau_ff_ = Vector::Zero(n);
  model_ = params.model_feedforward ? std::move(model) : nullptr;
  std::vector<std::string> truth;
  for (Eigen::Index j = 1; j <= n; ++j) truth.push_back("psi_" + std::to_string(j));
  set_truth_signal_names(std::move(truth));
  first_ = true;
  return std::nullopt;
}

void FfotsmcSpoController::do_reset(const JointState& x0, double) noexcept {
  for (Eigen::Index j = 0; j < dof(); ++j)
    spo_[static_cast<std::size_t>(j)].reset(real(x0.q[j]), real(x0.qdot[j]), 0);
  s_.setZero();
  psi_hat_.setZero();
  ubar_.setZero();
  reach_held_.setZero();
  sat_dir_.setZero();
  first_ = true;  // the operators start at the first sample, which brings e(t0)
}

void FfotsmcSpoController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index n = dof();
  out.head(n) = s_.cast<double>();
  out.segment(n, n) = psi_hat_.cast<double>();
}

void FfotsmcSpoController::truth_signals(const JointState& x, const Vector& qddot,
                                         const Vector& tau, Eigen::Ref<Vector> out) const noexcept {
  // Wang 2020, eq. (2)/(4): ẍ = M_o⁻¹(τ − C_o ẋ) + Ψ; with the feed-forward, ẍ = η ū + Ψ
  if (model_) {
    out = qddot - params_.eta.cwiseProduct(ubar_.cast<double>());
    return;
  }
  out = qddot - (tau - params_.c_o.cwiseProduct(x.qdot)).cwiseQuotient(params_.m_o);
}

Status FfotsmcSpoController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  in_.assign(in);
  const RealInput& x = in_;
  const FfotsmcSpoParams& p = params_;
  const Eigen::Index n = dof();
  // the operators of all joints advance together (one SoeBank call each with fast memory)
  for (Eigen::Index j = 0; j < n; ++j) {
    e_[j] = x.q[j] - x.q_d[j];  // eq. (5)
    f_[j] = lambda1_[j] * sig(e_[j], r1_[j]);
  }
  if (first_) {
    surface_.reset(e_);
    reaching_.reset(Real(0));
    composite_.reset(f_);
  } else {
    // the observer advances over the last sample with the ū it was given; its status is not
    // the command's (the inputs are finite here, and it holds a finite Ψ̂ whatever happens)
    for (Eigen::Index j = 0; j < n; ++j) {
      auto& spo = spo_[static_cast<std::size_t>(j)];
      (void)spo.update(x.q[j], ubar_[j], x.qdot[j]);
      psi_hat_[j] = spo.psi_hat();
    }
  }
  // Wang 2020, eq. (18)
  surface_.update(e_, s_);
  s_ += f_;
  // eq. (27)
  for (Eigen::Index j = 0; j < n; ++j)
    reach_in_[j] = -k1_[j] * s_[j] - k2_[j] * sig(s_[j], r2_[j]);
  if (p.anti_windup == AntiWindup::clamp) {
    // the memory operator D^{2−β−α} of (27): while the last command was clipped, its input may
    // not move further towards the limit (ū, so τ, grows with it: M_o η > 0)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (sat_dir_[j] != 0 && sat_dir_[j] * (reach_in_[j] - reach_held_[j]) > 0)
        reach_in_[j] = reach_held_[j];
      reach_held_[j] = reach_in_[j];
    }
  }
  reaching_.update(reach_in_, reach_);
  composite_.update(f_, composite_out_);
  first_ = false;
  if (model_) return feedforward_torque(in, tau);
  Status status = Status::ok;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Real s = s_[j];
    Real ubar =
        (reach_[j] - composite_out_[j] - psi_hat_[j] + x.qddot_d[j] - k3_[j] * sgn(s)) / eta_[j];
    // eq. (14): τ = M_o η ū + C_o ẋ
    Real t = m_o_[j] * eta_[j] * ubar + c_o_[j] * x.qdot[j];
    if (p.torque_limit.size()) sat_dir_[j] = 0;
    if (p.torque_limit.size() && std::abs(t) > torque_limit_[j]) {
      sat_dir_[j] = t > 0 ? Real(1) : Real(-1);
      t = std::copysign(torque_limit_[j], t);
      ubar = (t - c_o_[j] * x.qdot[j]) / (m_o_[j] * eta_[j]);  // what the SPO must be told
      status = Status::saturated;
    }
    tau[j] = static_cast<double>(t);
    ubar_[j] = std::isfinite(ubar) ? ubar : Real(0);
  }
  return status;
}

void FfotsmcSpoController::command_applied(const ControlInput& in,
                                           Eigen::Ref<const Vector> tau) noexcept {
  const FfotsmcSpoParams& p = params_;
  const Vector& qdot = in.measured.qdot;
  if (model_) {
    tau_ff_ = tau;
    model_->forward_dynamics(in.measured.q, qdot, tau_ff_, accel_);
  }
  for (Eigen::Index j = 0; j < dof(); ++j) {
    // ū of τ: (14) inverted, or the model's acceleration over η (feed-forward); in double, as
    // the applied τ is
    const double ubar = model_ ? accel_[j] / p.eta[j]
                               : (tau[j] - p.c_o[j] * qdot[j]) / (p.m_o[j] * p.eta[j]);
    ubar_[j] = std::isfinite(ubar) ? real(ubar) : Real(0);
  }
}

Status FfotsmcSpoController::feedforward_torque(const ControlInput& in,
                                               Eigen::Ref<Vector> tau) noexcept {
  const auto& x = in.measured;
  const FfotsmcSpoParams& p = params_;
  const Eigen::Index n = dof();
  // ū of eq. (27) (the same as with (14)), then τ = M̂(q) η ū + ĥ(q, q̇) (NOT IN THE PAPER); the
  // model computes in double
  for (Eigen::Index j = 0; j < n; ++j) {
    const Real ubar = (reach_[j] - composite_out_[j] - psi_hat_[j] + in_.qddot_d[j] -
                       k3_[j] * sgn(s_[j])) /
                      eta_[j];
    accel_[j] = static_cast<double>(eta_[j] * ubar);
  }
  model_->inverse_dynamics(x.q, x.qdot, accel_, tau_ff_);
  Status status = Status::ok;
  if (p.torque_limit.size()) {
    bool clipped = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      sat_dir_[j] = 0;
      if (std::abs(tau_ff_[j]) > p.torque_limit[j]) {
        sat_dir_[j] = tau_ff_[j] > 0.0 ? Real(1) : Real(-1);
        tau_ff_[j] = std::copysign(p.torque_limit[j], tau_ff_[j]);
        clipped = true;
      }
    }
    if (clipped) {  // what the SPO must be told: the acceleration the clipped torque gives
      model_->forward_dynamics(x.q, x.qdot, tau_ff_, accel_);
      status = Status::saturated;
    }
  }
  tau = tau_ff_;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Real ubar = real(accel_[j]) / eta_[j];
    ubar_[j] = std::isfinite(ubar) ? ubar : Real(0);
  }
  return status;
}

}  // namespace robosmc
