// The sliding perturbation observer of Wang 2020, eq. (16), with two discretizations.
#include "robosmc/estimation/sliding_perturbation_observer.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

namespace robosmc {
namespace {

using Matrix6 = Eigen::Matrix<Real, 6, 6>;
using Vector3r = Eigen::Matrix<Real, 3, 1>;

// e^A by scaling and squaring with a 14-term Taylor series; fixed size, no allocation
Matrix6 expm(const Matrix6& a) noexcept {
  const Real norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > Real(0.25)) {
    // capped before the conversion: an infinite norm (a huge input) would not fit an int
    const Real needed = std::ceil(std::log2(norm / Real(0.25)));
    squarings = needed >= Real(60) ? 60 : static_cast<int>(needed);
  }
  const Matrix6 x = a / std::ldexp(Real(1), squarings);
  Matrix6 term = Matrix6::Identity();
  Matrix6 sum = Matrix6::Identity();
  for (int k = 1; k <= 14; ++k) {
    term = (term * x) / static_cast<Real>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
  return sum;
}

// configure()'s arithmetic: quadruple precision where the compiler has it (113-bit significand),
// so Φ and γ are their exact values rounded once to Real
#if defined(__SIZEOF_FLOAT128__)
__extension__ typedef __float128 Precise;
#else
typedef long Real Precise;
#endif
struct Precise6 {
  Precise v[6][6] = {};
};

Precise6 product(const Precise6& x, const Precise6& y) {
  Precise6 p;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) p.v[i][j] += x.v[i][k] * y.v[k][j];
  return p;
}

// e^A as expm() but in Precise with 24 Taylor terms (remainder below 0.25^25/25! ≈ 6e-41)
Precise6 precise_expm(Precise6 a) {
  double norm = 0.0;
  for (const auto& row : a.v) {
    double sum = 0.0;
    for (Precise x : row) sum += std::abs(static_cast<double>(x));
    norm = std::max(norm, sum);
  }
  int squarings = 0;  // a non-finite norm leaves the result non-finite (configure() reports it)
  if (norm > 0.25 && std::isfinite(norm))
    squarings = std::min(60, static_cast<int>(std::ceil(std::log2(norm / 0.25))));
  for (auto& row : a.v)
    for (Precise& x : row) x /= static_cast<Precise>(std::ldexp(1.0, squarings));
  Precise6 term, sum;
  for (int i = 0; i < 6; ++i) term.v[i][i] = sum.v[i][i] = 1;
  for (int k = 1; k <= 24; ++k) {
    term = product(term, a);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        term.v[i][j] /= k;
        sum.v[i][j] += term.v[i][j];
      }
  }
  for (int i = 0; i < squarings; ++i) sum = product(sum, sum);
  return sum;
}

// e^a z for the layer's augmented matrix a = M r (see layer_step) and z = (z0, z1, z2, 1, 0, 0),
// the first three entries. a is block upper-triangular, [[A, B], [0, N]], with A's zeros of (16)
// and N the shift of (1, σ, σ²). The same scaling, Taylor terms and squarings as expm() and
// e z, every sum in the order of Eigen's fixed-size products (over k = 0..5 in turn), with the
// products by a structural zero left out and those by a structural one kept: bit for bit the
// same numbers, since adding a ±0 to a sum changes at most the sign of a zero. A non-finite
// result is recomputed by expm(), where the zeros times inf make NaN.
Vector3r layer_exponential(const Matrix6& a, const Vector3r& z) noexcept {
  const Real norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > Real(0.25)) {
    // capped before the conversion: an infinite norm (a huge input) would not fit an int
    const Real needed = std::ceil(std::log2(norm / Real(0.25)));
    squarings = needed >= Real(60) ? 60 : static_cast<int>(needed);
  }
  // a / 2^s as a product by 2^-s: the same number
  const Real scale = std::ldexp(Real(1), -squarings);
  const Real a00 = a(0, 0) * scale, a01 = a(0, 1) * scale, a10 = a(1, 0) * scale,
               a12 = a(1, 2) * scale, a20 = a(2, 0) * scale;
  const Real b10 = a(1, 3) * scale, b01 = a(0, 4) * scale, b11 = a(1, 4) * scale,
               b21 = a(2, 4) * scale, b02 = a(0, 5) * scale, b12 = a(1, 5) * scale,
               b22 = a(2, 5) * scale;
  const Real n10 = a(4, 3) * scale, n21 = a(5, 4) * scale;
  // the Taylor term t and the sum s in blocks: P upper-left, Q upper-right; the lower-right
  // block of the sum is I + N + N²/2 (N³ = 0), r10, r20, r21 below its unit diagonal
  const Real r10 = n10, r21 = n21, r20 = n21 * n10 * Real(0.5);
  // k = 1: t = x
  Real tp[3][3] = {{a00, a01, 0.0}, {a10, 0.0, a12}, {a20, 0.0, 0.0}};
  Real tq[3][3] = {{0.0, b01, b02}, {b10, b11, b12}, {0.0, b21, b22}};
  Real sp[3][3], sq[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      sp[i][j] = (i == j ? Real(1) : Real(0)) + tp[i][j];
      sq[i][j] = tq[i][j];
    }
  for (int k = 2; k <= 14; ++k) {
    Real cp[3][3], cq[3][3];
    for (int i = 0; i < 3; ++i) {
      cp[i][0] = tp[i][0] * a00 + tp[i][1] * a10 + tp[i][2] * a20;
      cp[i][1] = tp[i][0] * a01;
      cp[i][2] = tp[i][1] * a12;
      cq[i][0] = tp[i][1] * b10 + tq[i][1] * n10;
      cq[i][1] = tp[i][0] * b01 + tp[i][1] * b11 + tp[i][2] * b21 + tq[i][2] * n21;
      cq[i][2] = tp[i][0] * b02 + tp[i][1] * b12 + tp[i][2] * b22;
    }
    // / k, as a product where k is a power of two (the same number)
    if ((k & (k - 1)) == 0) {
      const Real inv = 1 / static_cast<Real>(k);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          tp[i][j] = cp[i][j] * inv;
          tq[i][j] = cq[i][j] * inv;
        }
    } else {
      const Real kd = static_cast<Real>(k);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          tp[i][j] = cp[i][j] / kd;
          tq[i][j] = cq[i][j] / kd;
        }
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        sp[i][j] += tp[i][j];
        sq[i][j] += tq[i][j];
      }
  }
  Real s10 = r10, s20 = r20, s21 = r21;
  for (int it = 0; it < squarings; ++it) {
    Real np[3][3], nq[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        np[i][j] = sp[i][0] * sp[0][j] + sp[i][1] * sp[1][j] + sp[i][2] * sp[2][j];
        nq[i][j] = sp[i][0] * sq[0][j] + sp[i][1] * sq[1][j] + sp[i][2] * sq[2][j];
      }
    // Q R with R's unit diagonal (a product by 1 is the number itself)
    for (int i = 0; i < 3; ++i) {
      nq[i][0] = nq[i][0] + sq[i][0] + sq[i][1] * s10 + sq[i][2] * s20;
      nq[i][1] = nq[i][1] + sq[i][1] + sq[i][2] * s21;
      nq[i][2] = nq[i][2] + sq[i][2];
    }
    // R² below the diagonal
    const Real n20 = s20 + s21 * s10 + s20;
    s10 = s10 + s10;
    s21 = s21 + s21;
    s20 = n20;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        sp[i][j] = np[i][j];
        sq[i][j] = nq[i][j];
      }
  }
  Vector3r next;
  bool finite = std::isfinite(s10) && std::isfinite(s20) && std::isfinite(s21);
  for (int i = 0; i < 3; ++i) {
    next[i] = sp[i][0] * z[0] + sp[i][1] * z[1] + sp[i][2] * z[2] + sq[i][0];
    for (int j = 0; j < 3; ++j)
      finite = finite && std::isfinite(sp[i][j]) && std::isfinite(sq[i][j]);
  }
  if (finite) return next;
  Eigen::Matrix<Real, 6, 1> full;
  full << z[0], z[1], z[2], 1, 0, 0;
  return (expm(a) * full).head<3>();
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
  eta_ = real(params.eta);
  g1_ = real(params.g1);
  g2_ = real(params.g2);
  epsilon0_ = real(params.epsilon0);
  h_ = real(params.sample_time);
  step_ = h_ / static_cast<Real>(params.substeps);  // as update() forms it: r == step_ there
  if (params.method == SpoMethod::exact)
    if (auto err = configure_layer_step()) return err;
  configured_ = true;
  reset(0);
  return std::nullopt;
}

MaybeError SlidingPerturbationObserver::configure_layer_step() {
  const SpoParams& params = params_;
  // the whole-(sub)step layer map (see layer_step): Φ and γ_q, γ_v from the exponential of the
  // augmented system driven by σ² alone, γ_u from the one driven by the constant alone; the
  // system is layer_step's entry for entry (the same double a, b/a, c)
  const double a = params.g1 / params.epsilon0, b = params.g2 / params.epsilon0;
  const double c = params.eta * params.eta * b / (a * a);
  const Precise r = step_;
  Precise6 driven_q, driven_u;
  for (Precise6* m : {&driven_q, &driven_u}) {
    m->v[0][0] = -a * r;
    m->v[0][1] = a * r;
    m->v[1][0] = -(b / a) * r;
    m->v[1][2] = a * r;
    m->v[2][0] = -c * r;
    m->v[4][3] = r;
    m->v[5][4] = 2 * r;
  }
  // columns 3, 4, 5 multiply 1, σ, σ²: e^{N σ} (1, 0, 0) = (1, σ, σ²), so with the input b σ² in
  // column 5 the upper-right block is [∫e^{A(r−s)} b s² ds, 2∫e^{A(r−s)} b s ds, ∫e^{A(r−s)} b ds]
  driven_q.v[0][5] = a * r;
  driven_q.v[1][5] = (b / a) * r;
  driven_q.v[2][5] = c * r;
  driven_u.v[1][3] = static_cast<Precise>(params.eta) / a * r;
  const Precise6 eq = precise_expm(driven_q), eu = precise_expm(driven_u);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) phi_[i][j] = static_cast<Real>(eq.v[i][j]);
    gamma_q_[i] = static_cast<Real>(eq.v[i][3]);
    gamma_v_[i] = static_cast<Real>(eq.v[i][4] / 2);
    gamma_u_[i] = static_cast<Real>(eu.v[i][3]);
  }
  bool finite = true;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(phi_[i][j]);
    finite = finite && std::isfinite(gamma_u_[i]) && std::isfinite(gamma_v_[i]) &&
             std::isfinite(gamma_q_[i]);
  }
  if (!finite)
    return Error{"the layer step's exponential is not finite for g1/epsilon0 = " +
                 format_number(a) + " and h/substeps = " + format_number(step_)};
  return std::nullopt;
}

void SlidingPerturbationObserver::reset(Real x1, Real x2, Real psi) noexcept {
  x1h_ = x1;
  x2h_ = x2;
  psi_ = psi;
  x3h_ = eta_ * x2 - psi / eta_;
  x1_last_ = x1;
  v_last_ = x2;
  outside_ = 0;
  non_finite_ = 0;
  status_ = configured_ ? Status::ok : Status::not_configured;
}

Real SlidingPerturbationObserver::sat(Real e) const noexcept {
  if (std::abs(e) >= epsilon0_) return e > 0 ? Real(1) : Real(-1);
  return e / epsilon0_;
}

void SlidingPerturbationObserver::euler_step(Real dt, Real x1, Real ubar) noexcept {
  // Wang 2020, eq. (16), one forward-Euler step in the paper's coordinates
  const Real eta = eta_;
  const Real s = sat(x1h_ - x1);
  const Real psi = eta * (eta * x2h_ - x3h_);
  const Real d1 = x2h_ - g1_ * s;
  const Real d2 = eta * ubar - g2_ * s + psi;
  const Real d3 = eta * eta * (ubar + eta * x2h_ - x3h_);
  x1h_ += dt * d1;
  x2h_ += dt * d2;
  x3h_ += dt * d3;
  psi_ = eta * (eta * x2h_ - x3h_);
}

void SlidingPerturbationObserver::layer_step(Real tau0, Real r, const Feed& f,
                                             Real ubar) noexcept {
  // inside the layer (16) is linear: ẋ = A x + B_u ū + B_x x1(σ), solved by the exponential of
  // the system augmented with 1, σ and σ² (x1 is a polynomial of degree 2 over the sample);
  // state scaled to (w1, x̂2/a, Ψ̂/a²), w1 = x̂1 − x1(τ0), so every entry of A is of order η²
  const Real eta = eta_;
  const Real a = g1_ / epsilon0_, b = g2_ / epsilon0_;
  const Real c = eta * eta * b / (a * a);
  // x1(τ0 + σ) = x1s + v σ + q σ²
  const Real x1s = f.x1a + tau0 * (f.slope + tau0 * f.curvature);
  const Real v = f.slope + 2 * f.curvature * tau0, q = f.curvature;
  const Real z[3] = {x1h_ - x1s, x2h_ / a, psi_ / (a * a)};
  if (r == step_) {  // a whole (sub)step: update() passes exactly h/m
    Real next[3];
    for (int i = 0; i < 3; ++i)
      next[i] = phi_[i][0] * z[0] + phi_[i][1] * z[1] + phi_[i][2] * z[2] + gamma_u_[i] * ubar +
                gamma_v_[i] * v + gamma_q_[i] * q;
    x1h_ = next[0] + x1s;
    x2h_ = next[1] * a;
    psi_ = next[2] * a * a;
    return;
  }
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
  m(4, 3) = 1;
  m(5, 4) = 2;
  const Vector3r next = layer_exponential(m * r, Vector3r(z[0], z[1], z[2]));
  x1h_ = next[0] + x1s;
  x2h_ = next[1] * a;
  psi_ = next[2] * a * a;
}

void SlidingPerturbationObserver::exact_step(Real tau0, Real r, const Feed& f,
                                             Real ubar) noexcept {
  const Real eta = eta_, g1 = g1_, g2 = g2_, eps = epsilon0_;
  const Real e0 = x1h_ - (f.x1a + tau0 * (f.slope + tau0 * f.curvature));
  if (std::abs(e0) < eps) {
    layer_step(tau0, r, f, ubar);
    return;
  }
  // outside the layer sat = s is constant and (x̂1, x̂2, Ψ̂) are polynomials in time:
  // x̃1(σ) = e0 + c1 σ + c2 σ² + c3 σ³ until it enters the layer
  const Real s = e0 > 0 ? Real(1) : Real(-1);
  const Real acc = eta * ubar + psi_ - g2 * s;
  const Real v = f.slope + 2 * f.curvature * tau0;
  const Real c1 = x2h_ - g1 * s - v, c2 = acc / 2 - f.curvature;
  const Real c3 = -eta * eta * g2 * s / 6;
  auto inside = [&](Real t) { return s * (e0 + t * (c1 + t * (c2 + t * c3))) <= eps; };
  Real enter = r;
  bool enters = false;
  constexpr int kScan = 32;
  for (int i = 1; i <= kScan && !enters; ++i) {
    const Real t = r * static_cast<Real>(i) / kScan;
    if (inside(t)) {
      Real lo = r * static_cast<Real>(i - 1) / kScan, hi = t;
      for (int it = 0; it < 60; ++it) {
        const Real mid = Real(0.5) * (lo + hi);
        (inside(mid) ? hi : lo) = mid;
      }
      enter = hi;
      enters = true;
    }
  }
  const Real t = enter;
  x1h_ += (x2h_ - g1 * s) * t + acc * t * t / 2 - eta * eta * g2 * s * t * t * t / 6;
  x2h_ += acc * t - eta * eta * g2 * s * t * t / 2;
  psi_ += -eta * eta * g2 * s * t;
  if (enters && r - t > 0) layer_step(tau0 + t, r - t, f, ubar);
}

Status SlidingPerturbationObserver::update(Real x1, Real ubar, Real x1dot) noexcept {
  if (!configured_) return status_ = Status::not_configured;
  const bool quadratic = params_.feed == SpoFeed::quadratic;
  if (!std::isfinite(x1) || !std::isfinite(ubar) || (quadratic && !std::isfinite(x1dot))) {
    ++non_finite_;
    return status_ = Status::input_not_finite;
  }
  const Real saved[4] = {x1h_, x2h_, x3h_, psi_};
  const Real h = h_;
  const int m = params_.substeps;
  const Real dt = h / static_cast<Real>(m);
  // what the observer is fed between the samples
  Feed f{x1_last_, 0, 0};
  if (params_.feed == SpoFeed::linear) f.slope = (x1 - x1_last_) / h;
  if (quadratic) {
    f.slope = v_last_;
    f.curvature = (x1 - x1_last_ - v_last_ * h) / (h * h);
  }
  for (int i = 0; i < m; ++i) {
    const Real tau0 = dt * static_cast<Real>(i);
    if (params_.method == SpoMethod::explicit_euler)
      euler_step(dt, f.x1a + tau0 * (f.slope + tau0 * f.curvature), ubar);
    else
      exact_step(tau0, dt, f, ubar);
  }
  v_last_ = x1dot;
  if (params_.method == SpoMethod::exact) x3h_ = eta_ * x2h_ - psi_ / eta_;
  if (!std::isfinite(x1h_) || !std::isfinite(x2h_) || !std::isfinite(x3h_) ||
      !std::isfinite(psi_)) {
    x1h_ = saved[0];
    x2h_ = saved[1];
    x3h_ = saved[2];
    psi_ = saved[3];
    ++non_finite_;
    x1_last_ = x1;
    return status_ = Status::output_not_finite;
  }
  x1_last_ = x1;
  if (std::abs(x1h_ - x1) >= epsilon0_) {
    ++outside_;
    return status_ = Status::outside_layer;
  }
  return status_ = Status::ok;
}

}  // namespace robosmc
