#include "robosmc/estimation/levant_differentiator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace robosmc {
namespace {

// Levant 2005: recursive gains λ_0 … λ_7
constexpr std::array<double, kMaxLevantOrder + 1> kRecursive = {1.1, 1.5, 2.0,  3.0,
                                                                5.0, 7.0, 10.0, 12.0};

bool valid_order(int n) {
  return n >= 1 && n <= kMaxLevantOrder;
}

}  // namespace

std::vector<double> levant_recursive_coefficients(int order) {
  if (!valid_order(order)) return {};
  return {kRecursive.begin(), kRecursive.begin() + order + 1};
}

std::vector<double> levant_nonrecursive_from_recursive(std::span<const double> recursive) {
  std::vector<double> out(recursive.begin(), recursive.end());
  const std::size_t n = out.empty() ? 0 : out.size() - 1;
  // λ̃_j = λ_j λ̃_{j+1}^{j/(j+1)}, from the top down; λ̃_n = λ_n and λ̃_0 = λ_0 unchanged
  for (std::size_t j = n; j-- > 1;)
    out[j] = recursive[j] * std::pow(out[j + 1], double(j) / double(j + 1));
  return out;
}

std::vector<double> levant_nonrecursive_coefficients(int order) {
  switch (order) {
    case 1:
      return {1.1, 1.5};
    case 2:
      return {1.1, 2.12, 2.0};
    case 3:
      return {1.1, 3.06, 4.16, 3.0};
    case 4:
      return {1.1, 4.57, 9.30, 10.03, 5.0};
    case 5:
      return {1.1, 6.75, 20.26, 32.24, 23.72, 7.0};
    default:
      break;
  }
  if (!valid_order(order)) return {};
  // n = 6, 7: not in NOTES.md's table; the same rule, rounded like the table
  auto out = levant_nonrecursive_from_recursive(levant_recursive_coefficients(order));
  for (double& v : out) v = std::round(v * 100.0) / 100.0;
  return out;
}

MaybeError LevantParams::validate() const {
  if (!valid_order(order))
    return Error{"order = " + std::to_string(order) + " must be in [1, " +
                 std::to_string(kMaxLevantOrder) + "]"};
  if (auto e = first_error(require_positive("lipschitz", lipschitz),
                           require_positive("sample_time", sample_time)))
    return e;
  if (!lambda.empty()) {
    if (lambda.size() != std::size_t(order) + 1)
      return Error{"lambda has " + std::to_string(lambda.size()) +
                   " values, expected order + 1 = " + std::to_string(order + 1) +
                   " (λ_0 … λ_n), or none for the standard table"};
    for (std::size_t i = 0; i < lambda.size(); ++i)
      if (!(lambda[i] > 0.0) || !std::isfinite(lambda[i]))
        return Error{"lambda[" + std::to_string(i) + "] = " + format_number(lambda[i]) +
                     " must be > 0 and finite"};
  }
  if (discretization != DifferentiatorDiscretization::implicit_euler &&
      discretization != DifferentiatorDiscretization::explicit_euler)
    return Error{"discretization = " + std::to_string(int(discretization)) +
                 " must be implicit_euler or explicit_euler"};
  return std::nullopt;
}

MaybeError LevantDifferentiator::configure(const LevantParams& params) {
  configured_ = false;
  status_ = Status::not_configured;
  if (auto e = params.validate()) return e;
  params_ = params;
  const auto n = std::size_t(params.order);
  params_.lambda =
      params.lambda.empty() ? levant_nonrecursive_coefficients(params.order) : params.lambda;
  const double tau = params.sample_time;
  // the coefficients in double, rounded to Real once
  std::vector<double> tau_pow(n + 2, 1.0), predict(n + 1, 0.0), bdf((n + 1) * (n + 1), 0.0);
  for (std::size_t m = 1; m < tau_pow.size(); ++m) tau_pow[m] = tau_pow[m - 1] * tau;
  const bool implicit = params.discretization == DifferentiatorDiscretization::implicit_euler;
  const bool proper = params.proper_discretization;
  // the prediction (Φx)_i = Σ_m predict_[m] x_{i+m}: implicit (I − τA)^{-1}; explicit the Taylor
  // map (proper) or I + τA (literal)
  predict[0] = 1.0;
  for (std::size_t m = 1; m <= n; ++m)
    predict[m] = implicit ? tau_pow[m]
                 : proper ? predict[m - 1] * tau / double(m)
                          : (m == 1 ? tau : 0.0);
  // outputs: t_{ij} = coefficient of ∇^j in (−ln(1 − ∇))^i, truncated at ∇^n (identity if the
  // outputs are the state)
  bdf[0] = 1.0;
  for (std::size_t i = 1; i <= n; ++i) {
    if (!(implicit && proper)) {
      bdf[i * (n + 1) + i] = 1.0;
      continue;
    }
    for (std::size_t j = 0; j < n; ++j)  // row i = row i−1 times Σ_m ∇^m / m
      for (std::size_t m = 1; j + m <= n; ++m)
        bdf[i * (n + 1) + j + m] += bdf[(i - 1) * (n + 1) + j] / double(m);
  }
  const auto to_real = [](const std::vector<double>& v, std::vector<Real>& out) {
    out.resize(v.size());
    std::transform(v.begin(), v.end(), out.begin(), real);
  };
  to_real(params_.lambda, lambda_);
  to_real(tau_pow, tau_pow_);
  to_real(predict, predict_);
  to_real(bdf, bdf_);
  lipschitz_ = real(params.lipschitz);
  tau_ = real(tau);
  x_.assign(n + 1, Real(0));
  z_.assign(n + 1, Real(0));
  work_.assign(n + 1, Real(0));
  out_.assign(n + 1, Real(0));
  configured_ = true;
  reset(0);
  return std::nullopt;
}

void LevantDifferentiator::output(std::span<const Real> x, std::span<Real> z) const noexcept {
  // z_i = Σ_{j>=i} t_{ij} τ^{j−i} x_j
  const std::size_t n = x.size() - 1;
  for (std::size_t i = 0; i <= n; ++i) {
    Real s = 0;
    for (std::size_t j = i; j <= n; ++j) s += bdf_[i * (n + 1) + j] * tau_pow_[j - i] * x[j];
    z[i] = s;
  }
}

void LevantDifferentiator::reset(Real f0, std::span<const Real> z_initial) noexcept {
  if (!configured_) return;
  if (!std::isfinite(f0)) f0 = 0;
  std::fill(z_.begin(), z_.end(), Real(0));
  z_[0] = f0;
  for (std::size_t i = 1; i < z_.size() && i <= z_initial.size(); ++i)
    z_[i] = std::isfinite(z_initial[i - 1]) ? z_initial[i - 1] : Real(0);
  // the state whose outputs are z: x_i = z_i − Σ_{j>i} t_{ij} τ^{j−i} x_j, from the top down
  const std::size_t n = z_.size() - 1;
  for (std::size_t i = n + 1; i-- > 0;) {
    Real s = z_[i];
    for (std::size_t j = i + 1; j <= n; ++j) s -= bdf_[i * (n + 1) + j] * tau_pow_[j - i] * x_[j];
    x_[i] = s;
  }
  last_f_ = f0;
  sigma_ = 0;
  sliding_ = false;
  status_ = Status::ok;
  steps_ = non_finite_inputs_ = non_finite_outputs_ = invalid_lipschitz_ = 0;
  max_iterations_ = 0;
}

Real LevantDifferentiator::z(int i) const noexcept {
  if (!configured_ || i < 0 || i > params_.order) return 0;
  return z_[std::size_t(i)];
}

Real LevantDifferentiator::solve(Real big_p) noexcept {
  const auto n = std::size_t(params_.order);
  const Real excess = big_p - lambda_[0];  // > 0
  if (n == 1) {
    // v² + λ_1 v + λ_0 = P, the root without cancellation
    return 2 * excess / (lambda_[1] + std::sqrt(lambda_[1] * lambda_[1] + 4 * excess));
  }
  // g(v) = v^{n+1} + Σ_{m>=1} λ_m v^m − (P − λ_0) is increasing and convex on v >= 0, so Newton
  // from an upper bound decreases monotonically to the root; both starts bound it from above
  Real v = std::min(excess / lambda_[1], std::pow(excess, 1 / Real(n + 1)));
  int it = 0;
  for (; it < 64; ++it) {
    Real g = 1, dg = Real(n + 1);
    for (std::size_t m = n; m >= 1; --m) {
      g = g * v + lambda_[m];
      dg = dg * v + Real(m) * lambda_[m];
    }
    g = g * v - excess;  // Horner: ((v + λ_n) v + …) v − excess
    if (!(g > 0) || !(dg > 0)) break;
    const Real next = v - g / dg;
    if (!(next < v)) break;  // round-off floor reached
    const bool done = v - next <= 4 * std::numeric_limits<Real>::epsilon() * v;
    v = std::max(next, Real(0));
    if (done) break;
  }
  max_iterations_ = std::max(max_iterations_, it + 1);
  return v;
}

Status LevantDifferentiator::update(Real f, Real lipschitz) noexcept {
  if (!configured_) return status_ = Status::not_configured;
  if (!std::isfinite(f)) {
    ++non_finite_inputs_;
    return status_ = Status::input_not_finite;
  }
  Status status = Status::ok;
  Real L = lipschitz_;
  if (!std::isnan(lipschitz)) {
    if (lipschitz > 0 && std::isfinite(lipschitz)) {
      L = lipschitz;
    } else {
      ++invalid_lipschitz_;
      status = Status::lipschitz_invalid;
    }
  }
  const auto n = std::size_t(params_.order);
  const Real tau = tau_;

  // prediction Φ x_k
  for (std::size_t i = 0; i <= n; ++i) {
    Real s = 0;
    for (std::size_t m = 0; i + m <= n; ++m) s += predict_[m] * x_[i + m];
    work_[i] = s;
  }

  bool sliding = false;
  Real sigma = 0;
  if (params_.discretization == DifferentiatorDiscretization::explicit_euler) {
    // x_{k+1} = Φ x_k + τ c(σ_k): τ c_i = −sign σ λ_{n−i} τ L r^{n−i}, r = (|σ|/L)^{1/(n+1)}
    const Real s = x_[0] - last_f_;
    const Real sign = s > 0 ? Real(1) : (s < 0 ? Real(-1) : Real(0));
    const Real r = std::pow(std::abs(s) / L, 1 / Real(n + 1));
    Real rp = 1;  // r^{n−i}, built from i = n down
    for (std::size_t i = n + 1; i-- > 0;) {
      work_[i] -= sign * lambda_[n - i] * tau * L * rp;  // Galicki 2015, eq. (25)
      rp *= r;
    }
    sigma = work_[0] - f;
  } else {
    // x_{k+1} = Φ x_k + d, d = τ(I − τA)^{-1} c(σ_{k+1}): d_i = L τ^{n+1−i} Σ_{j>=i} q_j with
    // q_j = −sign(p) λ_{n−j} v^{n−j}, v the root of the scalar equation (header)
    const Real scale = L * tau_pow_[n + 1];
    const Real p = work_[0] - f;
    const Real big_p = std::abs(p) / scale;
    if (big_p <= lambda_[0]) {
      // sliding: the sign term takes the value p / (λ_0 L τ^{n+1}) in [−1, 1], σ = 0
      sliding = true;
      for (std::size_t i = 1; i <= n; ++i) work_[i] -= p / tau_pow_[i];
      work_[0] = f;
    } else {
      const Real sign = p > 0 ? Real(1) : Real(-1);
      const Real v = solve(big_p);
      Real sum = 0, vp = 1;  // Σ_{j>=i} q_j and v^{n−i}, from i = n down
      for (std::size_t i = n + 1; i-- > 1;) {
        sum -= sign * lambda_[n - i] * vp;
        work_[i] += scale / tau_pow_[i] * sum;
        vp *= v;
      }
      sigma = sign * scale * vp * v;  // sign(p) L τ^{n+1} v^{n+1}
      work_[0] = f + sigma;
    }
  }

  // accept only a finite state and outputs
  output(work_, out_);
  for (std::size_t i = 0; i <= n; ++i) {
    if (!std::isfinite(work_[i]) || !std::isfinite(out_[i])) {
      ++non_finite_outputs_;
      return status_ = Status::output_not_finite;
    }
  }
  std::copy(work_.begin(), work_.end(), x_.begin());
  std::copy(out_.begin(), out_.end(), z_.begin());
  if (sliding) z_[0] = f;  // exact, whatever the round-off of the combination
  last_f_ = f;
  sigma_ = sigma;
  sliding_ = sliding;
  ++steps_;
  return status_ = status;
}

MaybeError JointDifferentiators::configure(const LevantParams& params, Eigen::Index dof) {
  joints_.clear();
  estimates_.clear();
  status_ = Status::not_configured;
  if (dof < 1) return Error{"dof = " + std::to_string(dof) + " must be >= 1"};
  if (auto e = params.validate()) return e;
  joints_.resize(std::size_t(dof));
  for (auto& d : joints_)
    if (auto e = d.configure(params)) return e;
  estimates_.assign(std::size_t(params.order) + 1, RealVector::Zero(dof));
  zero_ = RealVector::Zero(dof);
  status_ = Status::ok;
  return std::nullopt;
}

void JointDifferentiators::gather() noexcept {
  status_ = Status::ok;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const auto s = joints_[j].state();
    for (std::size_t i = 0; i < s.size(); ++i) estimates_[i][Eigen::Index(j)] = s[i];
    status_ = worst(status_, joints_[j].status());
  }
}

void JointDifferentiators::reset(const RealVector& q0,
                                 std::span<const RealVector> derivatives) noexcept {
  if (joints_.empty()) return;
  std::array<Real, kMaxLevantOrder> init{};
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const auto jj = Eigen::Index(j);
    for (std::size_t i = 0; i < derivatives.size() && i < init.size(); ++i)
      init[i] = derivatives[i].size() == dof() ? derivatives[i][jj] : Real(0);
    joints_[j].reset(
        q0.size() == dof() ? q0[jj] : Real(0),
        std::span<const Real>(init.data(), std::min(derivatives.size(), init.size())));
  }
  gather();
}

Status JointDifferentiators::update(const RealVector& q, Real lipschitz) noexcept {
  if (joints_.empty()) return status_ = Status::not_configured;
  if (q.size() != dof()) return status_ = Status::size_mismatch;
  // each joint's status is gathered into status_ below
  for (std::size_t j = 0; j < joints_.size(); ++j)
    (void)joints_[j].update(q[Eigen::Index(j)], lipschitz);
  gather();
  return status_;
}

const RealVector& JointDifferentiators::z(int i) const noexcept {
  if (i < 0 || std::size_t(i) >= estimates_.size()) return zero_;
  return estimates_[std::size_t(i)];
}

}  // namespace robosmc
