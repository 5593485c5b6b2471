// The super-twisting controller: the gain condition against a brute-force Lyapunov search, the
// implicit step against its defining inclusion, and the discrete-time closed loop ṡ = w + ρ:
// finite-step convergence of the implicit form under a constant ρ, O(h²) under a Lipschitz one.
#include "robosmc/control/super_twisting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "support/sim_fixtures.hpp"
#include "support/sliding_loop.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::max_abs;
using test::near;
using D = SwitchingDiscretization;

// ---- the gain condition -------------------------------------------------------------------------

// Is there P = [[1, p], [p, q]] > 0 with A_θᵀP + P A_θ < 0 for θ = ±1 (L = 1)? A grid search.
bool quadratic_certificate_found(double k1, double k2) {
  auto negative_definite = [](double a, double b, double d) {
    return a < 0.0 && a * d - b * b > 0.0;
  };
  for (int i = 0; i <= 400; ++i) {
    const double p = -4.0 + 8.0 * i / 400.0;
    for (int j = 0; j <= 400; ++j) {
      const double q = std::pow(10.0, -2.0 + 4.0 * j / 400.0);
      if (q - p * p <= 0.0) continue;
      bool ok = true;
      for (double theta : {-1.0, 1.0}) {
        // A = [[-k1/2, 1/2], [-(k2 - θ), 0]]; Q = AᵀP + PA
        const double a11 = -0.5 * k1, a12 = 0.5, a21 = -(k2 - theta);
        const double q11 = 2.0 * (a11 + a21 * p);
        const double q12 = a12 + a11 * p + a21 * q;  // (PA)_12 + (PA)_21
        const double q22 = 2.0 * a12 * p;
        ok = ok && negative_definite(q11, q12, q22);
      }
      if (ok) return true;
    }
  }
  return false;
}

TEST(SuperTwistingGains, ClosedFormAgreesWithALyapunovSearch) {
  int passing = 0, failing = 0;
  for (double c1 : {0.8, 1.2, 1.5, 1.8, 2.2, 3.0}) {
    const double bound = super_twisting_k2_bound(c1, 1.0);
    for (double factor : {0.85, 0.95, 1.1, 1.3, 2.0}) {
      const double c2 = std::max(bound * factor, 0.5);
      SCOPED_TRACE("k1 = " + std::to_string(c1) + ", k2 = " + std::to_string(c2));
      const bool admitted = !check_super_twisting_gains(c1, c2, 1.0, 0);
      EXPECT_EQ(admitted, c2 > bound);
      if (admitted && c2 > 1.1 * bound) {
        EXPECT_TRUE(quadratic_certificate_found(c1, c2));  // a P exists: the grid finds one
        ++passing;
      } else if (!admitted) {
        EXPECT_FALSE(quadratic_certificate_found(c1, c2));  // no P exists at all
        ++failing;
      }
    }
  }
  EXPECT_GT(passing, 10);
  EXPECT_GT(failing, 5);
}

TEST(SuperTwistingGains, DefaultRulePassesLevantsPairDoesNot) {
  for (double L : {1e-2, 1.0, 37.0, 1e4}) {
    EXPECT_FALSE(check_super_twisting_gains(2.0 * std::sqrt(L), 1.1 * L, L, 0));
    // k1 = 1.5 √L needs k2 > (2.25/8 + 2/2.25) L = 1.1701 L
    EXPECT_TRUE(near(super_twisting_k2_bound(1.5 * std::sqrt(L), L), (2.25 / 8 + 2 / 2.25) * L,
                     {0.0, 1e-14}));
  }
  const auto err = check_super_twisting_gains(15.0, 110.0, 100.0, 2);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("k2[2] = 110 must be > 117.013888889 with k1[2] = 15, L[2] = 100"),
            std::string::npos)
      << err->message;
  EXPECT_NE(err->message.find("Moreno & Osorio 2012"), std::string::npos);
}

TEST(SuperTwistingGains, ValidationNamesValueIndexAndRule) {
  SuperTwistingParams p = SuperTwistingParams::defaults(2);
  EXPECT_FALSE(p.validate(2));
  p.L[1] = 0.0;
  ASSERT_TRUE(p.validate(2));
  EXPECT_EQ(p.validate(2)->message, "L[1] = 0 must be > 0 and finite");
  p = SuperTwistingParams::defaults(2);
  p.k1 = Vector{{20.0, -1.0}};
  EXPECT_EQ(p.validate(2)->message, "k1[1] = -1 must be > 0 and finite");
  p.k1 = Vector{{20.0}};
  EXPECT_EQ(p.validate(2)->message, "k1 has 1 values, expected 2");
  p = SuperTwistingParams::defaults(2);
  p.k2 = Vector{{110.0, 100.0}};  // k2 = L with k1 = 2√L: the bound is k2 > L
  EXPECT_NE(p.validate(2)->message.find("k2[1] = 100 must be > 100"), std::string::npos);
  SuperTwistingController c;
  EXPECT_TRUE(c.configure(SuperTwistingParams::defaults(1), nullptr));
}

// ---- one step -----------------------------------------------------------------------------------

TEST(SuperTwistingStep, ExplicitIsLevantsEulerStep) {
  double v = 0.3;
  const double w = super_twisting_step(D::explicit_euler, -0.04, 99.0, 5.0, 7.0, 1e-3, v);
  EXPECT_TRUE(near(w, 5.0 * 0.2 + 0.3, {1e-15, 0.0}));
  EXPECT_TRUE(near(v, 0.3 + 7e-3, {1e-15, 0.0}));
}

// s̃ = p − h(k1 √|s̃| + h k2) σ with σ ∈ Sign(s̃), and w = −k1 √|s̃| σ + v_{k+1}
TEST(SuperTwistingStep, ImplicitSolvesItsInclusion) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double h = std::pow(10.0, -4.0 + 2.0 * (u(rng) + 1.0) / 2.0);
    const double k1 = 20.0 * (1.5 + u(rng)), k2 = 100.0 * (1.5 + u(rng));
    const double s = std::pow(10.0, 3.0 * u(rng) - 3.0) * u(rng), rho = 10.0 * u(rng);
    double v = u(rng);
    const double v0 = v, p = s + h * (v0 + rho);
    const double w = super_twisting_step(D::implicit_euler, s, rho, k1, k2, h, v);
    const double sigma = (v0 - v) / (h * k2);
    const double s_next = s + h * (w + rho);  // the predicted s_{k+1}, to rounding
    const double tol = 1e-13 * (std::abs(p) + std::abs(s) + h * std::abs(v0 + rho)) + 1e-18;
    ASSERT_LE(std::abs(sigma), 1.0 + 1e-12);
    if (std::abs(s_next) <= tol) {  // in the layer: Sign(0) absorbs p = h² k2 σ
      EXPECT_TRUE(near(p, h * h * k2 * sigma, {tol, 1e-12}));
    } else {
      EXPECT_TRUE(near(sigma, s_next > 0.0 ? 1.0 : -1.0, {1e-12, 0.0}));
      EXPECT_TRUE(near(s_next, p - h * (k1 * std::sqrt(std::abs(s_next)) + h * k2) * sigma,
                       {tol + h * k1 * std::sqrt(tol), 0.0}));
    }
  }
}

// ---- the discrete closed loop ṡ = w + ρ -------------------------------------------------------

// the discrete loop ṡ = w + ρ (support/sliding_loop.hpp) around a super-twisting controller
std::vector<double> closed_loop(D d, double h, double L, int steps, double s0,
                                const test::PerturbationMean& rho_mean,
                                std::vector<double>* v = nullptr) {
  SuperTwistingParams p = SuperTwistingParams::defaults(1);
  p.L = Vector::Constant(1, L);
  p.discretization = d;
  p.sample_time = h;
  SuperTwistingController c;
  EXPECT_FALSE(c.configure(p, test::rod()));
  return test::sliding_loop(c, p.Lambda, h, steps, s0, rho_mean, [&](int) {
    if (v) v->push_back(c.v()[0]);
  });
}

TEST(SuperTwistingLoop, ImplicitReachesZeroInFinitelyManyStepsUnderAConstantPerturbation) {
  const double h = 1e-3, L = 100.0, rho = 7.0;
  for (double s0 : {-2.0, 0.05, 1.0}) {
    SCOPED_TRACE("s0 = " + std::to_string(s0));
    std::vector<double> v;
    const auto s = closed_loop(
        D::implicit_euler, h, L, 2000, s0, [rho](double, double) { return rho; }, &v);
    std::size_t first_zero = s.size();
    for (std::size_t k = 0; k < s.size(); ++k)
      if (max_abs(s, k) <= 1e-13) {
        first_zero = k;
        break;
      }
    ASSERT_LT(first_zero, s.size()) << "s never settled at 0 (last " << s.back() << ")";
    EXPECT_LT(first_zero, 1000u);
    EXPECT_TRUE(near(v.back(), -rho, {1e-9, 0.0}));  // the perturbation only shifts v
  }
  // the explicit form under the same perturbation keeps switching: s never settles at 0
  const auto s =
      closed_loop(D::explicit_euler, h, L, 2000, 1.0, [rho](double, double) { return rho; });
  EXPECT_GT(max_abs(s, 1500), 1e-9);
}

// ρ = A sin ωt with A ω = L/2: the late sup|s| shrinks as h² for both forms
TEST(SuperTwistingLoop, SlidingAccuracyIsSecondOrderInTheStep) {
  const double L = 100.0, A = 5.0, omega = 10.0;
  const auto rho_mean = test::sine_mean(A, omega);
  for (D d : {D::implicit_euler, D::explicit_euler}) {
    std::vector<double> sup;
    for (double h : {2e-3, 1e-3, 5e-4}) {
      const int steps = static_cast<int>(std::lround(4.0 / h));
      const auto s = closed_loop(d, h, L, steps, 0.5, rho_mean);
      sup.push_back(max_abs(s, s.size() / 2));
    }
    SCOPED_TRACE(d == D::implicit_euler ? "implicit" : "explicit");
    for (std::size_t i = 1; i < sup.size(); ++i) {
      const double order = std::log2(sup[i - 1] / sup[i]);
      EXPECT_GT(order, 1.7) << sup[i - 1] << " -> " << sup[i];
      EXPECT_LT(order, 2.3) << sup[i - 1] << " -> " << sup[i];
    }
    EXPECT_LT(sup.back(), 10.0 * L * 5e-4 * 5e-4);  // s = O(L h²)
  }
}

// ---- on the arm ---------------------------------------------------------------------------------

struct ArmRun {
  double sup_s = 0.0;  ///< max over joints and t >= 1 s of |s_i|
  double tv = 0.0;     ///< total variation of τ over the run, summed over joints [N·m]
};

// scenarios/basics/planar2_super_twisting.yaml (no sensor noise) at sample time h
ArmRun arm_run(const std::string& controller, double h) {
  app::LoadOptions options;
  options.overrides = {"sample_time=" + std::to_string(h)};
  options.controllers = {controller};
  app::Scenario sc = app::load_scenario(
      ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_super_twisting.yaml", app::registry(), options);
  const RunResult res = sc.simulator.run(*sc.controllers[0].controller);
  EXPECT_EQ(res.status, RunStatus::ok);
  const Matrix& d = res.log.data;
  ArmRun out;
  for (const char* joint : {"1", "2"}) {
    const Eigen::Index s = test::log_column(res.log, std::string("s_") + joint);
    const Eigen::Index tau = test::log_column(res.log, std::string("tau_") + joint);
    for (Eigen::Index k = 1; k < d.rows(); ++k) {
      if (d(k, 0) >= 1.0) out.sup_s = std::max(out.sup_s, std::abs(d(k, s)));
      out.tv += std::abs(d(k, tau) - d(k - 1, tau));
    }
  }
  return out;
}

// Through the sampled plant (ZOH, RK4, the feed-forward held over the sample): s stays O(h²)
// with the implicit step, and the explicit step's torque variation is mostly its chattering
TEST(SuperTwistingArm, ImplicitIsSecondOrderAndDoesNotChatter) {
  const ArmRun coarse = arm_run("sta_implicit", 1e-3), fine = arm_run("sta_implicit", 5e-4);
  const double order = std::log2(coarse.sup_s / fine.sup_s);
  EXPECT_GT(order, 1.7) << coarse.sup_s << " -> " << fine.sup_s;
  EXPECT_LT(order, 2.3) << coarse.sup_s << " -> " << fine.sup_s;
  const ArmRun explicit_ = arm_run("sta_explicit", 1e-3);
  EXPECT_LT(coarse.tv, 0.25 * explicit_.tv) << coarse.tv << " vs " << explicit_.tv;
}

}  // namespace
}  // namespace robosmc
