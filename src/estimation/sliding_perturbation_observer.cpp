// The sliding perturbation observer of Wang 2020, eq. (16), with two discretizations.
#include "robosmc/estimation/sliding_perturbation_observer.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

namespace robosmc {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// e^A by scaling and squaring with a 14-term Taylor series; fixed size, no allocation
Matrix6 expm(const Matrix6& a) noexcept {
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.25) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.25)));
  if (squarings > 60) squarings = 60;
  const Matrix6 x = a / std::ldexp(1.0, squarings);
  Matrix6 term = Matrix6::Identity();
  Matrix6 sum = Matrix6::Identity();
  for (int k = 1; k <= 14; ++k) {
    term = (term * x) / static_cast<double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
  return sum;
}

}  // namespace

std::string_view to_string(SpoMethod m) noexcept {
  return m == SpoMethod::explicit_euler ? "explicit_euler" : "exact";
}
std::string_view to_string(SpoFeed f) noexcept {
  switch (f) {
    case SpoFeed::hold: return "hold";
    case SpoFeed::linear: return "linear";
    case SpoFeed::quadratic: return "quadratic";
  }
  return "unknown";
}

MaybeError SpoParams::validate() const {
  if (auto err = first_error(require_positive("eta", eta), require_positive("g1", g1),
                             require_positive("g2", g2), require_positive("epsilon0", epsilon0),
                             require_positive("sample_time", sample_time)))
    return err;
  if (substeps < 1 || substeps > 1000)
    return Error{"substeps = " + std::to_string(substeps) + " must be in [1, 1000]"};
  // the layer's error polynomial is Hurwitz iff g1/ε0 > η² (Routh)
  if (!(g1 / epsilon0 > eta * eta))
    return Error{"g1/epsilon0 = " + format_number(g1 / epsilon0) + " must be > eta^2 = " + format_number(eta * eta) +
                 " (stability of the SPO inside its boundary layer)"};
  return std::nullopt;
}

std::array<std::complex<double>, 3> spo_layer_poles(const SpoParams& p) {
  const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0, c = p.eta * p.eta * b;
  Eigen::Matrix3d companion;
  companion << -a, -b, -c, 1, 0, 0, 0, 1, 0;
  Eigen::EigenSolver<Eigen::Matrix3d> solver(companion, false);
  const auto ev = solver.eigenvalues();
  return {ev[0], ev[1], ev[2]};
}

double spo_euler_spectral_radius(const SpoParams& p) {
  const double dt = p.sample_time / p.substeps;
  double radius = 0.0;
  for (const auto& pole : spo_layer_poles(p)) radius = std::max(radius, std::abs(1.0 + dt * pole));
  return radius;
}

double spo_error_gain(const SpoParams& p, double omega) {
  // Wang 2020, eq. (17)
  const std::complex<double> s(0.0, omega);
  const double r = p.g2 / p.g1;
  return std::abs(-s * (s + r) / (s * s + r * s + r * p.eta * p.eta));
}

double spo_layer_error_gain(const SpoParams& p, double omega) {
  const std::complex<double> s(0.0, omega);
  const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0;
  const std::complex<double> q = s * s + a * s + b;
  return std::abs(-s * q / (s * q + p.eta * p.eta * b));
}

MaybeError SlidingPerturbationObserver::configure(const SpoParams& params) {
  configured_ = false;
  if (auto err = params.validate()) return err;
  params_ = params;
  configured_ = true;
  reset(0.0);
  return std::nullopt;
}

void SlidingPerturbationObserver::reset(double x1, double x2, double psi) noexcept {
  x1h_ = x1;
  x2h_ = x2;
  psi_ = psi;
  x3h_ = params_.eta * x2 - psi / params_.eta;
  x1_last_ = x1;
  v_last_ = x2;
  outside_ = 0;
  non_finite_ = 0;
  status_ = configured_ ? SpoStatus::ok : SpoStatus::not_configured;
}

double SlidingPerturbationObserver::sat(double e) const noexcept {
  if (std::abs(e) >= params_.epsilon0) return e > 0.0 ? 1.0 : -1.0;
  return e / params_.epsilon0;
}

void SlidingPerturbationObserver::euler_step(double dt, double x1, double ubar) noexcept {
  // Wang 2020, eq. (16), one forward-Euler step in the paper's coordinates
  const double eta = params_.eta;
  const double s = sat(x1h_ - x1);
  const double psi = eta * (eta * x2h_ - x3h_);
  const double d1 = x2h_ - params_.g1 * s;
  const double d2 = eta * ubar - params_.g2 * s + psi;
  const double d3 = eta * eta * (ubar + eta * x2h_ - x3h_);
  x1h_ += dt * d1;
  x2h_ += dt * d2;
  x3h_ += dt * d3;
  psi_ = eta * (eta * x2h_ - x3h_);
}

void SlidingPerturbationObserver::layer_step(double tau0, double r, const Feed& f,
                                             double ubar) noexcept {
  // inside the layer (16) is linear: ẋ = A x + B_u ū + B_x x1(σ), solved by the exponential of
  // the system augmented with 1, σ and σ² (x1 is a polynomial of degree 2 over the sample);
  // state scaled to (w1, x̂2/a, Ψ̂/a²), w1 = x̂1 − x1(τ0), so every entry of A is of order η²
  const double eta = params_.eta;
  const double a = params_.g1 / params_.epsilon0, b = params_.g2 / params_.epsilon0;
  const double c = eta * eta * b / (a * a);
  // x1(τ0 + σ) = x1s + v σ + q σ²
  const double x1s = f.x1a + tau0 * (f.slope + tau0 * f.curvature);
  const double v = f.slope + 2.0 * f.curvature * tau0, q = f.curvature;
  Matrix6 m = Matrix6::Zero();
  m(0, 0) = -a;
  m(0, 1) = a;
  m(0, 4) = a * v;
  m(0, 5) = a * q;
  m(1, 0) = -b / a;
  m(1, 2) = a;
  m(1, 3) = eta * ubar / a;
  m(1, 4) = b / a * v;
  m(1, 5) = b / a * q;
  m(2, 0) = -c;
  m(2, 4) = c * v;
  m(2, 5) = c * q;
  m(4, 3) = 1.0;
  m(5, 4) = 2.0;
  const Matrix6 e = expm(m * r);
  Eigen::Matrix<double, 6, 1> z;
  z << x1h_ - x1s, x2h_ / a, psi_ / (a * a), 1.0, 0.0, 0.0;
  const Eigen::Matrix<double, 6, 1> next = e * z;
  x1h_ = next[0] + x1s;
  x2h_ = next[1] * a;
  psi_ = next[2] * a * a;
}

void SlidingPerturbationObserver::exact_step(double tau0, double r, const Feed& f,
                                             double ubar) noexcept {
  const double eta = params_.eta, g1 = params_.g1, g2 = params_.g2, eps = params_.epsilon0;
  const double e0 = x1h_ - (f.x1a + tau0 * (f.slope + tau0 * f.curvature));
  if (std::abs(e0) < eps) {
    layer_step(tau0, r, f, ubar);
    return;
  }
  // outside the layer sat = s is constant and (x̂1, x̂2, Ψ̂) are polynomials in time:
  // x̃1(σ) = e0 + c1 σ + c2 σ² + c3 σ³ until it enters the layer
  const double s = e0 > 0.0 ? 1.0 : -1.0;
  const double acc = eta * ubar + psi_ - g2 * s;
  const double v = f.slope + 2.0 * f.curvature * tau0;
  const double c1 = x2h_ - g1 * s - v, c2 = acc / 2.0 - f.curvature;
  const double c3 = -eta * eta * g2 * s / 6.0;
  auto inside = [&](double t) { return s * (e0 + t * (c1 + t * (c2 + t * c3))) <= eps; };
  double enter = r;
  bool enters = false;
  constexpr int kScan = 32;
  for (int i = 1; i <= kScan && !enters; ++i) {
    const double t = r * i / kScan;
    if (inside(t)) {
      double lo = r * (i - 1) / kScan, hi = t;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? hi : lo) = mid;
      }
      enter = hi;
      enters = true;
    }
  }
  const double t = enter;
  x1h_ += (x2h_ - g1 * s) * t + acc * t * t / 2.0 - eta * eta * g2 * s * t * t * t / 6.0;
  x2h_ += acc * t - eta * eta * g2 * s * t * t / 2.0;
  psi_ += -eta * eta * g2 * s * t;
  if (enters && r - t > 0.0) layer_step(tau0 + t, r - t, f, ubar);
}

double SlidingPerturbationObserver::update(double x1, double ubar, double x1dot) noexcept {
  if (!configured_) {
    status_ = SpoStatus::not_configured;
    return 0.0;
  }
  const bool quadratic = params_.feed == SpoFeed::quadratic;
  if (!std::isfinite(x1) || !std::isfinite(ubar) || (quadratic && !std::isfinite(x1dot))) {
    ++non_finite_;
    status_ = SpoStatus::input_not_finite;
    return psi_;
  }
  const double saved[4] = {x1h_, x2h_, x3h_, psi_};
  const double h = params_.sample_time;
  const int m = params_.substeps;
  const double dt = h / m;
  // what the observer is fed between the samples
  Feed f{x1_last_, 0.0, 0.0};
  if (params_.feed == SpoFeed::linear) f.slope = (x1 - x1_last_) / h;
  if (quadratic) {
    f.slope = v_last_;
    f.curvature = (x1 - x1_last_ - v_last_ * h) / (h * h);
  }
  for (int i = 0; i < m; ++i) {
    const double tau0 = dt * i;
    if (params_.method == SpoMethod::explicit_euler)
      euler_step(dt, f.x1a + tau0 * (f.slope + tau0 * f.curvature), ubar);
    else
      exact_step(tau0, dt, f, ubar);
  }
  v_last_ = x1dot;
  if (params_.method == SpoMethod::exact) x3h_ = params_.eta * x2h_ - psi_ / params_.eta;
  if (!std::isfinite(x1h_) || !std::isfinite(x2h_) || !std::isfinite(x3h_) ||
      !std::isfinite(psi_)) {
    x1h_ = saved[0];
    x2h_ = saved[1];
    x3h_ = saved[2];
    psi_ = saved[3];
    ++non_finite_;
    status_ = SpoStatus::state_not_finite;
    x1_last_ = x1;
    return psi_;
  }
  x1_last_ = x1;
  if (std::abs(x1h_ - x1) >= params_.epsilon0) {
    ++outside_;
    status_ = SpoStatus::outside_layer;
  } else {
    status_ = SpoStatus::ok;
  }
  return psi_;
}

}  // namespace robosmc
