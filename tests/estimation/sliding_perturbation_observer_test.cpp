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
    const double psi_hat = spo.update(x, 0.0, v);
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
  // outside the layer, sat = ±1 over the whole sample: ΔΨ̂ = −η² g2 s h exactly (exact method),
  // whatever ū; inside, Euler's ΔΨ̂ = −h η² g2 x̃1/ε0. The first update makes x1 = 0 the held
  // measurement; the second is checked.
  const double h = 1e-3;
  SlidingPerturbationObserver spo;
  SpoParams p = stand_in(10.0, h, SpoMethod::exact, SpoFeed::hold);
  ASSERT_FALSE(spo.configure(p));
  spo.reset(1.0, 0.0, 0.0);
  spo.update(0.0, 3.7);
  ASSERT_GT(spo.x1_error(), p.epsilon0);
  const double psi1 = spo.psi_hat();
  spo.update(0.0, 3.7);
  EXPECT_TRUE(near(spo.psi_hat() - psi1, -p.eta * p.eta * p.g2 * h, {1e-9, 1e-12}));

  p.method = SpoMethod::explicit_euler;
  ASSERT_FALSE(spo.configure(p));
  spo.reset(0.0, 0.2, 0.5);
  spo.update(0.0, -1.3);
  const double x_tilde = spo.x1_error();
  ASSERT_LT(std::abs(x_tilde), p.epsilon0);
  ASSERT_GT(std::abs(x_tilde), 0.0);
  const double psi2 = spo.psi_hat();
  spo.update(0.0, -1.3);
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

// The exact method's step inside the layer is e^{M r} z for the augmented 6×6 system (16) with
// 1, σ, σ²; the observer forms it from 3×3 blocks without the products by structural zeros.
// Reference: the dense 6×6 Taylor exponential (scaling and squaring, 14 terms) times z, as the
// observer computed it before. Bit for bit, over random gains, states, inputs and feeds.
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

TEST(Spo, LayerStepEqualsTheDenseExponentialBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  int squared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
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
    spo.update(x1_next, ubar, x2 + unit(rng));
    // the reference: the feed x1(σ) = x1 + v σ + q σ² and the scaled state, as in layer_step
    const double a = p.g1 / p.epsilon0, b = p.g2 / p.epsilon0, c = eta * eta * b / (a * a);
    const double v = x2, q = (x1_next - x1 - x2 * h) / (h * h);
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
    const Matrix6 mr = m * h;
    if (mr.cwiseAbs().rowwise().sum().maxCoeff() > 0.5) ++squared;
    Eigen::Matrix<double, 6, 1> z;
    z << x1 - x1, x2 / a, psi / (a * a), 1.0, 0.0, 0.0;
    const Eigen::Matrix<double, 6, 1> next = dense_expm(mr) * z;
    ASSERT_EQ(bits(spo.x1_hat()), bits(next[0] + x1)) << "trial " << trial;
    ASSERT_EQ(bits(spo.x2_hat()), bits(next[1] * a)) << "trial " << trial;
    ASSERT_EQ(bits(spo.psi_hat()), bits(next[2] * a * a)) << "trial " << trial;
  }
  EXPECT_GT(squared, 1000);  // the squarings were exercised
}

TEST(Spo, NonFiniteInputHoldsTheEstimate) {
  SlidingPerturbationObserver spo;
  ASSERT_FALSE(spo.configure(SpoParams{}));
  spo.reset(0.0, 0.0, 0.25);
  EXPECT_EQ(spo.update(std::nan(""), 0.0), 0.25);
  EXPECT_EQ(spo.status(), SpoStatus::input_not_finite);
  EXPECT_EQ(spo.non_finite_events(), 1u);
  EXPECT_TRUE(std::isfinite(spo.update(0.0, std::numeric_limits<double>::infinity())));
}

TEST(Spo, UpdateDoesNotAllocate) {
#ifdef ROBOSMC_ALLOC_COUNTER
  for (SpoMethod m : {SpoMethod::explicit_euler, SpoMethod::exact}) {
    SlidingPerturbationObserver spo;
    SpoParams p = stand_in(35.5, 2e-3, m, SpoFeed::quadratic);
    p.substeps = 3;
    ASSERT_FALSE(spo.configure(p));
    test::AllocationScope scope;
    spo.reset(0.1);
    for (int k = 0; k < 200; ++k) spo.update(0.1 * std::sin(0.01 * k), 0.5, 0.0);
    EXPECT_EQ(scope.count(), 0u);
  }
#else
  GTEST_SKIP() << "allocation counter not available";
#endif
}

}  // namespace
}  // namespace robosmc
