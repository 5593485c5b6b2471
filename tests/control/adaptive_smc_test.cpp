// Adaptive-gain first-order SMC (Plestan et al. 2010): first_order_smc with K = K0 at the first
// sample, the adaptation step by hand, and in the loop ṡ = w + ρ: the gain stops growing and
// stays bounded under a bounded perturbation and grows when it steps up; validation.
#include "robosmc/control/adaptive_smc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "robosmc/control/first_order_smc.hpp"
#include "robosmc/model/edda.hpp"
#include "support/sim_fixtures.hpp"
#include "support/sliding_loop.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

TEST(AdaptiveSmc, FirstSampleIsFirstOrderSmcAndTheGainAdapts) {
  AdaptiveSmcParams p;
  p.Lambda = 5.0;
  p.K0 = 3.0;
  AdaptiveSmcController ad;
  FirstOrderSmcController fo;
  ASSERT_FALSE(ad.configure(p, std::make_unique<EddaModel>()));
  ASSERT_FALSE(fo.configure({p.Lambda, p.K0}, std::make_unique<EddaModel>()));
  JointState x(2);
  x.q = Vector{{0.1, -0.2}};
  x.qdot = Vector{{0.3, 0.0}};
  Reference r(2);
  r.qdot = Vector{{0.0, 1.0}};
  r.qddot = Vector{{2.0, -1.0}};
  Vector tau_ad(2), tau_fo(2);
  ad.reset(x, 0.0);
  fo.reset(x, 0.0);
  ASSERT_EQ(ad.update({0.0, x, r}, tau_ad), Status::ok);
  ASSERT_EQ(fo.update({0.0, x, r}, tau_fo), Status::ok);
  EXPECT_TRUE(near(tau_ad, tau_fo, {1e-12, 0.0}));
  // s = (0.8, −2), both outside ε: K̇_i = K̄ |s_i|
  ASSERT_EQ(ad.update({1e-3, x, r}, tau_ad), Status::ok);
  EXPECT_TRUE(near(ad.gain(), Vector{{3.0 + 1e-3 * p.Kbar * 0.8, 3.0 + 1e-3 * p.Kbar * 2.0}},
                   {1e-12, 0.0}));
}

// ρ = A sin 10t, A = 5 for t < 20 s, then 20, in the loop ṡ = −K sign(s) + ρ: per window of 1 s
// the largest K
std::vector<double> gain_peaks(double epsilon) {
  AdaptiveSmcParams p;
  p.epsilon = epsilon;
  AdaptiveSmcController c;
  EXPECT_FALSE(c.configure(p, test::rod()));
  const auto rho = [](double a, double b) {
    return test::sine_mean(a < 20.0 ? 5.0 : 20.0, 10.0)(a, b);
  };
  std::vector<double> peaks(40, 0.0);
  test::sliding_loop(c, p.Lambda, p.sample_time, 40000, 0.5, rho, [&](int k) {
    double& peak = peaks[static_cast<std::size_t>(k / 1000)];
    peak = std::max(peak, c.gain()[0]);
  });
  return peaks;
}

double peak_over(const std::vector<double>& peaks, int from, int to) {
  return *std::max_element(peaks.begin() + from, peaks.begin() + to);
}

// the band ε = 0.05 rad/s is wider than the sampled relay's swing h K (<= 0.03 for K <= 30); K
// follows |ρ| within each period (it does not keep the worst case), so "bounded" is about its
// peaks: no window's peak tops the earlier ones' by more than one sample's increase h K̄ |s|
TEST(AdaptiveSmc, GainStopsGrowingAndGrowsWhenThePerturbationStepsUp) {
  const auto peaks = gain_peaks(0.05);
  const double step = 1e-3 * AdaptiveSmcParams{}.Kbar;  // h K̄ |s| with |s| < 1
  for (int w = 2; w < 20; ++w) EXPECT_LE(peaks[w], peak_over(peaks, 1, w) + step) << "window " << w;
  for (int w = 22; w < 40; ++w)
    EXPECT_LE(peaks[w], peak_over(peaks, 21, w) + step) << "window " << w;
  // ρ ×4 at t = 20 s: the gain's peaks grow with it
  EXPECT_GT(peak_over(peaks, 21, 40), 2.0 * peak_over(peaks, 1, 20));
  EXPECT_GT(peak_over(peaks, 1, 20), 5.0);  // above |ρ|'s bound before the step
}

// Plestan et al.'s caveat, sampled: once the gain the perturbation needs (20) makes the relay's
// swing h K reach the band (ε = 0.01 < h·20), |s| never stays inside it and K runs away
TEST(AdaptiveSmc, GainRunsAwayWhenTheBandIsNarrowerThanTheSampledSwing) {
  const auto peaks = gain_peaks(0.01);
  EXPECT_GT(peaks[39], 100.0 * peaks[21]);
}

TEST(AdaptiveSmc, Validation) {
  AdaptiveSmcParams p;
  EXPECT_FALSE(p.validate());
  p.Kbar = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "Kbar = 0 must be > 0 and finite");
  p = {};
  p.epsilon = -0.1;
  EXPECT_EQ(p.validate()->message, "epsilon = -0.1 must be > 0 and finite");
  p = {};
  p.K0 = 0.05;
  EXPECT_EQ(p.validate()->message, "K0 = 0.05 must be >= mu = 0.1 and finite");
  AdaptiveSmcController c;
  EXPECT_TRUE(c.configure({}, nullptr));
}

}  // namespace
}  // namespace robosmc
