// Levant differentiators: coefficient tables, the implicit step against its defining equation,
// exactness on polynomials, accuracy O(τ^{n+1−i}) and O(ε^{(n+1−i)/(n+1)}), no chattering of the
// implicit form, convergence with the two n = 2 gain sets, large L, L(t), guards, no allocation.
#include "robosmc/estimation/levant_differentiator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace {

using robosmc::DifferentiatorDiscretization;
using robosmc::LevantDifferentiator;
using robosmc::LevantParams;
using robosmc::Status;
using robosmc::test::near;

constexpr auto kImplicit = DifferentiatorDiscretization::implicit_euler;
constexpr auto kExplicit = DifferentiatorDiscretization::explicit_euler;

LevantParams params(int n, double L, double tau, DifferentiatorDiscretization d) {
  LevantParams p;
  p.order = n;
  p.lipschitz = L;
  p.sample_time = tau;
  p.discretization = d;
  return p;
}

LevantDifferentiator make(const LevantParams& p) {
  LevantDifferentiator d;
  const auto e = d.configure(p);
  EXPECT_FALSE(e) << e->message;
  return d;
}

// f(t) = Σ_j a_j t^j / j! and its derivatives
struct Polynomial {
  std::vector<double> a;
  double operator()(int i, double t) const {
    double s = 0.0;
    for (int j = int(a.size()) - 1; j >= i; --j) s = s * t / double(j - i + 1) + a[std::size_t(j)];
    return s;
  }
};

// the sin t derivatives
double dsin(int i, double t) {
  switch (i % 4) {
    case 0:
      return std::sin(t);
    case 1:
      return std::cos(t);
    case 2:
      return -std::sin(t);
    default:
      return -std::cos(t);
  }
}

// max |z_i − f^(i)| over t in [t_from, t_end], per i
template <typename F>
std::vector<double> max_errors(LevantDifferentiator& d, F f, double t_from, double t_end,
                               double noise = 0.0, unsigned seed = 1) {
  const double tau = d.params().sample_time;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  std::vector<double> e(std::size_t(d.order()) + 1, 0.0);
  const long steps = std::lround(t_end / tau);
  for (long k = 1; k <= steps; ++k) {
    const double t = double(k) * tau;
    (void)d.update(f(0, t) + (noise > 0.0 ? u(rng) : 0.0));
    if (t < t_from) continue;
    for (int i = 0; i <= d.order(); ++i)
      e[std::size_t(i)] = std::max(e[std::size_t(i)], std::abs(d.z(i) - f(i, t)));
  }
  return e;
}

// ---- tables and validation ---------------------------------------------------------------------

TEST(LevantTables, NonRecursiveTableFollowsFromTheRecursiveGains) {
  // NOTES.md prints the non-recursive sets to 2 decimals; the rule reproduces them
  for (int n = 1; n <= 5; ++n) {
    const auto table = robosmc::levant_nonrecursive_coefficients(n);
    const auto rule =
        robosmc::levant_nonrecursive_from_recursive(robosmc::levant_recursive_coefficients(n));
    ASSERT_EQ(table.size(), std::size_t(n) + 1);
    ASSERT_EQ(rule.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i)
      EXPECT_TRUE(near(rule[i], table[i], {0.005 + 1e-12, 0.0})) << "n = " << n << ", i = " << i;
  }
  EXPECT_EQ(robosmc::levant_nonrecursive_coefficients(2), (std::vector<double>{1.1, 2.12, 2.0}));
  EXPECT_EQ(robosmc::levant_recursive_coefficients(2), (std::vector<double>{1.1, 1.5, 2.0}));
  EXPECT_EQ(robosmc::levant_recursive_coefficients(7),
            (std::vector<double>{1.1, 1.5, 2, 3, 5, 7, 10, 12}));
  EXPECT_EQ(robosmc::levant_nonrecursive_coefficients(7).size(), 8u);
  EXPECT_TRUE(robosmc::levant_nonrecursive_coefficients(0).empty());
  EXPECT_TRUE(robosmc::levant_recursive_coefficients(8).empty());
}

TEST(LevantParams, ValidationMessagesNameValueIndexAndRule) {
  auto message = [](LevantParams p) {
    const auto e = p.validate();
    return e ? e->message : std::string("ok");
  };
  LevantParams p;
  EXPECT_EQ(message(p), "ok");
  p.order = 0;
  EXPECT_EQ(message(p), "order = 0 must be in [1, 7]");
  p.order = 8;
  EXPECT_EQ(message(p), "order = 8 must be in [1, 7]");
  p = {};
  p.lipschitz = -1.0;
  EXPECT_EQ(message(p), "lipschitz = -1 must be > 0 and finite");
  p = {};
  p.sample_time = 0.0;
  EXPECT_EQ(message(p), "sample_time = 0 must be > 0 and finite");
  p = {};
  p.lambda = {1.1, 2.12};
  EXPECT_EQ(message(p),
            "lambda has 2 values, expected order + 1 = 3 (λ_0 … λ_n), or none for "
            "the standard table");
  p.lambda = {1.1, 0.0, 2.0};
  EXPECT_EQ(message(p), "lambda[1] = 0 must be > 0 and finite");
  LevantDifferentiator d;
  EXPECT_TRUE(d.configure(p));
  EXPECT_FALSE(d.configured());
  EXPECT_EQ(d.update(1.0), Status::not_configured);
  EXPECT_EQ(d.status(), Status::not_configured);
  EXPECT_EQ(d.z(0), 0.0);
}

// ---- the implicit step solves its defining equation ---------------------------------------------

TEST(LevantImplicit, OneStepSolvesTheBackwardEulerEquation) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the step's equation is checked to double rounding, with jumps down to 1e-12");
  // literal form (outputs = state): x1 − x0 = τ (A x1 + c(σ1)), σ1 = x1_0 − f1, with the
  // set-valued sign; far from the sliding set (P up to 1e12) and near it, n = 1 … 7
  for (int n = 1; n <= 7; ++n) {
    for (double jump : {1e-12, 1e-9, 1e-3, 1.0, 1e3}) {
      for (double sgn : {1.0, -1.0}) {
        auto p = params(n, 2.0, 1e-2, kImplicit);
        p.proper_discretization = false;
        auto d = make(p);
        std::vector<robosmc::Real> x0(std::size_t(n), 0);  // the state is Real
        for (int i = 0; i < n; ++i) x0[std::size_t(i)] = 0.3 * (i + 1) * (i % 2 ? -1 : 1);
        d.reset(0.5, x0);
        const std::vector<double> before(d.state().begin(), d.state().end());
        const double f1 = 0.5 + sgn * jump;
        (void)d.update(f1);
        const auto x1 = d.state();
        const double sigma = x1[0] - f1;
        // z_0 is stored as f + σ: x1_0 − f1 recovers σ up to the rounding of the sum
        EXPECT_TRUE(near(sigma, d.sigma(), {4e-16 * std::abs(f1), 0.0}));
        const double L = 2.0, tau = 1e-2;
        const auto& lam = d.lambda();
        const double sign = d.sliding() ? 0.0 : (sigma > 0 ? 1.0 : -1.0);
        if (d.sliding()) {
          EXPECT_EQ(sigma, 0.0);
        }
        double scale = 0.0;  // the size of the terms, for a relative check
        for (int i = 0; i < n; ++i) {
          const auto ui = std::size_t(i);
          const double corr = -lam[std::size_t(n - i)] * std::pow(L, double(i + 1) / (n + 1)) *
                              std::pow(std::abs(sigma), double(n - i) / (n + 1)) * sign;
          const double residual = x1[ui] - before[ui] - tau * (x1[ui + 1] + corr);
          scale = std::abs(x1[ui]) + std::abs(before[ui]) + tau * std::abs(x1[ui + 1]);
          EXPECT_LE(std::abs(residual), 1e-12 * (1.0 + scale))
              << "n = " << n << ", i = " << i << ", jump = " << sgn * jump;
        }
        // last equation: x1_n − x0_n = −τ λ_0 L ξ with ξ = sign σ, or ξ in [−1, 1] in sliding
        const double xi = -(x1[std::size_t(n)] - before[std::size_t(n)]) / (tau * lam[0] * L);
        if (d.sliding()) {
          EXPECT_LE(std::abs(xi), 1.0 + 1e-12);
        } else {
          EXPECT_TRUE(near(xi, sign, {1e-9, 0.0})) << "n = " << n << ", jump = " << sgn * jump;
        }
        EXPECT_LE(d.max_iterations(), 64);
      }
    }
  }
}

// ---- exactness on polynomials
// --------------------------------------------------------------------

TEST(LevantDifferentiator, ImplicitIsExactOnPolynomialsOfDegreeUpToN) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("exactness on polynomials is checked at a double tolerance");
  // after convergence z_i equals f^(i) to round-off. In sliding the state holds the backward
  // differences of the samples, so the error left is the rounding of values of size max|f|
  // amplified by the i-th difference (2^i) and the 1/τ^i: bound 1e-14 max|f| (2/τ)^i, far below
  // the O(τ f^(i+1)) bias of the literal discretization (LiteralImplicitEuler… below)
  for (int n = 1; n <= 4; ++n) {
    for (int degree = 0; degree <= n; ++degree) {
      Polynomial f{std::vector<double>(std::size_t(degree) + 1)};
      for (int j = 0; j <= degree; ++j) f.a[std::size_t(j)] = (j % 2 ? -0.7 : 1.3) / (j + 1);
      const double tau = 0.05;
      auto d = make(params(n, 10.0, tau, kImplicit));
      d.reset(0.0);
      const auto e = max_errors(d, f, 15.0, 20.0);
      double fmax = 0.0;
      for (double t = 0; t <= 20.0; t += tau) fmax = std::max(fmax, std::abs(f(0, t)));
      for (int i = 0; i <= n; ++i) {
        const double roundoff = 1e-14 * fmax * std::pow(2.0 / tau, i);
        EXPECT_LE(e[std::size_t(i)], roundoff)
            << "n = " << n << ", degree " << degree << ", i = " << i;
      }
      EXPECT_TRUE(d.sliding());
    }
  }
}

TEST(LevantDifferentiator,
     ExplicitIsExactOnPolynomialsUpToAChatteringThatVanishesAsTauToTheNPlusOneMinusI) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the chattering's scaling in tau is measured below float resolution");
  // the explicit form cannot slide: after convergence it chatters in a band around f^(i).
  // On a polynomial of degree n (f^(n+1) = 0) the error dynamics do not depend on f and are
  // homogeneous, so every limit cycle has the size c_i L τ^{n+1−i}; which cycle a run lands on
  // depends on its start, so c_i varies from run to run (measured 0.75 … 60 for n <= 4, printed
  // and in docs/differentiators.md). Asserted: the band is of order L τ^{n+1−i} (c_i < 100) and
  // shrinks when τ is halved — exact in the limit τ → 0.
  for (int n = 1; n <= 4; ++n) {
    Polynomial f{std::vector<double>(std::size_t(n) + 1)};
    for (int j = 0; j <= n; ++j) f.a[std::size_t(j)] = (j % 2 ? -0.7 : 1.3) / (j + 1);
    const double L = 10.0;
    std::vector<std::vector<double>> bands;
    for (double tau : {0.02, 0.01}) {
      auto d = make(params(n, L, tau, kExplicit));
      d.reset(0.0);
      bands.push_back(max_errors(d, f, 25.0, 30.0));
      for (int i = 0; i <= n; ++i)
        std::printf("explicit n = %d, tau = %g, i = %d: max error %.3g = %.3g L tau^%d\n", n, tau,
                    i, bands.back()[std::size_t(i)],
                    bands.back()[std::size_t(i)] / (L * std::pow(tau, n + 1 - i)), n + 1 - i);
    }
    for (int i = 0; i <= n; ++i) {
      const auto ui = std::size_t(i);
      EXPECT_LT(bands[1][ui], bands[0][ui]) << "n = " << n << ", i = " << i;
      EXPECT_LT(bands[1][ui], 100.0 * L * std::pow(0.01, n + 1 - i))
          << "n = " << n << ", i = " << i;
    }
  }
}

TEST(LevantDifferentiator, LiteralImplicitEulerIsBiasedByHalfTauFSecond) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the bias is measured at a double tolerance");
  // without the output combination the sliding state is the backward differences:
  // on f = t²/2 · c, x_1 = f' − τ c/2 exactly (closed form); the proper form removes it
  const double c = 3.0, tau = 0.01;
  Polynomial f{{0.0, 0.0, c}};
  for (bool proper : {false, true}) {
    auto p = params(2, 1.0, tau, kImplicit);
    p.proper_discretization = proper;
    auto d = make(p);
    d.reset(0.0);
    max_errors(d, f, 0.0, 20.0);
    const double t = 20.0;
    EXPECT_TRUE(d.sliding());
    EXPECT_TRUE(near(d.z(1), f(1, t) - (proper ? 0.0 : tau * c / 2.0), {1e-9, 0.0})) << proper;
    EXPECT_TRUE(near(d.z(2), c, {1e-7, 0.0}));
  }
}

// ---- accuracy on sin t
// ---------------------------------------------------------------------------

TEST(LevantDifferentiator, ErrorOnSinScalesAsTauToTheNPlusOneMinusI) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the error's scaling in tau is measured below float resolution");
  // n = 2, L = 1.1 >= |f'''|; max error over [20, 40] s at τ = 4, 2, 1, 0.5 ms
  const int n = 2;
  for (auto disc : {kImplicit, kExplicit}) {
    std::vector<std::vector<double>> errors;
    const std::vector<double> taus = {4e-3, 2e-3, 1e-3, 5e-4};
    for (double tau : taus) {
      auto d = make(params(n, 1.1, tau, disc));
      d.reset(0.0);
      errors.push_back(max_errors(d, dsin, 20.0, 40.0));
    }
    for (int i = 0; i <= n; ++i) {
      for (std::size_t k = 1; k < taus.size(); ++k) {
        const double a = errors[k - 1][std::size_t(i)], b = errors[k][std::size_t(i)];
        if (disc == kImplicit && i == 0) {
          // the implicit form slides: z_0 = f exactly
          EXPECT_EQ(a, 0.0);
          EXPECT_EQ(b, 0.0);
          continue;
        }
        const double order = std::log2(a / b);
        std::printf("%s i = %d, tau %.4g -> %.4g: error %.3g -> %.3g, observed order %.2f\n",
                    disc == kImplicit ? "implicit" : "explicit", i, taus[k - 1], taus[k], a, b,
                    order);
        EXPECT_TRUE(near(order, n + 1 - i, {0.3, 0.0})) << "i = " << i << ", k = " << k;
      }
    }
  }
}

TEST(LevantDifferentiator, ErrorWithBoundedNoiseScalesAsEpsToTheNPlusOneMinusIOverNPlusOne) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("noise down to 1e-6 and its error's scaling are below float resolution");
  // n = 2, f = sin t + uniform noise in [−ε, ε] (seeded), τ = 0.1 ms so that ε >> L τ³;
  // the least-squares slope of log error against log ε over 1e-6 … 1e-3
  const int n = 2;
  const std::vector<double> eps = {1e-6, 1e-5, 1e-4, 1e-3};
  for (auto disc : {kImplicit, kExplicit}) {
    std::vector<std::vector<double>> errors;
    for (double e : eps) {
      auto d = make(params(n, 1.1, 1e-4, disc));
      d.reset(0.0, std::vector<robosmc::Real>{1.0, 0.0});
      errors.push_back(max_errors(d, dsin, 10.0, 20.0, e, 7));
    }
    for (int i = 0; i <= n; ++i) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (std::size_t k = 0; k < eps.size(); ++k) {
        const double x = std::log(eps[k]), y = std::log(errors[k][std::size_t(i)]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double m = double(eps.size());
      const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
      std::printf("%s noise: i = %d, slope %.3f (theory %.3f), error at eps = 1e-4: %.3g\n",
                  disc == kImplicit ? "implicit" : "explicit", i, slope,
                  double(n + 1 - i) / (n + 1), errors[2][std::size_t(i)]);
      EXPECT_TRUE(near(slope, double(n + 1 - i) / (n + 1), {0.05, 0.0})) << "i = " << i;
    }
  }
}

// ---- chattering
// ----------------------------------------------------------------------------------

TEST(LevantDifferentiator, ImplicitDoesNotChatterExplicitOscillatesWithLTauCubed) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the oscillation's amplitude is measured below float resolution");
  // quadratic f, n = 2: after convergence the implicit z_0 is f_k at every sample; the explicit
  // z_0 − f oscillates with an amplitude proportional to L τ³ (×8 when τ doubles)
  Polynomial f{{0.2, -0.5, 0.8}};
  const double L = 1.0;
  std::vector<double> amplitude;
  for (double tau : {2e-3, 1e-3}) {
    auto imp = make(params(2, L, tau, kImplicit));
    auto exp = make(params(2, L, tau, kExplicit));
    imp.reset(0.0);
    exp.reset(0.0);
    double worst_implicit = 0.0, worst_explicit = 0.0, min_explicit = 1.0;
    int sign_changes = 0;
    double last = 0.0;
    const long steps = std::lround(30.0 / tau);
    for (long k = 1; k <= steps; ++k) {
      const double t = double(k) * tau, fk = f(0, t);
      (void)imp.update(fk);
      (void)exp.update(fk);
      if (t < 20.0) continue;
      worst_implicit = std::max(worst_implicit, std::abs(imp.z(0) - fk));
      const double s = exp.z(0) - fk;
      worst_explicit = std::max(worst_explicit, std::abs(s));
      min_explicit = std::min(min_explicit, std::abs(s));
      if (s * last < 0) ++sign_changes;
      last = s;
    }
    EXPECT_EQ(worst_implicit, 0.0) << tau;
    EXPECT_GT(sign_changes, 100) << tau;  // it oscillates around f, it is not a bias
    std::printf("tau = %g: explicit |z0 - f| up to %.3g = %.3g L tau^3 (%d sign changes in 10 s)\n",
                tau, worst_explicit, worst_explicit / (L * tau * tau * tau), sign_changes);
    amplitude.push_back(worst_explicit);
  }
  EXPECT_TRUE(near(std::log2(amplitude[0] / amplitude[1]), 3.0, {0.3, 0.0}));
}

// ---- convergence with the two n = 2 gain sets
// ------------------------------------------------------

// the last time in [0, 60] s at which some |z_i − f^(i)| exceeded 1e-2 (τ = 1 ms, f = sin t)
double convergence_time(std::vector<double> lambda, DifferentiatorDiscretization disc) {
  auto p = params(2, 1.1, 1e-3, disc);
  p.lambda = std::move(lambda);
  auto d = make(p);
  d.reset(0.0);  // zero state: z = 0 (f(0) = 0, f'(0) = 1)
  double last_bad = 0.0;
  for (long k = 1; k <= 60000; ++k) {
    const double t = double(k) * 1e-3;
    (void)d.update(std::sin(t));
    for (int i = 0; i <= 2; ++i)
      if (std::abs(d.z(i) - dsin(i, t)) > 1e-2) last_bad = t;
  }
  return last_bad;
}

TEST(LevantDifferentiator, PrintedRecursiveGainsConvergeMoreSlowlyThanTheNonRecursiveSet) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("convergence is detected at a double threshold");
  // Galicki's printed (1.1, 1.5, 2) in the non-recursive form vs the standard (1.1, 2.12, 2).
  // NOTES.md expects roughly 2–3× longer; the test only requires both to converge and prints
  // the ratio (docs/differentiators.md records it)
  for (auto disc : {kImplicit, kExplicit}) {
    const double printed = convergence_time({1.1, 1.5, 2.0}, disc);
    const double standard = convergence_time({1.1, 2.12, 2.0}, disc);
    std::printf(
        "%s: convergence to 1e-2 from zero: (1.1, 1.5, 2) %.3f s, (1.1, 2.12, 2) %.3f s, "
        "ratio %.2f\n",
        disc == kImplicit ? "implicit" : "explicit", printed, standard, printed / standard);
    EXPECT_LT(printed, 50.0);
    EXPECT_LT(standard, 50.0);
    EXPECT_GT(printed, standard);
    ::testing::Test::RecordProperty(disc == kImplicit ? "implicit_ratio" : "explicit_ratio",
                                    std::to_string(printed / standard));
  }
}

// ---- large and time-varying L
// ----------------------------------------------------------------------

TEST(LevantDifferentiator, ExplicitErrorGrowsWithLWhileImplicitDoesNot) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the error's growth is measured below float resolution");
  // τ = 1 ms, sin t. With a constant L the explicit form does not diverge (the discrete map is
  // homogeneous) but its chattering in z_2 grows like L τ; the implicit one slides and its error
  // does not depend on L
  std::vector<double> e_exp, e_imp;
  const std::vector<double> Ls = {1e2, 1e4, 1e6};
  for (double L : Ls) {
    auto imp = make(params(2, L, 1e-3, kImplicit));
    auto exp = make(params(2, L, 1e-3, kExplicit));
    imp.reset(0.0, std::vector<robosmc::Real>{1.0, 0.0});
    exp.reset(0.0, std::vector<robosmc::Real>{1.0, 0.0});
    e_imp.push_back(max_errors(imp, dsin, 5.0, 10.0)[2]);
    e_exp.push_back(max_errors(exp, dsin, 5.0, 10.0)[2]);
    std::printf("L = %g: max |z2 - f''| explicit %.3g (= %.2f L tau), implicit %.3g\n", L,
                e_exp.back(), e_exp.back() / (L * 1e-3), e_imp.back());
    EXPECT_TRUE(std::isfinite(e_exp.back()));
  }
  for (std::size_t k = 1; k < Ls.size(); ++k) {
    EXPECT_TRUE(near(e_exp[k] / e_exp[k - 1], Ls[k] / Ls[k - 1], {0.0, 0.2}));
    EXPECT_TRUE(near(e_imp[k], e_imp[0], {0.0, 1e-6}));
  }
  EXPECT_GT(e_exp.back(), 1e3);   // useless at L = 1e6
  EXPECT_LT(e_imp.back(), 2e-3);  // the implicit error is the O(τ) of z_2
}

TEST(LevantDifferentiator, PerStepLipschitzEqualsTheConfiguredOneAndIsFrozenWithinTheStep) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("compares a Real state with a double-precision reference");
  for (auto disc : {kImplicit, kExplicit}) {
    auto a = make(params(2, 5.0, 1e-3, disc));
    auto b = make(params(2, 1.0, 1e-3, disc));
    a.reset(0.1);
    b.reset(0.1);
    for (int k = 1; k <= 3000; ++k) {
      const double t = k * 1e-3;
      (void)a.update(std::sin(t));
      (void)b.update(std::sin(t), 5.0);
    }
    for (int i = 0; i <= 2; ++i) EXPECT_EQ(a.z(i), b.z(i));
    // an invalid L(t) falls back to the configured L and is counted
    EXPECT_EQ(b.update(std::sin(3.001), -1.0), Status::lipschitz_invalid);
    EXPECT_EQ(a.update(std::sin(3.001), 1.0), Status::ok);
    EXPECT_EQ(b.status(), Status::lipschitz_invalid);
    EXPECT_EQ(b.invalid_lipschitz(), 1u);
    EXPECT_EQ(b.update(std::sin(3.002), std::numeric_limits<double>::infinity()),
              Status::lipschitz_invalid);
    EXPECT_EQ(b.invalid_lipschitz(), 2u);
  }
  // L(t) large in the transient (as Galicki's (25) in its first instants): both stay finite and
  // converge once L(t) is back to 1.1
  for (auto disc : {kImplicit, kExplicit}) {
    auto d = make(params(2, 1.1, 1e-3, disc));
    d.reset(0.0);
    double late = 0.0;
    for (long k = 1; k <= 40000; ++k) {
      const double t = double(k) * 1e-3;
      (void)d.update(std::sin(t), 1.1 + 1e6 * std::exp(-t));
      if (t > 30.0) late = std::max(late, std::abs(d.z(2) + std::sin(t)));
    }
    EXPECT_EQ(d.non_finite_outputs(), 0u);
    EXPECT_LT(late, 1e-2);
  }
}

TEST(LevantDifferentiator, HigherOrdersStayFiniteAndConverge) {
  for (int n = 5; n <= 7; ++n) {
    for (auto disc : {kImplicit, kExplicit}) {
      auto d = make(params(n, 1.1, 1e-2, disc));
      d.reset(0.0);
      const auto e = max_errors(d, dsin, 150.0, 200.0);
      EXPECT_LT(e[1], 1e-3) << "n = " << n;
      for (double v : d.state()) EXPECT_TRUE(std::isfinite(v));
    }
  }
}

// ---- guards and real-time
// ------------------------------------------------------------------------

TEST(LevantDifferentiator, NonFiniteSampleHoldsTheStateAndIsCounted) {
  for (auto disc : {kImplicit, kExplicit}) {
    auto d = make(params(2, 1.1, 1e-3, disc));
    d.reset(0.0, std::vector<robosmc::Real>{1.0, 0.0});
    for (int k = 1; k <= 100; ++k) (void)d.update(std::sin(k * 1e-3));
    const std::vector<double> held(d.state().begin(), d.state().end());
    EXPECT_EQ(d.update(std::numeric_limits<double>::quiet_NaN()), Status::input_not_finite);
    EXPECT_EQ(d.status(), Status::input_not_finite);
    EXPECT_EQ(d.update(std::numeric_limits<double>::infinity()), Status::input_not_finite);
    EXPECT_EQ(d.non_finite_inputs(), 2u);
    EXPECT_EQ(d.steps(), 100u);
    for (std::size_t i = 0; i < held.size(); ++i) EXPECT_EQ(d.state()[i], held[i]);
    EXPECT_EQ(d.update(std::sin(0.101)), Status::ok);
    EXPECT_EQ(d.status(), Status::ok);
  }
}

TEST(LevantDifferentiator, ResetSetsTheOutputsAndClearsTheCounters) {
  for (bool proper : {true, false}) {
    for (auto disc : {kImplicit, kExplicit}) {
      auto p = params(3, 2.0, 1e-2, disc);
      p.proper_discretization = proper;
      auto d = make(p);
      EXPECT_EQ(d.update(std::numeric_limits<double>::quiet_NaN()), Status::input_not_finite);
      d.reset(1.5, std::vector<robosmc::Real>{-0.5, 2.0});  // z_3 missing: 0
      EXPECT_EQ(d.non_finite_inputs(), 0u);
      EXPECT_TRUE(near(d.z(0), 1.5, {1e-15, 0}));
      EXPECT_TRUE(near(d.z(1), -0.5, {1e-15, 0}));
      EXPECT_TRUE(near(d.z(2), 2.0, {1e-15, 0}));
      EXPECT_TRUE(near(d.z(3), 0.0, {1e-15, 0}));
      EXPECT_EQ(d.z(4), 0.0);
      EXPECT_EQ(d.z(-1), 0.0);
    }
  }
}

TEST(LevantDifferentiator, ResetAndUpdateDoNotAllocate) {
  for (int n = 1; n <= 7; ++n) {
    for (auto disc : {kImplicit, kExplicit}) {
      auto d = make(params(n, 1.1, 1e-3, disc));
      robosmc::JointDifferentiators joints;
      ASSERT_FALSE(joints.configure(params(n, 1.1, 1e-3, disc), 7));
      const robosmc::RealVector q0 = robosmc::RealVector::Constant(7, 0.1);
      robosmc::RealVector q = q0;
      const std::vector<robosmc::RealVector> init(2, robosmc::RealVector::Constant(7, 0.5));
      const std::vector<robosmc::Real> z0 = {0.5, 0.5};
      robosmc::test::AllocationScope scope;
      d.reset(0.1, z0);
      joints.reset(q0, init);
      for (int k = 1; k <= 200; ++k) {
        (void)d.update(std::sin(k * 1e-3) * 100.0,
                       k % 2 ? 1e3 : std::numeric_limits<double>::quiet_NaN());
        q.setConstant(std::cos(k * 1e-3));
        (void)joints.update(q);
      }
      (void)d.update(std::numeric_limits<double>::quiet_NaN());
      EXPECT_EQ(scope.count(), 0u) << "n = " << n;
    }
  }
}

}  // namespace
