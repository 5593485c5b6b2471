// The adaptive-gain super-twisting controller (Shtessel, Taleb & Plestan 2012): the law by hand,
// validation, and the adaptation in the discrete loop ṡ = w + ρ: the gain stops growing and stays
// bounded under a bounded perturbation, and grows again when the perturbation steps up.
#include "robosmc/control/adaptive_super_twisting.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/sim_fixtures.hpp"
#include "support/sliding_loop.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

TEST(AdaptiveSuperTwisting, Validation) {
  AdaptiveSuperTwistingParams p;
  EXPECT_FALSE(p.validate());
  p.omega1 = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "omega1 = 0 must be > 0 and finite");
  p = {};
  p.eta = -1.0;
  EXPECT_EQ(p.validate()->message, "eta = -1 must be > 0 and finite");
  p = {};
  p.mu = 0.0;
  EXPECT_EQ(p.validate()->message, "mu = 0 must be > 0 and finite");
  p = {};
  p.alpha0 = 0.001;
  EXPECT_EQ(p.validate()->message, "alpha0 = 0.001 must be >= alpha_min = 0.01 and finite");
  AdaptiveSuperTwistingController c;
  EXPECT_TRUE(c.configure({}, nullptr));
}

// w = −α|s|^½ sign s + v with α = alpha0 and β = 2εα + λ + 4ε² at the first sample
TEST(AdaptiveSuperTwisting, FirstSampleByHand) {
  AdaptiveSuperTwistingParams p;
  p.alpha0 = 3.0;
  p.epsilon = 0.5;
  p.lambda = 2.0;
  p.discretization = SwitchingDiscretization::explicit_euler;
  AdaptiveSuperTwistingController c;
  ASSERT_FALSE(c.configure(p, test::rod()));
  JointState x(1);
  x.qdot[0] = 0.04;  // s = 0.04 > μ
  Reference r(1);
  Vector tau(1);
  c.reset(x, 0.0);
  ASSERT_EQ(c.update({0.0, x, r}, tau), Status::ok);
  EXPECT_EQ(c.alpha()[0], 3.0);
  EXPECT_TRUE(near(c.beta()[0], 2.0 * 0.5 * 3.0 + 2.0 + 4.0 * 0.25, {1e-15, 0.0}));
  // τ = J(−Λ ė + w) with J = 1, w = −α √s + v_0 (v_0 = 0)
  EXPECT_TRUE(near(tau[0], -p.Lambda * 0.04 - 3.0 * 0.2, {1e-14, 0.0}));
  // |s| > μ: α grows by h ω1 √(γ1/2) for the next sample
  ASSERT_EQ(c.update({1e-3, x, r}, tau), Status::ok);
  EXPECT_TRUE(near(c.alpha()[0], 3.0 + 1e-3 * p.omega1 * std::sqrt(0.5 * p.gamma1), {1e-12, 0.0}));
}

// ρ = A sin 10t with A = 5 for t < 20 s, then 20: per window of 1 s the largest α
std::vector<double> alpha_peaks(SwitchingDiscretization d) {
  AdaptiveSuperTwistingParams p;
  p.discretization = d;
  AdaptiveSuperTwistingController c;
  EXPECT_FALSE(c.configure(p, test::rod()));
  const auto rho = [](double a, double b) {
    return test::sine_mean(a < 20.0 ? 5.0 : 20.0, 10.0)(a, b);
  };
  std::vector<double> peaks(40, 0.0);
  test::sliding_loop(c, p.Lambda, p.sample_time, 40000, 0.5, rho, [&](int k) {
    double& peak = peaks[static_cast<std::size_t>(k / 1000)];
    peak = std::max(peak, c.alpha()[0]);
  });
  return peaks;
}

// α settles into a cycle (it shrinks inside |s| <= μ until the loop leaves the boundary, then
// grows back), so "bounded" is about its peaks: after the first seconds no stretch of 10 s tops
// the stretch before it (to 1 %); when ρ steps up ×4, the peaks grow well past their old level
TEST(AdaptiveSuperTwisting, GainStopsGrowingAndGrowsWhenThePerturbationStepsUp) {
  for (auto d :
       {SwitchingDiscretization::implicit_euler, SwitchingDiscretization::explicit_euler}) {
    SCOPED_TRACE(d == SwitchingDiscretization::implicit_euler ? "implicit" : "explicit");
    const auto peaks = alpha_peaks(d);
    auto peak_over = [&peaks](int from, int to) {
      return *std::max_element(peaks.begin() + from, peaks.begin() + to);
    };
    EXPECT_LE(peak_over(10, 20), 1.01 * peak_over(2, 10));
    EXPECT_LE(peak_over(30, 40), 1.01 * peak_over(22, 30));
    EXPECT_GT(peak_over(20, 40), 2.0 * peak_over(2, 20));
  }
}

}  // namespace
}  // namespace robosmc
