#include "robosmc/fractional/soe_operator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace robosmc {
namespace {

constexpr std::size_t kExhaustive = 4096;  // weights checked one by one up to here
constexpr double kGridRatio = 1.002;       // then on a geometric grid
constexpr double kTau = 2.0;               // nodes with s < kTau / L are lumped

// ln|Γ(x)|: std::lgamma also writes the sign to the global signgam, a data race when controllers
// are configured in several threads at once; glibc's lgamma_r returns it here, with the same value
double log_gamma(double x) noexcept {
  int sign = 0;
  return ::lgamma_r(x, &sign);
}

// ln(Γ(j + a) / Γ(j + b)) for large j: (a − b) ln j + Σ_{n=2}^{7} d_n j^{1−n} with
// d_n = (−1)^n (B_n(a) − B_n(b)) / (n (n − 1)), B_n the Bernoulli polynomials (DLMF 5.11.13)
struct LogGammaRatio {
  long double a_minus_b = 0.0L;
  long double d[8] = {};
  LogGammaRatio(long double a, long double b) : a_minus_b(a - b) {
    static constexpr long double bern[] = {1.0L,       -0.5L, 1.0L / 6,  0.0L,
                                           -1.0L / 30, 0.0L,  1.0L / 42, 0.0L};
    auto bernoulli_poly = [](int n, long double x) {
      long double sum = 0.0L, binom = 1.0L;
      for (int i = 0; i <= n; ++i) {
        sum += binom * bern[i] * std::pow(x, static_cast<long double>(n - i));
        binom = binom * static_cast<long double>(n - i) / static_cast<long double>(i + 1);
      }
      return sum;
    };
    for (int n = 2; n <= 7; ++n)
      d[n] = (n % 2 == 0 ? 1.0L : -1.0L) * (bernoulli_poly(n, a) - bernoulli_poly(n, b)) /
             static_cast<long double>(n * (n - 1));
  }
  long double operator()(long double j) const {
    const long double x = 1.0L / j;
    long double series = 0.0L;
    for (int n = 7; n >= 2; --n) series = (series + d[n]) * x;  // Horner in 1/j
    return a_minus_b * std::log(j) + series;
  }
};

// the checkpoints j of the verification with their exact weights w_j^{(p)}
struct Checkpoints {
  std::vector<double> j;
  std::vector<long double> w;
};

Checkpoints checkpoints(double p, std::size_t k0, std::size_t L) {
  Checkpoints c;
  long double w = 1.0L;
  const long double pl = p;
  const std::size_t last_exact = std::min(L, kExhaustive);
  for (std::size_t j = 1; j <= last_exact; ++j) {
    w *= 1.0L - (pl + 1.0L) / static_cast<long double>(j);
    if (j >= k0) {
      c.j.push_back(static_cast<double>(j));
      c.w.push_back(w);
    }
  }
  if (L > kExhaustive) {
    // w_j = Γ(j − p) / (Γ(−p) Γ(j + 1))
    const long double inv_gamma = 1.0L / std::tgamma(-pl);
    const LogGammaRatio log_ratio(-pl, 1.0L);
    double j = static_cast<double>(kExhaustive);
    while (true) {
      j = std::min(std::ceil(j * kGridRatio), static_cast<double>(L));
      if (j < static_cast<double>(k0)) continue;
      c.j.push_back(j);
      c.w.push_back(std::exp(log_ratio(j)) * inv_gamma);
      if (j >= static_cast<double>(L)) break;
    }
  }
  return c;
}

// the Gauss rule with n nodes of the discrete measure Σ c_m δ(s − s_m) (Lanczos, reorthogonalised)
void gauss_lump(const std::vector<double>& s, const std::vector<double>& c, std::size_t n,
                std::vector<double>& nodes, std::vector<double>& weights) {
  const auto M = static_cast<Eigen::Index>(s.size());
  n = std::min<std::size_t>(n, s.size());
  const auto N = static_cast<Eigen::Index>(n);
  double mass = 0.0;
  for (double v : c) mass += v;
  Eigen::MatrixXd Q(M, N + 1);
  for (Eigen::Index i = 0; i < M; ++i) Q(i, 0) = std::sqrt(c[i] / mass);
  Eigen::VectorXd alpha(N), beta(N);
  Eigen::Index done = N;
  for (Eigen::Index k = 0; k < N; ++k) {
    Eigen::VectorXd v = Q.col(k);
    for (Eigen::Index i = 0; i < M; ++i) v[i] *= s[i];
    alpha[k] = Q.col(k).dot(v);
    for (int pass = 0; pass < 2; ++pass)
      for (Eigen::Index i = 0; i <= k; ++i) v -= Q.col(i).dot(v) * Q.col(i);
    beta[k] = v.norm();
    if (k + 1 < N && !(beta[k] > 1e-300)) {  // the measure has fewer distinct points
      done = k + 1;
      break;
    }
    Q.col(k + 1) = v / beta[k];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
  eig.computeFromTridiagonal(alpha.head(done), beta.head(std::max<Eigen::Index>(done - 1, 0)),
                             Eigen::ComputeEigenvectors);
  nodes.clear();
  weights.clear();
  for (Eigen::Index k = 0; k < done; ++k) {
    const double v0 = eig.eigenvectors()(0, k);
    nodes.push_back(std::max(eig.eigenvalues()[k], 0.0));
    weights.push_back(mass * v0 * v0);
  }
}

// the exponential sum for trapezoidal step du and n_lump Gauss nodes below s = kTau / L
void build_sum(double p, double du, std::size_t n_lump, std::size_t k0, std::size_t L,
               double tolerance, std::vector<double>& s, std::vector<double>& c) {
  const double cp = -std::sin(std::numbers::pi * p) / std::numbers::pi;  // > 0 for p in (−1, 0)
  // node weight of the trapezoidal rule at u = ln s, in a form that does not underflow
  auto coef = [&](double u) {
    const double si = std::exp(u);
    const double ratio = si > 1e-12 ? -std::expm1(-si) / si : 1.0 - 0.5 * si;
    return cp * du * std::exp((1.0 + p) * u + p * si) * std::pow(ratio, p);
  };
  const double u_ref = std::log(kTau / static_cast<double>(L));
  const double w_k0 = std::exp(log_gamma(static_cast<double>(k0) - p) -
                               log_gamma(static_cast<double>(k0) + 1.0) - log_gamma(-p));
  s.clear();
  c.clear();
  // left group (s < kTau / L): explicit nodes while s L > tolerance · 1e-3, then the rest of the
  // geometric tail Σ_{m ≤ M} C du e^{(1+p) u_m} in closed form as one node at its mean
  std::vector<double> ls, lc;
  const double s_far = 1e-3 * tolerance / static_cast<double>(L);
  double u = u_ref - du;
  for (; std::exp(u) >= s_far; u -= du) {
    ls.push_back(std::exp(u));
    lc.push_back(coef(u));
  }
  const double q1 = std::exp(-(1.0 + p) * du);
  ls.push_back(std::exp(u) * (1.0 - q1) / (1.0 - q1 * std::exp(-du)));
  lc.push_back(cp * du * std::exp((1.0 + p) * u) / (1.0 - q1));
  std::vector<double> gs, gc;
  gauss_lump(ls, lc, n_lump, gs, gc);
  s = gs;
  c = gc;
  // right group: trapezoidal nodes from s = kTau / L until e^{−s K0} makes them negligible
  for (u = u_ref;; u += du) {
    const double si = std::exp(u);
    const double term = coef(u) * std::exp(-si * static_cast<double>(k0));
    if (si * static_cast<double>(k0) > 1.0 && term < 1e-3 * tolerance * w_k0) break;
    s.push_back(si);
    c.push_back(coef(u));
  }
}

// max over the checkpoints of |ŵ_j − w_j| / w_j; stops early once above `give_up`
double measure(const std::vector<double>& s, const std::vector<double>& c, const Checkpoints& cp,
               double give_up) {
  double worst = 0.0;
  // consecutive j (the exhaustive part): powers e^{−s j} by recursion in long double
  std::vector<long double> decay(s.size()), power(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    decay[i] = std::exp(-static_cast<long double>(s[i]));
    power[i] = std::pow(decay[i], static_cast<long double>(cp.j.empty() ? 0.0 : cp.j[0]));
  }
  for (std::size_t k = 0; k < cp.j.size(); ++k) {
    const bool consecutive = k > 0 && cp.j[k] == cp.j[k - 1] + 1.0 && cp.j[k] <= kExhaustive;
    long double approx = 0.0L;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (k > 0) {
        power[i] =
            consecutive ? power[i] * decay[i] : static_cast<long double>(std::exp(-s[i] * cp.j[k]));
      }
      approx += static_cast<long double>(c[i]) * power[i];
    }
    const double rel = static_cast<double>(std::fabs((approx - cp.w[k]) / cp.w[k]));
    if (!std::isfinite(rel)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, rel);
    if (worst > give_up) return worst;
  }
  return worst;
}

}  // namespace

MaybeError fit_exponential_sum(double order, double tolerance, std::size_t exact_terms,
                               std::size_t max_history, ExponentialSum& out) {
  if (!(order > -1.0 && order < 0.0))
    return Error{"order = " + format_number(order) +
                 " must be in (-1, 0) (SoeOperator reduces any order "
                 "to this range with exact differences or sums)"};
  if (!(tolerance >= 1e-13 && tolerance <= 0.1))
    return Error{"tolerance = " + format_number(tolerance) + " must be in [1e-13, 0.1]"};
  if (exact_terms < 1 || exact_terms > kExhaustive)
    return Error{"exact_terms = " + std::to_string(exact_terms) + " must be in [1, 4096]"};
  if (max_history > (std::size_t{1} << 40))
    return Error{"max_history = " + std::to_string(max_history) + " must be <= 2^40"};
  out = ExponentialSum{};
  out.order = order;
  out.exact_terms = exact_terms;
  out.max_history = max_history;
  if (max_history < exact_terms) return std::nullopt;  // nothing beyond the exact window

  const Checkpoints cp = checkpoints(order, exact_terms, max_history);
  // lumped nodes: the Gauss error for e^{−s j}, s < kTau/L, j ≤ L is about 2 (kTau/4)^{2n}/(2n)!
  std::size_t n_lump = 2;
  for (double bound = 1.0; n_lump < 12; ++n_lump) {
    const double two_n = 2.0 * static_cast<double>(n_lump);
    bound = 2.0 * std::pow(kTau / 4.0, two_n) / std::tgamma(two_n + 1.0);
    if (bound < 1e-2 * tolerance) break;
  }
  // trapezoidal step: relative error about e^{−π²/Δu}; start coarse, refine until measured
  double du = 1.25 * std::numbers::pi * std::numbers::pi / std::log(1.0 / tolerance);
  std::vector<double> s, c;
  for (int iter = 0; iter < 60; ++iter) {
    build_sum(order, du, n_lump, exact_terms, max_history, tolerance, s, c);
    const double err = measure(s, c, cp, tolerance);
    if (err <= tolerance) {
      // ascending exponents
      std::vector<std::size_t> idx(s.size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
      std::sort(idx.begin(), idx.end(), [&](std::size_t x, std::size_t y) { return s[x] < s[y]; });
      for (std::size_t i : idx) {
        out.exponents.push_back(s[i]);
        out.coefficients.push_back(c[i]);
      }
      out.step = du;
      out.max_relative_error = err;
      return std::nullopt;
    }
    du *= 0.94;
    if (iter % 6 == 5 && n_lump < 16) ++n_lump;
  }
  return Error{"tolerance = " + format_number(tolerance) + " could not be met for order " +
               format_number(order) + " over " + std::to_string(max_history) + " samples"};
}

MaybeError SoeParams::validate() const {
  if (!std::isfinite(order) || std::abs(order) > 10.0)
    return Error{"order = " + format_number(order) + " must be finite and in [-10, 10]"};
  if (auto e = require_positive("sample_time", sample_time)) return e;
  if (!(tolerance >= 1e-11 && tolerance <= 0.1))
    return Error{"tolerance = " + format_number(tolerance) + " must be in [1e-11, 0.1]"};
  if (max_history < 1 || max_history > (std::size_t{1} << 40))
    return Error{"max_history = " + std::to_string(max_history) + " must be in [1, 2^40]"};
  if (exact_terms < 1 || exact_terms > kExhaustive)
    return Error{"exact_terms = " + std::to_string(exact_terms) + " must be in [1, 4096]"};
  if (caputo && !(order > 0.0))
    return Error{"caputo with order = " + format_number(order) +
                 ": the Caputo form needs order > 0 (a fractional integral has none)"};
  return std::nullopt;
}

MaybeError SoeOperator::configure(const SoeParams& params) {
  if (auto e = params.validate()) return e;
  // the bank names the channel ("channel 0: ..."); one operator has none
  if (auto e = bank_.configure(std::span<const SoeParams>(&params, 1))) {
    const std::string prefix = "channel 0: ";
    const bool named = e->message.starts_with(prefix);
    return Error{"SoeOperator: " + e->message.substr(named ? prefix.size() : 0)};
  }
  return std::nullopt;
}

double SoeOperator::update(double sample) noexcept {
  double y = 0.0;
  bank_.update(std::span<const double>(&sample, 1), std::span<double>(&y, 1));
  return y;
}

}  // namespace robosmc
