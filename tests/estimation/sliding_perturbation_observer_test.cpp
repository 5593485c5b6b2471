// The sliding perturbation observer (Wang 2020, eq. (16)): validation, the layer's stability
// boundary, dΨ̂/dt = −η² g2 sat(x̃1), the error transfer function (17) on sinusoids, explicit Euler
// unstable where its spectral radius says so, no allocation.
#include "robosmc/estimation/sliding_perturbation_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;

// The paper's stand-in gains (NOTES.md §1 check): g2/g1 = 4η² (critical damping of (17)),
// g1/ε0 = 10 η², ε0 = 1e-3 rad.
SpoParams stand_in(double eta, double h, SpoMethod method, SpoFeed feed) {
  SpoParams p;
  p.eta = eta;
  p.epsilon0 = 1e-3;
  p.g1 = 10.0 * eta * eta * p.epsilon0;
  p.g2 = 4.0 * eta * eta * p.g1;
  p.sample_time = h;
  p.method = method;
  p.feed = feed;
  return p;
}

// rms of Ψ̃ = Ψ̂ − Ψ over the last `periods` periods for Ψ = A sin ωt on ẍ = η ū + Ψ (ū = 0):
// x = −A/ω² sin ωt exactly, sampled every h.
double rms_error(const SpoParams& p, double amplitude, double omega, double settle = 2.0,
                 int periods = 10) {
  SlidingPerturbationObserver spo;
  EXPECT_FALSE(spo.configure(p));
  const double h = p.sample_time;
  spo.reset(0.0, -amplitude / omega, 0.0);
  const double period = 2.0 * std::numbers::pi / omega;
  const long start = std::lround(settle / h);
  const long count = std::lround(periods * period / h);
  double sum = 0.0;
  for (long k = 1; k <= start + count; ++k) {
    const double t = static_cast<double>(k) * h;
    const double x = -amplitude / (omega * omega) * std::sin(omega * t);
    const double v = -amplitude / omega * std::cos(omega * t);
    (void)spo.update(x, 0.0, v);  // the estimate's error is what is measured
    const double psi_hat = spo.psi_hat();
    if (k > start) {
      const double err = psi_hat - amplitude * std::sin(omega * t);
      sum += err * err;
    }
  }
  return std::sqrt(sum / static_cast<double>(count));
}

TEST(SpoParams, ValidatesValuesAndTheLayerRule) {
  SpoParams p;
  EXPECT_FALSE(p.validate());
  p.g1 = 0.1;  // g1/ε0 = 100 = η²: on the boundary, rejected
  auto err = p.validate();
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message,
            "g1/epsilon0 = 100 must be > eta^2 = 100 (stability of the SPO inside its boundary "
            "layer)");
  p = SpoParams{};
  p.epsilon0 = -1.0;
  ASSERT_TRUE(p.validate());
  EXPECT_NE(p.validate()->message.find("epsilon0"), std::string::npos);
  p = SpoParams{};
  p.substeps = 0;
  ASSERT_TRUE(p.validate());
  EXPECT_NE(p.validate()->message.find("substeps = 0"), std::string::npos);
}

TEST(SpoPoles, StabilityBoundaryIsG1OverEps0EqualsEtaSquared) {
  // p³ + a p² + b p + η² b is Hurwitz iff a > η²: just above, every pole is in the left half
  // plane; just below, a pair crosses; on the boundary the pair is ±i sqrt(b)
  for (double eta : {10.0, 14.0, 100.0}) {
    SpoParams p = stand_in(eta, 2e-3, SpoMethod::exact, SpoFeed::linear);
    const double boundary = eta * eta * p.epsilon0;
    double max_re_above = -1e300, max_re_below = -1e300, max_re_on = -1e300;
    p.g1 = 1.01 * boundary;
    for (auto z : spo_layer_poles(p)) max_re_above = std::max(max_re_above, z.real());
    p.g1 = 0.99 * boundary;
    for (auto z : spo_layer_poles(p)) max_re_below = std::max(max_re_below, z.real());
    p.g1 = boundary;
    for (auto z : spo_layer_poles(p)) max_re_on = std::max(max_re_on, z.real());
    EXPECT_LT(max_re_above, 0.0) << "eta " << eta;
    EXPECT_GT(max_re_below, 0.0) << "eta " << eta;
    EXPECT_TRUE(near(max_re_on, 0.0, {1e-6 * eta * eta, 0.0})) << "eta " << eta;
  }
}

TEST(SpoPoles, EulerSpectralRadiusAtTwoMilliseconds) {
  // the paper's experimental η at 2 ms with the stand-in gains: Euler is unstable for every one;
  // the stand-in SISO case (η = 10 at 1 ms) is stable
  for (double eta : {14.0, 20.0, 21.0, 31.0, 34.0, 35.5, 100.0})
    EXPECT_GT(spo_euler_spectral_radius(stand_in(eta, 2e-3, SpoMethod::explicit_euler,
                                                 SpoFeed::hold)),
              1.0)
        << "eta " << eta;
  EXPECT_LT(spo_euler_spectral_radius(stand_in(10.0, 1e-3, SpoMethod::explicit_euler,
                                               SpoFeed::hold)),
            1.0);
}

TEST(Spo, PsiHatRateIsMinusEtaSquaredG2Sat) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the rate is checked at a double tolerance");
  // outside the layer, sat = ±1 over the whole sample: ΔΨ̂ = −η² g2 s h exactly (exact method),
  // whatever ū; inside, Euler's ΔΨ̂ = −h η² g2 x̃1/ε0. The first update makes x1 = 0 the held
  // measurement; the second is checked.
  const double h = 1e-3;
  SlidingPerturbationObserver spo;
  SpoParams p = stand_in(10.0, h, SpoMethod::exact, SpoFeed::hold);
  ASSERT_FALSE(spo.configure(p));
  spo.reset(1.0, 0.0, 0.0);
  EXPECT_EQ(spo.update(0.0, 3.7), Status::outside_layer);
  ASSERT_GT(spo.x1_error(), p.epsilon0);
  const double psi1 = spo.psi_hat();
  (void)spo.update(0.0, 3.7);
  EXPECT_TRUE(near(spo.psi_hat() - psi1, -p.eta * p.eta * p.g2 * h, {1e-9, 1e-12}));

  p.method = SpoMethod::explicit_euler;
  ASSERT_FALSE(spo.configure(p));
  spo.reset(0.0, 0.2, 0.5);
  (void)spo.update(0.0, -1.3);
  const double x_tilde = spo.x1_error();
  ASSERT_LT(std::abs(x_tilde), p.epsilon0);
  ASSERT_GT(std::abs(x_tilde), 0.0);
  const double psi2 = spo.psi_hat();
  (void)spo.update(0.0, -1.3);
  EXPECT_TRUE(near(spo.psi_hat() - psi2, -h * p.eta * p.eta * p.g2 * x_tilde / p.epsilon0,
                   {1e-9, 1e-9}));
}

// |Ψ̃/Ψ| of explicit Euler inside the layer, in closed form: x_{k+1} = (I + hA) x_k + h B x1_k in
// the coordinates (x̂1, x̂2, Ψ̂), x1_k = −Ψ_k/ω² for Ψ_k = e^{iωkh}.
double euler_error_gain(const SpoParams& p, double omega) {
  const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0, h = p.sample_time;
  Eigen::Matrix3cd m = Eigen::Matrix3cd::Zero();
  const std::complex<double> z = std::exp(std::complex<double>(0.0, omega * h));
  Eigen::Matrix3d A;
  A << -a, 1, 0, -b, 0, 1, -p.eta * p.eta * b, 0, 0;
  m = z * Eigen::Matrix3cd::Identity() - (Eigen::Matrix3d::Identity() + h * A).cast<std::complex<double>>();
  Eigen::Vector3cd rhs(h * a, h * b, h * p.eta * p.eta * b);
  rhs *= -1.0 / (omega * omega);
  const Eigen::Vector3cd x = m.partialPivLu().solve(rhs);
  return std::abs(x[2] - 1.0);
}

TEST(Spo, NotesCheckedCaseMatchesEq17) {
  // NOTES.md §1: Ψ = 10/6.7 sin 10t, η = 10, g1 = 1, g2 = 400, ε0 = 1e-3: rms(Ψ̃) ≈ 0.105 by (17).
  // The exact discretization meets the layer's transfer function; explicit Euler at 1 ms meets its
  // own discrete transfer function, about 10 % below (17)
  SpoParams p;  // defaults are that case at 1 ms
  const double amplitude = 10.0 / 6.7;
  EXPECT_TRUE(near(spo_error_gain(p, 10.0) * amplitude / std::sqrt(2.0), 0.105, {0.0005, 0.0}));
  const double predicted = spo_layer_error_gain(p, 10.0) * amplitude / std::sqrt(2.0);
  for (SpoFeed f : {SpoFeed::linear, SpoFeed::quadratic}) {
    p.feed = f;
    EXPECT_TRUE(near(rms_error(p, amplitude, 10.0), predicted, {0.0, 0.005})) << to_string(f);
  }
  p.method = SpoMethod::explicit_euler;
  p.feed = SpoFeed::hold;
  EXPECT_TRUE(near(rms_error(p, amplitude, 10.0),
                   euler_error_gain(p, 10.0) * amplitude / std::sqrt(2.0), {0.0, 0.005}));
}

TEST(Spo, ErrorAmplitudeFollowsTheTransferFunctionAcrossFrequencies) {
  // exact discretization with the quadratic feed at the paper's 2 ms, for η = 10 and η = 14 (where
  // Euler is unstable): the layer's transfer function at every frequency
  for (double eta : {10.0, 14.0}) {
    const SpoParams p = stand_in(eta, 2e-3, SpoMethod::exact, SpoFeed::quadratic);
    for (double omega : {2.0, 10.0, 40.0, 100.0}) {
      const double amplitude = 1e-3 * omega * omega;  // keeps x̃1 inside the layer
      const double predicted = spo_layer_error_gain(p, omega) * amplitude / std::sqrt(2.0);
      EXPECT_TRUE(near(rms_error(p, amplitude, omega), predicted, {1e-9, 0.01}))
          << "eta " << eta << " omega " << omega;
    }
  }
}

TEST(Spo, FeedBetweenSamplesMattersPastNyquist) {
  // η = 35.5 at 2 ms: the layer's bandwidth (about 10 η² = 12,600 rad/s with the stand-in gains)
  // is past Nyquist (1,571 rad/s); a piecewise-linear x1 feeds the observer acceleration impulses
  // at every sample and its error is many times (17)'s; the parabola through the measured
  // velocity does not
  const SpoParams lin = stand_in(35.5, 2e-3, SpoMethod::exact, SpoFeed::linear);
  SpoParams quad = lin;
  quad.feed = SpoFeed::quadratic;
  const double amplitude = 0.1, omega = 10.0;
  const double predicted = spo_layer_error_gain(lin, omega) * amplitude / std::sqrt(2.0);
  EXPECT_GT(rms_error(lin, amplitude, omega), 50.0 * predicted);
  EXPECT_LT(rms_error(quad, amplitude, omega), 0.05 * rms_error(lin, amplitude, omega));
}

TEST(Spo, ExplicitEulerUnstableWherePredicted) {
  // η = 14 at 2 ms: Euler's spectral radius > 1 and its estimate runs away; the exact
  // discretization meets the transfer function
  SpoParams p = stand_in(14.0, 2e-3, SpoMethod::explicit_euler, SpoFeed::hold);
  ASSERT_GT(spo_euler_spectral_radius(p), 1.0);
  const double amplitude = 0.1, omega = 10.0;
  const double predicted = spo_layer_error_gain(p, omega) * amplitude / std::sqrt(2.0);
  EXPECT_GT(rms_error(p, amplitude, omega), 1e3 * predicted);
  // and η = 10 at 2 ms (radius < 1) stays on its own discrete transfer function
  SpoParams q = stand_in(10.0, 2e-3, SpoMethod::explicit_euler, SpoFeed::hold);
  ASSERT_LT(spo_euler_spectral_radius(q), 1.0);
  EXPECT_TRUE(near(rms_error(q, amplitude, omega),
                   euler_error_gain(q, omega) * amplitude / std::sqrt(2.0), {0.0, 0.005}));
  p.method = SpoMethod::exact;
  p.feed = SpoFeed::quadratic;
  EXPECT_TRUE(near(rms_error(p, amplitude, omega), predicted, {1e-9, 0.01}));
}

// The exact method inside the layer: e^{M r} z for the augmented 6×6 system (16) with 1, σ, σ²
// (state scaled to (x̂1 − x1(τ0), x̂2/a, Ψ̂/a²), a = g1/ε0). Reference: the dense 6×6 Taylor
// exponential (scaling and squaring), in double with 14 terms as the observer computes a step
// that enters the layer part way, in quadruple precision with 24 terms (remainder < 0.25^25/25!)
// for the whole-sample step, which the observer takes from Φ and γ computed once in configure().
using Matrix6 = Eigen::Matrix<double, 6, 6>;
Matrix6 dense_expm(const Matrix6& a) {
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.25) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.25)));
  if (squarings > 60) squarings = 60;
  const Matrix6 x = a / std::ldexp(1.0, squarings);
  Matrix6 term = Matrix6::Identity(), sum = Matrix6::Identity();
  for (int k = 1; k <= 14; ++k) {
    term = (term * x) / static_cast<double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
  return sum;
}

#if defined(__SIZEOF_FLOAT128__)
__extension__ typedef __float128 Quad;
constexpr bool kHaveQuad = true;
#else
typedef long double Quad;
constexpr bool kHaveQuad = false;
#endif
struct Quad6 {
  Quad v[6][6] = {};
};
Quad6 product(const Quad6& x, const Quad6& y) {
  Quad6 p;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) p.v[i][j] += x.v[i][k] * y.v[k][j];
  return p;
}
Quad6 quad_expm(Quad6 a) {
  double norm = 0.0;
  for (const auto& row : a.v) {
    double sum = 0.0;
    for (Quad x : row) sum += std::abs(static_cast<double>(x));
    norm = std::max(norm, sum);
  }
  const int squarings = norm > 0.25 ? static_cast<int>(std::ceil(std::log2(norm / 0.25))) : 0;
  for (auto& row : a.v)
    for (Quad& x : row) x /= static_cast<Quad>(std::ldexp(1.0, squarings));
  Quad6 term, sum;
  for (int i = 0; i < 6; ++i) term.v[i][i] = sum.v[i][i] = 1;
  for (int k = 1; k <= 24; ++k) {
    term = product(term, a);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) sum.v[i][j] += (term.v[i][j] /= k);
  }
  for (int i = 0; i < squarings; ++i) sum = product(sum, sum);
  return sum;
}
Quad quad_abs(Quad x) { return x < 0 ? -x : x; }

// the augmented layer matrix of layer_step for feed slope v, curvature q and input ū, times r
// (in double: as layer_step rounds it; in Quad: exactly, from the observer's double a, b/a, c)
Matrix6 layer_matrix(const SpoParams& p, double v, double q, double ubar, double r) {
  const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0, c = p.eta * p.eta * b / (a * a);
  Matrix6 m = Matrix6::Zero();
  m(0, 0) = -a;
  m(0, 1) = a;
  m(0, 4) = a * v;
  m(0, 5) = a * q;
  m(1, 0) = -b / a;
  m(1, 2) = a;
  m(1, 3) = p.eta * ubar / a;
  m(1, 4) = b / a * v;
  m(1, 5) = b / a * q;
  m(2, 0) = -c;
  m(2, 4) = c * v;
  m(2, 5) = c * q;
  m(4, 3) = 1.0;
  m(5, 4) = 2.0;
  return m * r;
}
Quad6 quad_layer_matrix(const SpoParams& p, double v, double q, double ubar, double r) {
  const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0, c = p.eta * p.eta * b / (a * a);
  const Quad qa = a, qba = b / a, qc = c, qr = r;
  Quad6 m;
  m.v[0][0] = -qa * qr;
  m.v[0][1] = qa * qr;
  m.v[0][4] = qa * v * qr;
  m.v[0][5] = qa * q * qr;
  m.v[1][0] = -qba * qr;
  m.v[1][2] = qa * qr;
  m.v[1][3] = Quad(p.eta) * ubar / qa * qr;
  m.v[1][4] = qba * v * qr;
  m.v[1][5] = qba * q * qr;
  m.v[2][0] = -qc * qr;
  m.v[2][4] = qc * v * qr;
  m.v[2][5] = qc * q * qr;
  m.v[4][3] = qr;
  m.v[5][4] = 2 * qr;
  return m;
}

// The reference exponential itself against closed forms (so the reference is not only the same
// Taylor-and-squaring idea as the code it checks): a Jordan block λ I + N with N² = 0,
// e^A = e^λ (I + N), and a rotation generator, e^A = [[cos θ, −sin θ], [sin θ, cos θ]], with
// norms that need squarings (λ = −40, θ = 30). std::exp/cos/sin are correct to an ulp or so.
TEST(Spo, QuadReferenceExponentialMatchesClosedForms) {
  if (!kHaveQuad) GTEST_SKIP() << "no __float128";
  Quad6 jordan, rotation;
  const double lambda = -40.0, theta = 30.0;
  for (int i = 0; i < 6; ++i) jordan.v[i][i] = lambda;
  jordan.v[0][1] = jordan.v[2][3] = 1;
  rotation.v[0][1] = -theta;
  rotation.v[1][0] = theta;
  const Quad6 ej = quad_expm(jordan), er = quad_expm(rotation);
  const double el = std::exp(lambda);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(static_cast<double>(ej.v[i][i]) - el), 4e-16 * el) << i;
    for (int j = 0; j < 6; ++j) {
      if (j != i && !((i == 0 && j == 1) || (i == 2 && j == 3))) {
        EXPECT_EQ(static_cast<double>(ej.v[i][j]), 0.0) << i << ',' << j;
      }
    }
  }
  EXPECT_LE(std::abs(static_cast<double>(ej.v[0][1]) - el), 4e-16 * el);
  const double c = std::cos(theta), sn = std::sin(theta);
  EXPECT_LE(std::abs(static_cast<double>(er.v[0][0]) - c), 2e-15);
  EXPECT_LE(std::abs(static_cast<double>(er.v[0][1]) + sn), 2e-15);
  EXPECT_LE(std::abs(static_cast<double>(er.v[1][0]) - sn), 2e-15);
  for (int i = 2; i < 6; ++i) EXPECT_EQ(static_cast<double>(er.v[i][i]), 1.0) << i;
}

// The bound, with u = 2^-53 the unit roundoff of double. configure() rounds each entry of Φ, γ
// once from quadruple precision (error <= u relative; the quad computation's own error, 2^-113
// per operation grown by at most 2^s · 6 in s <= 12 squarings, is below 1e-29 relative), and
// update() forms next_i = Σ_j c_ij d_j over six terms (Φ_ij z_j, γ_u ū, γ_v v, γ_q q): six
// products and a recursive sum, |error| <= γ_6 Σ|c d| (γ_n = n u/(1 − n u), Higham, Accuracy and
// Stability of Numerical Algorithms, §3.1), whatever the order or fused multiply-adds. With the
// rounding of c: <= (u + γ_6)(1 + u) S_i < 7.01 u S_i, S_i = Σ_j |c_ij d_j|; 7.02 u S_i with the
// reference's own error. Unscaling: x̂1 = next_0 + x1 (one rounding), x̂2 = next_1 a (one),
// Ψ̂ = (next_2 a) a (two): k u |value|, k = 1, 1, 2.01, and the error of next_i times 1, a, a².
// (The dense double exponential of each step's own matrix, the method before, is off by up to
// 2,300 times this bound on these trials: its input columns a v r, up to ~100, add squarings.)
TEST(Spo, WholeSampleLayerStepEqualsTheExponentialToRounding) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the step is compared with a quadruple-precision exponential at double rounding");
  if (!kHaveQuad) GTEST_SKIP() << "no __float128: the reference would not be exact enough";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double u = 0x1p-53;
  double worst = 0.0;  // largest |error| / bound (measured: 0.90)
  for (int trial = 0; trial < 500; ++trial) {
    const double eta = 5.0 + 20.0 * (unit(rng) + 1.0);
    const double h = trial % 2 ? 1e-3 : 2e-3;
    SpoParams p = stand_in(eta, h, SpoMethod::exact, SpoFeed::quadratic);
    p.g1 *= 1.0 + 0.5 * (unit(rng) + 1.0);
    SlidingPerturbationObserver spo;
    ASSERT_FALSE(spo.configure(p));
    // reset puts x̂1 on x1: the whole sample is inside the layer
    const double x1 = unit(rng), x2 = 3.0 * unit(rng), psi = 100.0 * unit(rng);
    const double ubar = 50.0 * unit(rng), x1_next = x1 + x2 * h + 0.01 * unit(rng) * h;
    spo.reset(x1, x2, psi);
    (void)spo.update(x1_next, ubar, x2 + unit(rng));
    // the observer's own doubles: feed v, q and the scaled state z = (0, x2/a, psi/a²)
    const double a = p.g1 / p.epsilon0;
    const double v = x2, q = (x1_next - x1 - x2 * h) / (h * h);
    const double z1 = x2 / a, z2 = psi / (a * a);
    const Quad6 e = quad_expm(quad_layer_matrix(p, v, q, ubar, h));
    // S_i: the six terms one by one (Φ from any exponential, each γ from its input alone)
    const Quad6 eu = quad_expm(quad_layer_matrix(p, 0.0, 0.0, ubar, h));
    const Quad6 ev = quad_expm(quad_layer_matrix(p, v, 0.0, 0.0, h));
    const Quad6 eq = quad_expm(quad_layer_matrix(p, 0.0, q, 0.0, h));
    const Quad scale[3] = {1, a, Quad(a) * a}, roundings[3] = {1, 1, 2.01};
    const double got[3] = {spo.x1_hat(), spo.x2_hat(), spo.psi_hat()};
    for (int i = 0; i < 3; ++i) {
      const Quad next = e.v[i][1] * z1 + e.v[i][2] * z2 + e.v[i][3];
      const Quad size = quad_abs(eu.v[i][1] * z1) + quad_abs(eu.v[i][2] * z2) +
                        quad_abs(eu.v[i][3]) + quad_abs(ev.v[i][3]) + quad_abs(eq.v[i][3]);
      const Quad ref = i == 0 ? next + x1 : next * scale[i];
      const Quad bound = 7.02 * u * size * scale[i] + roundings[i] * u * quad_abs(ref);
      const Quad error = quad_abs(Quad(got[i]) - ref);
      ASSERT_LE(static_cast<double>(error / bound), 1.0) << "trial " << trial << " component " << i;
      worst = std::max(worst, static_cast<double>(error / bound));
    }
  }
  EXPECT_GT(worst, 0.0);  // the comparison saw rounding, so it was not of identical numbers
}

// A sample that starts outside the layer and enters it part way: the closed-form cubic up to the
// entry instant (scan and bisection as the observer), then the layer over the rest of the sample
// from its 3×3 blocks, bit for bit the dense double exponential (products by structural zeros
// left out, sums in the order of Eigen's fixed-size products).
TEST(Spo, LayerEntryPartWayEqualsTheDenseExponentialBitForBit) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the dense exponential it is compared with bit for bit is double");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  int entered = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double eta = 5.0 + 20.0 * (unit(rng) + 1.0);
    const double h = trial % 2 ? 1e-3 : 2e-3;
    SpoParams p = stand_in(eta, h, SpoMethod::exact, SpoFeed::quadratic);
    p.g1 *= 1.0 + 0.5 * (unit(rng) + 1.0);
    const double g1 = p.g1, g2 = p.g2, eps = p.epsilon0;
    SlidingPerturbationObserver spo;
    ASSERT_FALSE(spo.configure(p));
    // sample 1: a jump of several ε0 in the measurement leaves x̂1 outside the layer
    const double x1 = unit(rng), x2 = 3.0 * unit(rng);
    const double x1a = x1 + 8.0 * eps * unit(rng), vlast = x2 + unit(rng);
    spo.reset(x1, x2, 100.0 * unit(rng));
    (void)spo.update(x1a, 50.0 * unit(rng), vlast);
    if (std::abs(spo.x1_error()) < eps) continue;
    // sample 2, replayed here as the observer computes it
    const double ubar = 50.0 * unit(rng), x1_next = x1a + vlast * h + 0.01 * unit(rng) * h;
    double x1h = spo.x1_hat(), x2h = spo.x2_hat(), psi = spo.psi_hat();
    const double slope = vlast, curv = (x1_next - x1a - vlast * h) / (h * h), r = h;
    const double e0 = x1h - x1a;
    const double s = e0 > 0.0 ? 1.0 : -1.0;
    const double acc = eta * ubar + psi - g2 * s;
    const double c1 = x2h - g1 * s - slope, c2 = acc / 2.0 - curv;
    const double c3 = -eta * eta * g2 * s / 6.0;
    auto inside = [&](double t) { return s * (e0 + t * (c1 + t * (c2 + t * c3))) <= eps; };
    double enter = r;
    bool enters = false;
    for (int i = 1; i <= 32 && !enters; ++i) {
      const double t = r * i / 32;
      if (inside(t)) {
        double lo = r * (i - 1) / 32, hi = t;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (inside(mid) ? hi : lo) = mid;
        }
        enter = hi;
        enters = true;
      }
    }
    (void)spo.update(x1_next, ubar, vlast);
    if (!enters || !(r - enter > 0.0)) continue;
    ++entered;
    const double t = enter;
    x1h += (x2h - g1 * s) * t + acc * t * t / 2.0 - eta * eta * g2 * s * t * t * t / 6.0;
    x2h += acc * t - eta * eta * g2 * s * t * t / 2.0;
    psi += -eta * eta * g2 * s * t;
    const double x1s = x1a + t * (slope + t * curv), v = slope + 2.0 * curv * t;
    const double a = g1 / eps;
    Eigen::Matrix<double, 6, 1> z;
    z << x1h - x1s, x2h / a, psi / (a * a), 1.0, 0.0, 0.0;
    const Eigen::Matrix<double, 6, 1> next =
        dense_expm(layer_matrix(p, v, curv, ubar, r - t)) * z;
    ASSERT_EQ(bits(spo.x1_hat()), bits(next[0] + x1s)) << "trial " << trial;
    ASSERT_EQ(bits(spo.x2_hat()), bits(next[1] * a)) << "trial " << trial;
    ASSERT_EQ(bits(spo.psi_hat()), bits(next[2] * a * a)) << "trial " << trial;
  }
  EXPECT_GT(entered, 100);  // the path was exercised (330 of the 2000 trials)
}

TEST(Spo, NonFiniteInputHoldsTheEstimate) {
  SlidingPerturbationObserver spo;
  ASSERT_FALSE(spo.configure(SpoParams{}));
  spo.reset(0.0, 0.0, 0.25);
  EXPECT_EQ(spo.update(std::nan(""), 0.0), Status::input_not_finite);
  EXPECT_EQ(spo.psi_hat(), 0.25);
  EXPECT_EQ(spo.status(), Status::input_not_finite);
  EXPECT_EQ(spo.non_finite_events(), 1u);
  EXPECT_EQ(spo.update(0.0, std::numeric_limits<double>::infinity()), Status::input_not_finite);
  EXPECT_EQ(spo.psi_hat(), 0.25);
  EXPECT_EQ(spo.non_finite_events(), 2u);
  // before configure() nothing happens
  SlidingPerturbationObserver unconfigured;
  EXPECT_EQ(unconfigured.update(0.1, 0.0), Status::not_configured);
  EXPECT_EQ(unconfigured.psi_hat(), 0.0);
}

// A finite input so large that the integration overflows (no test reached this path before
// scripts/coverage.sh listed it): output_not_finite, the last finite state held exactly, counted;
// within two ordinary samples (a feed between samples that starts from the huge one may overflow
// once more, and is held likewise) it advances again, finite.
TEST(Spo, AnOverflowingStepHoldsTheLastFiniteState) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("its inputs are chosen to overflow double; in float they overflow already on entry");
  for (SpoMethod method : {SpoMethod::exact, SpoMethod::explicit_euler}) {
    SCOPED_TRACE(std::string(to_string(method)));
    SpoParams p;
    p.method = method;
    SlidingPerturbationObserver spo;
    ASSERT_FALSE(spo.configure(p));
    spo.reset(0.0, 0.0, 0.25);
    ASSERT_EQ(spo.update(1e-4, 0.0), Status::ok);
    const double x1 = spo.x1_hat(), x2 = spo.x2_hat(), psi = spo.psi_hat();
    EXPECT_EQ(spo.update(1e308, 1e308), Status::output_not_finite);
    EXPECT_EQ(spo.x1_hat(), x1);
    EXPECT_EQ(spo.x2_hat(), x2);
    EXPECT_EQ(spo.psi_hat(), psi);
    EXPECT_EQ(spo.non_finite_events(), 1u);
    Status next = Status::output_not_finite;
    for (int k = 2; k <= 3 && next == Status::output_not_finite; ++k) {
      next = spo.update(1e-4 * k, 0.0);
      if (next == Status::output_not_finite) {
        EXPECT_EQ(spo.psi_hat(), psi) << "held";
      }
    }
    EXPECT_TRUE(next == Status::ok || next == Status::outside_layer) << static_cast<int>(next);
    EXPECT_NE(spo.x1_hat(), x1);  // advanced
    EXPECT_TRUE(std::isfinite(spo.psi_hat()) && std::isfinite(spo.x1_hat()));
  }
}

TEST(Spo, UpdateDoesNotAllocate) {
  for (SpoMethod m : {SpoMethod::explicit_euler, SpoMethod::exact}) {
    SlidingPerturbationObserver spo;
    SpoParams p = stand_in(35.5, 2e-3, m, SpoFeed::quadratic);
    p.substeps = 3;
    ASSERT_FALSE(spo.configure(p));
    test::AllocationScope scope;
    spo.reset(0.1);
    for (int k = 0; k < 200; ++k) (void)spo.update(0.1 * std::sin(0.01 * k), 0.5, 0.0);
    EXPECT_EQ(scope.count(), 0u);
  }
}

}  // namespace
}  // namespace robosmc
