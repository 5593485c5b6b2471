#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robosmc/sim/plant.hpp"

namespace robosmc {
namespace {

// Dormand–Prince 5(4): Hairer, Nørsett & Wanner, Solving ODEs I, Table II.5.2; the error
// coefficients e = b − b̂ and the dense output d of their code dopri5
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                 a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0,
                 a75 = -2187.0 / 6784.0, a76 = 11.0 / 84.0;
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                 e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

constexpr double kShortestStep = 1e-9;  // × the sample time
constexpr long kMaxStepsPerSample = 1'000'000;

double sign_of(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

}  // namespace

MaybeError AnalyticIntegrator::validate() const {
  if (!(tolerance > 0.0 && tolerance <= 1e-3))
    return Error{"tolerance = " + format_number(tolerance) + " must be in (0, 1e-3]"};
  return std::nullopt;
}

AnalyticPlant::AnalyticPlant(std::unique_ptr<RobotModel> model) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("AnalyticPlant needs a model");
  const Eigen::Index n = model_->dof();
  x_ = JointState(n);
  stage_ = JointState(n);
  for (Vector* v : {&k1q_, &k2q_, &k3q_, &k4q_, &k1v_, &k2v_, &k3v_, &k4v_, &torque_, &accel_,
                    &mode_, &hold_, &mode_save_, &g1_})
    *v = Vector::Zero(n);
  for (Vector* v : {&y0_, &y1_, &yt_, &dy_, &err_}) *v = Vector::Zero(2 * n);
  k_ = Matrix::Zero(2 * n, 7);
  dense_ = Matrix::Zero(2 * n, 5);
  m_ = minv_ = a_ss_ = Matrix::Identity(n, n);
  llt_.compute(m_);  // sized, and every member set (see RobotModel::init_dof)
  stuck_.reserve(static_cast<std::size_t>(n));
}

std::string AnalyticPlant::integrator() const {
  if (integrator_.type == AnalyticIntegrator::Type::rk4) return "rk4";
  return "dopri5 (tolerance " + format_number(integrator_.tolerance) + ")";
}

MaybeError AnalyticPlant::set_timing(double sample_time, int substeps) {
  if (auto err = require_positive("sample_time", sample_time)) return err;
  if (substeps < 1) return Error{"substeps = " + std::to_string(substeps) + " must be >= 1"};
  substeps_ = substeps;
  sample_time_ = sample_time;
  dt_ = sample_time / substeps;
  return std::nullopt;
}

MaybeError AnalyticPlant::set_integrator(const AnalyticIntegrator& integrator) {
  if (auto err = integrator.validate()) return err;
  integrator_ = integrator;
  return std::nullopt;
}

void AnalyticPlant::reset(const JointState& x0) {
  x_ = x0;
  h_ = 0.0;
  modes_ready_ = false;
  counts_ = {};
}

void AnalyticPlant::derivative(double t, const JointState& x, const Vector& tau,
                               const ExternalInput& external, Eigen::Ref<Vector> qddot) noexcept {
  torque_.setZero();
  accel_.setZero();
  external.evaluate(t, x, torque_, accel_);
  torque_ += tau;
  model_->forward_dynamics(x.q, x.qdot, torque_, qddot);
  qddot += accel_;
}

void AnalyticPlant::advance(double t, const Vector& tau, const ExternalInput& external) noexcept {
  if (integrator_.type == AnalyticIntegrator::Type::dopri5)
    advance_dopri5(t, tau, external);
  else
    advance_rk4(t, tau, external);
}

void AnalyticPlant::acceleration(double t, const Vector& tau, const ExternalInput& external,
                                 Eigen::Ref<Vector> qddot) noexcept {
  if (integrator_.type == AnalyticIntegrator::Type::rk4) {
    derivative(t, x_, tau, external, qddot);
    return;
  }
  // the modes this command would give, without changing the plant's (or its counts: this is a
  // query, not integration work)
  const Eigen::Index n = model_->dof();
  const IntegratorCounts counts = counts_;
  yt_ << x_.q, x_.qdot;
  mode_save_ = mode_;
  if (!modes_ready_)
    for (Eigen::Index i = 0; i < n; ++i) mode_[i] = sign_of(x_.qdot[i]);
  resolve_modes(t, yt_, tau, external);
  rhs(t, yt_, tau, external, dy_);
  qddot = dy_.tail(n);
  mode_ = mode_save_;
  counts_ = counts;
}

void AnalyticPlant::advance_rk4(double t, const Vector& tau,
                                const ExternalInput& external) noexcept {
  const double h = dt_;
  for (int s = 0; s < substeps_; ++s) {
    const double ts = t + s * h;
    // classic RK4 on (q, q̇)
    k1q_ = x_.qdot;
    derivative(ts, x_, tau, external, k1v_);
    stage_.q = x_.q + 0.5 * h * k1q_;
    stage_.qdot = x_.qdot + 0.5 * h * k1v_;
    k2q_ = stage_.qdot;
    derivative(ts + 0.5 * h, stage_, tau, external, k2v_);
    stage_.q = x_.q + 0.5 * h * k2q_;
    stage_.qdot = x_.qdot + 0.5 * h * k2v_;
    k3q_ = stage_.qdot;
    derivative(ts + 0.5 * h, stage_, tau, external, k3v_);
    stage_.q = x_.q + h * k3q_;
    stage_.qdot = x_.qdot + h * k3v_;
    k4q_ = stage_.qdot;
    derivative(ts + h, stage_, tau, external, k4v_);
    x_.q += (h / 6.0) * (k1q_ + 2.0 * k2q_ + 2.0 * k3q_ + k4q_);
    x_.qdot += (h / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
  }
}

void AnalyticPlant::rhs(double t, const Vector& y, const Vector& tau, const ExternalInput& external,
                        Eigen::Ref<Vector> dy) noexcept {
  ++counts_.evaluations;
  const Eigen::Index n = model_->dof();
  stage_.q = y.head(n);
  stage_.qdot = y.tail(n);
  torque_.setZero();
  accel_.setZero();
  external.evaluate(t, stage_, torque_, accel_);
  torque_ += tau;
  const Vector& fc = model_->coulomb_friction();
  stuck_.clear();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(fc[i] > 0.0)) continue;
    // the model applies F_c sign(q̇_i); the mode's friction replaces it (a stuck joint has
    // q̇_i = 0, so neither applies and the holding torque is found below)
    torque_[i] += fc[i] * (sign_of(stage_.qdot[i]) - mode_[i]);
    if (mode_[i] == 0.0) stuck_.push_back(i);
  }
  auto qddot = dy.tail(n);
  model_->forward_dynamics(stage_.q, stage_.qdot, torque_, qddot);
  qddot += accel_;
  dy.head(n) = stage_.qdot;
  if (stuck_.empty()) return;
  // the holding friction φ_S of the stuck joints: q̈ = q̈₀ − M⁻¹ E_S φ_S with q̈_S = 0, i.e.
  // (M⁻¹)_SS φ_S = q̈₀_S, an SPD system (a principal block of M⁻¹)
  model_->mass_matrix(stage_.q, m_);
  llt_.compute(m_);
  minv_.setIdentity();
  llt_.solveInPlace(minv_);
  const std::size_t m = stuck_.size();
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b)
      a_ss_(Eigen::Index(a), Eigen::Index(b)) = minv_(stuck_[a], stuck_[b]);
    hold_[stuck_[a]] = qddot[stuck_[a]];
  }
  // Cholesky of the m × m block in place, then the two triangular solves on hold_[S]
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Index K = Eigen::Index(k);
    double d = a_ss_(K, K);
    for (std::size_t j = 0; j < k; ++j) d -= a_ss_(K, Eigen::Index(j)) * a_ss_(K, Eigen::Index(j));
    d = std::sqrt(std::max(d, 0.0));
    a_ss_(K, K) = d;
    for (std::size_t i = k + 1; i < m; ++i) {
      const Eigen::Index I = Eigen::Index(i);
      double v = a_ss_(I, K);
      for (std::size_t j = 0; j < k; ++j)
        v -= a_ss_(I, Eigen::Index(j)) * a_ss_(K, Eigen::Index(j));
      a_ss_(I, K) = d > 0.0 ? v / d : 0.0;
    }
  }
  for (std::size_t i = 0; i < m; ++i) {  // L z = q̈₀_S
    double v = hold_[stuck_[i]];
    for (std::size_t j = 0; j < i; ++j)
      v -= a_ss_(Eigen::Index(i), Eigen::Index(j)) * hold_[stuck_[j]];
    const double d = a_ss_(Eigen::Index(i), Eigen::Index(i));
    hold_[stuck_[i]] = d > 0.0 ? v / d : 0.0;
  }
  for (std::size_t i = m; i-- > 0;) {  // Lᵀ φ = z
    double v = hold_[stuck_[i]];
    for (std::size_t j = i + 1; j < m; ++j)
      v -= a_ss_(Eigen::Index(j), Eigen::Index(i)) * hold_[stuck_[j]];
    const double d = a_ss_(Eigen::Index(i), Eigen::Index(i));
    hold_[stuck_[i]] = d > 0.0 ? v / d : 0.0;
  }
  for (std::size_t a = 0; a < m; ++a) qddot -= minv_.col(stuck_[a]) * hold_[stuck_[a]];
  for (const Eigen::Index i : stuck_) qddot[i] = 0.0;
}

double AnalyticPlant::dopri_step(double t, double h, const Vector& tau,
                                 const ExternalInput& external) noexcept {
  const auto k = [this](int j) { return k_.col(j); };
  yt_ = y0_ + h * a21 * k(0);
  rhs(t + c2 * h, yt_, tau, external, k(1));
  yt_ = y0_ + h * (a31 * k(0) + a32 * k(1));
  rhs(t + c3 * h, yt_, tau, external, k(2));
  yt_ = y0_ + h * (a41 * k(0) + a42 * k(1) + a43 * k(2));
  rhs(t + c4 * h, yt_, tau, external, k(3));
  yt_ = y0_ + h * (a51 * k(0) + a52 * k(1) + a53 * k(2) + a54 * k(3));
  rhs(t + c5 * h, yt_, tau, external, k(4));
  yt_ = y0_ + h * (a61 * k(0) + a62 * k(1) + a63 * k(2) + a64 * k(3) + a65 * k(4));
  rhs(t + h, yt_, tau, external, k(5));
  y1_ = y0_ + h * (a71 * k(0) + a73 * k(2) + a74 * k(3) + a75 * k(4) + a76 * k(5));
  rhs(t + h, y1_, tau, external, k(6));  // first stage of the next step (FSAL)
  err_ = h * (e1 * k(0) + e3 * k(2) + e4 * k(3) + e5 * k(4) + e6 * k(5) + e7 * k(6));
  double sum = 0.0;
  const double tol = integrator_.tolerance;
  for (Eigen::Index i = 0; i < err_.size(); ++i) {
    const double scale = tol * (1.0 + std::max(std::abs(y0_[i]), std::abs(y1_[i])));
    sum += (err_[i] / scale) * (err_[i] / scale);
  }
  // dense output (dopri5's contd5): y(t + θh) = r0 + θ(r1 + (1−θ)(r2 + θ(r3 + (1−θ) r4)))
  dense_.col(0) = y0_;
  dense_.col(1) = y1_ - y0_;
  dense_.col(2) = h * k(0) - dense_.col(1);
  dense_.col(3) = dense_.col(1) - h * k(6) - dense_.col(2);
  dense_.col(4) = h * (d1 * k(0) + d3 * k(2) + d4 * k(3) + d5 * k(4) + d6 * k(5) + d7 * k(6));
  return std::sqrt(sum / static_cast<double>(err_.size()));
}

void AnalyticPlant::dense(double theta, Eigen::Ref<Vector> y) const noexcept {
  const double one = 1.0 - theta;
  y = dense_.col(0) +
      theta *
          (dense_.col(1) + one * (dense_.col(2) + theta * (dense_.col(3) + one * dense_.col(4))));
}

bool AnalyticPlant::resolve_modes(double t, const Vector& y, const Vector& tau,
                                  const ExternalInput& external) noexcept {
  const Eigen::Index n = model_->dof();
  const Vector& fc = model_->coulomb_friction();
  // one joint at a time, the one whose holding torque exceeds F_c most: releasing a joint
  // changes the torque that holds the others
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    rhs(t, y, tau, external, dy_);
    Eigen::Index worst = -1;
    double excess = 0.0;
    for (const Eigen::Index i : stuck_)
      if (std::abs(hold_[i]) - fc[i] > excess) excess = std::abs(hold_[i]) - fc[i], worst = i;
    if (worst < 0) return true;  // dy_ is the derivative under these modes
    mode_[worst] = sign_of(hold_[worst]);
  }
  return false;
}

double AnalyticPlant::event_function(Eigen::Index i, double t, const Vector& y, const Vector& tau,
                                     const ExternalInput& external) noexcept {
  const Eigen::Index n = model_->dof();
  if (mode_[i] != 0.0) return mode_[i] * y[n + i];  // sliding: until q̇_i reaches 0
  rhs(t, y, tau, external, dy_);                    // stuck: while |φ_i| <= F_c
  return model_->coulomb_friction()[i] - std::abs(hold_[i]);
}

void AnalyticPlant::advance_dopri5(double t, const Vector& tau,
                                   const ExternalInput& external) noexcept {
  const Eigen::Index n = model_->dof();
  const Vector& fc = model_->coulomb_friction();
  const double t_end = t + sample_time_;
  const double shortest = kShortestStep * sample_time_;
  y0_ << x_.q, x_.qdot;
  if (!modes_ready_) {
    for (Eigen::Index i = 0; i < n; ++i) mode_[i] = sign_of(x_.qdot[i]);
    modes_ready_ = true;
  }
  // the held torque is new: a stuck joint may break away; the derivative it ends with is the
  // step's first stage (the same evaluation, not repeated)
  if (!resolve_modes(t, y0_, tau, external)) rhs(t, y0_, tau, external, dy_);
  k_.col(0) = dy_;
  if (!(h_ > 0.0)) h_ = dt_;
  double tc = t;
  for (long step = 0; tc < t_end; ++step) {
    const bool last_allowed = step >= kMaxStepsPerSample;
    const double remaining = t_end - tc;
    double h = std::min(h_, remaining);
    if (remaining - h < shortest || last_allowed) h = remaining;  // no sliver at the end
    const bool truncated = h < h_;
    const double err = dopri_step(tc, h, tau, external);
    if (!(err <= 1.0) && h > shortest && !last_allowed) {
      ++counts_.rejected;
      h_ = h * std::max(0.2, 0.9 * std::pow(err, -0.2));
      continue;
    }
    if (!(err <= 1.0)) ++counts_.forced;
    // the earliest mode change in (tc, tc + h], found on the dense output (not once the step
    // budget is spent: then the sample ends as it is)
    double first = 2.0;
    Eigen::Index event = -1;
    for (Eigen::Index i = 0; i < n; ++i)  // g_i at the step's end, before any root search
      g1_[i] = mode_[i] != 0.0 ? mode_[i] * y1_[n + i] : fc[i] - std::abs(hold_[i]);
    for (Eigen::Index i = 0; i < n && !last_allowed; ++i) {
      if (!(fc[i] > 0.0)) continue;
      const bool sliding = mode_[i] != 0.0;
      const auto keeps = [sliding](double g) { return sliding ? g > 0.0 : g >= 0.0; };
      if (keeps(g1_[i])) continue;
      // Illinois' method on g_i(θ), g_i(0) >= 0; the bracket's far side is kept
      double lo = 0.0, hi = 1.0, ghi = g1_[i], glo = event_function(i, tc, y0_, tau, external);
      int side = 0;
      for (int it = 0; it < 100 && (hi - lo) * h > 1e-15; ++it) {
        double theta = glo != ghi ? (lo * -ghi + hi * glo) / (glo - ghi) : 0.5 * (lo + hi);
        if (!(theta > lo && theta < hi)) theta = 0.5 * (lo + hi);
        dense(theta, yt_);
        const double g = event_function(i, tc + theta * h, yt_, tau, external);
        if (keeps(g)) {
          lo = theta, glo = g;
          if (side == -1) ghi *= 0.5;
          side = -1;
        } else {
          hi = theta, ghi = g;
          if (side == 1) glo *= 0.5;
          side = 1;
        }
      }
      if (hi < first) first = hi, event = i;
    }
    if (event >= 0) {
      if (first < 1.0) {  // the step again, to the event (shorter than one that passed the test)
        h *= first;
        (void)dopri_step(tc, h, tau, external);
      }
      ++counts_.events;
      ++counts_.steps;
      tc = h == remaining ? t_end : tc + h;
      y0_ = y1_;
      if (mode_[event] != 0.0) {  // stopped: stuck unless the holding torque exceeds F_c
        y0_[n + event] = 0.0;
        mode_[event] = 0.0;
      } else {  // breakaway, in the direction the holding torque pushes
        rhs(tc, y0_, tau, external, dy_);
        mode_[event] = sign_of(hold_[event]);
      }
      if (!resolve_modes(tc, y0_, tau, external)) rhs(tc, y0_, tau, external, dy_);
      k_.col(0) = dy_;
      continue;
    }
    ++counts_.steps;
    tc = h == remaining ? t_end : tc + h;
    y0_ = y1_;
    k_.col(0) = k_.col(6);
    const double factor = std::min(5.0, std::max(0.2, 0.9 * std::pow(std::max(err, 1e-10), -0.2)));
    const double proposed = std::min(h * factor, dt_);  // at most h / substeps
    if (!truncated || proposed < h_) h_ = proposed;
  }
  x_.q = y0_.head(n);
  x_.qdot = y0_.tail(n);
}

}  // namespace robosmc
