// The Suboptimal family of Ferrara 2015: condition (13), the transient function (18)–(20), the
// contraction of the extremal values (23), and the Fig. 2 case (perturbed double integrator,
// F0 = 0.01, G1 = G2 = 1, step 1e-4 s, s(0) = 0.4, ṡ(0) = 1, t0 = 0.1 s).
#include "robosmc/control/suboptimal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;

// ---- condition (13) ----------------------------------------------------------------------------

TEST(SuboptimalCondition, BoundIsEquation13) {
  // G1 = G2 = 1, α* = 0.9: max(F0/0.9, 4F0/2.1) = 1.905 F0 (NOTES.md §3)
  EXPECT_TRUE(near(suboptimal_u_max_bound(0.9, 1.0, 1.0, 1.0), 4.0 / 2.1, {1e-15}));
  EXPECT_TRUE(near(suboptimal_u_max_bound(0.5, 1.0, 1.0, 1.0), 2.0, {1e-15}));
  EXPECT_FALSE(check_suboptimal_condition(0.9, 1.91, 1.0, 1.0, 1.0));
}

TEST(SuboptimalCondition, ErrorsNameTheValueAndTheRule) {
  auto expect_error = [](MaybeError err, const std::string& part) {
    ASSERT_TRUE(err) << "expected an error containing " << part;
    EXPECT_NE(err->message.find(part), std::string::npos) << err->message;
  };
  expect_error(check_suboptimal_condition(0.0, 10.0, 1.0, 1.0, 1.0, "[0]"), "alpha_star[0] = 0");
  expect_error(check_suboptimal_condition(1.2, 10.0, 1.0, 1.0, 1.0), "alpha_star = 1.2");
  // G2 = 4 G1: α* must be < 3 G1/G2 = 0.75
  expect_error(check_suboptimal_condition(0.9, 100.0, 1.0, 1.0, 4.0), "3 g1/g2 = 0.75");
  expect_error(check_suboptimal_condition(0.9, 1.9, 1.0, 1.0, 1.0, "[2]"), "u_max[2] = 1.9");
  expect_error(check_suboptimal_condition(0.9, 1.9, 1.0, 1.0, 1.0), "1.90476");
  expect_error(check_suboptimal_condition(0.9, 10.0, 1.0, 2.0, 1.0), "g1 = 2");
  // the controller's parameters: Table I's U_max,1 = 630 with F0 = 400 violates (13) (762)
  SuboptimalParams p = SuboptimalParams::table_one();
  EXPECT_FALSE(p.validate(3));
  p.perturbation_bound = Vector{{400.0, 0.0, 0.0}};
  expect_error(p.validate(3), "u_max[0] = 630");
  p = SuboptimalParams::table_one();
  p.alpha_star[1] = 1.5;
  expect_error(p.validate(3), "alpha_star[1] = 1.5");
}

// ---- the transient function --------------------------------------------------------------------

TEST(TransientFunction, MatchesItsBoundaryConditionsAndSecondDerivativeBound) {
  TransientFunction phi;
  const double s0 = 0.5, sdot0 = -1.3, t0 = 0.1, tf = 2.0, T = tf - t0;
  phi.design(s0, sdot0, t0, tf);
  EXPECT_TRUE(near(phi.c0(), s0 / (T * T), {1e-15}));
  EXPECT_TRUE(near(phi.c1(), sdot0 / (T * T) + 2 * s0 / (T * T * T), {1e-15}));
  EXPECT_TRUE(near(phi.value(t0), s0, {1e-14}));
  EXPECT_TRUE(near(phi.derivative(t0), sdot0, {1e-14}));
  EXPECT_TRUE(near(phi.value(tf), 0.0, {1e-15}));
  EXPECT_TRUE(near(phi.derivative(tf), 0.0, {1e-15}));
  EXPECT_EQ(phi.value(tf + 0.1), 0.0);
  // derivatives against central differences
  const double d = 1e-5;
  for (double t = t0 + 0.05; t < tf - 0.05; t += 0.17) {
    EXPECT_TRUE(near(phi.derivative(t), (phi.value(t + d) - phi.value(t - d)) / (2 * d), {1e-8}));
    EXPECT_TRUE(near(phi.second_derivative(t),
                     (phi.derivative(t + d) - phi.derivative(t - d)) / (2 * d), {1e-7}));
  }
  // NOTES.md §3: max|φ̈| = max(|6s/T² + 4ṡ/T|, |6s/T² + 2ṡ/T|)
  const double expected = std::max(std::abs(6 * s0 / (T * T) + 4 * sdot0 / T),
                                   std::abs(6 * s0 / (T * T) + 2 * sdot0 / T));
  EXPECT_TRUE(near(phi.max_abs_second_derivative(), expected, {1e-12}));
}

TEST(LevantFirstOrder, StandardGainsAreOnePointFiveAndOnePointOne) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the gains are compared exactly with the double literals 1.5 and 1.1");
  // (21)–(22): ż0 = −1.5 L^½ |σ|^½ sgn σ + z1, ż1 = −1.1 L sgn σ. The differentiator lists the
  // coefficients from the sign term up: (λ_0, λ_1) = (1.1, 1.5).
  LevantDifferentiator d;
  LevantParams p;
  p.order = 1;
  ASSERT_FALSE(d.configure(p));
  ASSERT_EQ(d.lambda().size(), 2u);
  EXPECT_DOUBLE_EQ(d.lambda()[0], 1.1);
  EXPECT_DOUBLE_EQ(d.lambda()[1], 1.5);
}

// ---- the perturbed double integrator of Fig. 2 -------------------------------------------------

constexpr double kF0 = 0.01, kStep = 1e-4, kT0 = 0.1, kTf = 2.0, kEnd = 3.0;

struct Fig2Options {
  bool integral = true;
  double u_max = 10.0;  // stand-in: the paper does not give Fig. 2's U_max
  PeakDetection peak = PeakDetection::derivative_sign;
  double dead_band = 0.0;
  bool measured_rate = true;  // ṡ known (Remark 2's "if s were measurable"), else differentiator
};

struct Fig2Run {
  double s_t0 = 0.0, sdot_t0 = 0.0, sdot_t0_error = 0.0;
  double max_abs_sigma = 0.0;  // over [t0, end]
  double s_at_tf = 0.0, max_abs_s_after_tf = 0.0;
  std::vector<double> extrema;  // the latched ξ_max sequence
  TransientFunction phi;
};

double perturbation(double t) { return kF0 * std::sin(10.0 * t); }  // |F| <= F0

Fig2Run run_fig2(const Fig2Options& o) {
  SuboptimalAlgorithm algorithm;
  SuboptimalAlgorithmParams ap;
  ap.alpha_star = 0.9;
  ap.u_max = o.u_max;
  ap.peak_detection = o.peak;
  ap.dead_band = o.dead_band;
  EXPECT_FALSE(algorithm.configure(ap));
  LevantDifferentiator diff;
  LevantParams dp;
  dp.order = 1;
  dp.lipschitz = kF0 + o.u_max + 3.0;  // L >= sup|s̈| (the 3 covers |φ̈| of this case)
  dp.sample_time = kStep;
  EXPECT_FALSE(diff.configure(dp));

  Fig2Run run;
  double s = 0.4, sdot = 1.0, w = 0.0;
  diff.reset(s);
  bool started = false;
  long last_latch = -10;
  const long steps = std::lround(kEnd / kStep);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * kStep;
    if (k > 0) (void)diff.update(s);
    const double rate = o.measured_rate ? sdot : diff.z(1);
    if (!started && t >= kT0 - 0.5 * kStep) {
      started = true;
      run.s_t0 = s;
      run.sdot_t0 = rate;
      run.sdot_t0_error = rate - sdot;
      run.phi.design(o.integral ? s : 0.0, o.integral ? rate : 0.0, t, kTf);
      algorithm.reset(s - run.phi.value(t));
    }
    if (started) {
      const double sigma = s - run.phi.value(t);
      run.max_abs_sigma = std::max(run.max_abs_sigma, std::abs(sigma));
      w = algorithm.update(sigma, rate - run.phi.derivative(t));
      if (algorithm.latched()) {
        // a peak can be latched on two neighbouring samples (ξ2 ≈ 0 there): one extremum
        if (!run.extrema.empty() && k - last_latch <= 2) run.extrema.back() = algorithm.xi_max();
        else run.extrema.push_back(algorithm.xi_max());
        last_latch = k;
      }
      if (std::abs(t - kTf) < 0.5 * kStep) run.s_at_tf = s;
      if (t > kTf) run.max_abs_s_after_tf = std::max(run.max_abs_s_after_tf, std::abs(s));
    }
    // s̈ = F + w (G1 = G2 = 1), w held over the step, F at the midpoint
    const double a = perturbation(t + 0.5 * kStep) + w;
    s += sdot * kStep + 0.5 * a * kStep * kStep;
    sdot += a * kStep;
  }
  return run;
}

// A sampled relay of amplitude U keeps a 2-sliding mode to |Σ| = O(U h²) (Levant 1993); the
// constant 10 covers the peak-detection delay of one sample on each side.
double sliding_band(double u_max) { return 10.0 * u_max * kStep * kStep; }

TEST(Fig2, IssosmHoldsSigmaAtZeroFromT0AndSReachesZeroByTf) {
  const Fig2Run run = run_fig2({});
  // (13) with F0 + max|φ̈| holds for U_max = 10 (max|φ̈| ≈ 2.9 here)
  EXPECT_FALSE(check_issosm_condition(0.9, 10.0, kF0, 1.0, 1.0, run.phi));
  EXPECT_LT(run.max_abs_sigma, sliding_band(10.0));
  EXPECT_LT(std::abs(run.s_at_tf), sliding_band(10.0));
  EXPECT_LT(run.max_abs_s_after_tf, sliding_band(10.0));
  EXPECT_GT(run.s_t0, 0.4);  // s drifted from 0.4 for 0.1 s before t0: φ really carries it
}

TEST(Fig2, SampleDifferencePeaksWithDeadBandGiveTheSameSlidingMode) {
  Fig2Options o;
  o.peak = PeakDetection::sample_difference;
  o.dead_band = 1e-9;
  const Fig2Run run = run_fig2(o);
  EXPECT_LT(run.max_abs_sigma, sliding_band(10.0));
  EXPECT_LT(run.max_abs_s_after_tf, sliding_band(10.0));
}

TEST(Fig2, DifferentiatorRateAtT0MovesSigmaByItsErrorOnly) {
  Fig2Options o;
  o.measured_rate = false;
  const Fig2Run run = run_fig2(o);
  // φ̇(t0) is the estimate of ṡ(t0), so an error δ in it is a true Σ̇(t0) = −δ, and a relay of authority α*U − F0 − max|φ̈| stops it within δ²/(2(α*U − F̄))
  const double delta = std::abs(run.sdot_t0_error);
  const double authority = 0.9 * 10.0 - kF0 - run.phi.max_abs_second_derivative();
  EXPECT_LT(delta, 0.05);  // the differentiator converged by t0 = 0.1 s
  EXPECT_LT(run.max_abs_sigma, delta * delta / (2 * authority) + sliding_band(10.0));
  EXPECT_LT(run.max_abs_s_after_tf, sliding_band(10.0) + 1e-6);
}

TEST(Fig2, UMaxMeetingTheBoundForF0AloneIsNotEnoughWithPhi) {
  // U_max = 1 > 1.905 F0 satisfies (13) as printed, but not with F0 + max|φ̈| (NOTES.md §3)
  Fig2Options o;
  o.u_max = 1.0;
  const Fig2Run run = run_fig2(o);
  EXPECT_FALSE(check_suboptimal_condition(0.9, 1.0, kF0, 1.0, 1.0));
  EXPECT_TRUE(check_issosm_condition(0.9, 1.0, kF0, 1.0, 1.0, run.phi));
  EXPECT_GT(run.max_abs_sigma, 1000.0 * sliding_band(1.0));  // Σ is not held at 0
}

TEST(Fig2, SsosmExtremaContract) {
  // SSOSM: ξ1 = s from (0.4, 1), |ξ_max,k+1| < |ξ_max,k| (23) down to the sampling floor
  for (PeakDetection peak : {PeakDetection::derivative_sign, PeakDetection::sample_difference}) {
    Fig2Options o;
    o.integral = false;
    o.u_max = 10.0;  // (13) for F0 = 0.01: 10 > 0.019
    o.peak = peak;
    const Fig2Run run = run_fig2(o);
    ASSERT_GE(run.extrema.size(), 4u);
    int checked = 0;
    for (size_t k = 0; k + 1 < run.extrema.size(); ++k) {
      if (std::abs(run.extrema[k]) < 100.0 * sliding_band(10.0)) break;
      EXPECT_LT(std::abs(run.extrema[k + 1]), std::abs(run.extrema[k])) << "k = " << k;
      ++checked;
    }
    EXPECT_GE(checked, 3);
    EXPECT_LT(run.max_abs_s_after_tf, 100.0 * sliding_band(10.0));  // converged by t_f
  }
}

}  // namespace
}  // namespace robosmc
