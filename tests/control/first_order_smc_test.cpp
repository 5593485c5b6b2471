// The textbook first-order SMC baseline: the law by hand, validation, and finite-time reaching.
#include "robosmc/control/first_order_smc.hpp"

#include <gtest/gtest.h>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/model/edda.hpp"
#include "support/sim_fixtures.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;

TEST(FirstOrderSmc, LawByHand) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the law by hand is evaluated in double and compared to 1e-15");
  FirstOrderSmcController c;
  FirstOrderSmcParams p;
  p.Lambda = 5.0;
  p.K = 3.0;
  ASSERT_FALSE(c.configure(p, std::make_unique<EddaModel>()));
  JointState x(2);
  x.q = Vector{{0.1, -0.2}};
  x.qdot = Vector{{0.3, 0.0}};
  Reference r(2);
  r.qdot = Vector{{0.0, 1.0}};  // ė = (0.3, −1)
  r.qddot = Vector{{2.0, -1.0}};
  c.reset(x, 0.0);
  Vector tau(2);
  ASSERT_EQ(c.update({0.0, x, r}, tau), Status::ok);
  EddaModel edda;
  Matrix M(2, 2);
  Vector h(2);
  edda.mass_matrix(x.q, M);
  edda.bias(x.q, x.qdot, h);
  const Vector ed{{0.3, -1.0}};
  const Vector s = ed + 5.0 * x.q;  // (0.8, −2)
  EXPECT_TRUE(near(c.s(), s, {1e-15, 0.0}));
  const Vector expected = M * (r.qddot - 5.0 * ed) + h - 3.0 * Vector{{1.0, -1.0}};
  EXPECT_TRUE(near(tau, expected, {1e-12, 0.0}));
}

TEST(FirstOrderSmc, Validation) {
  FirstOrderSmcParams p;
  p.K = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "K = 0 must be > 0 and finite");
  FirstOrderSmcController c;
  EXPECT_TRUE(c.configure({}, nullptr));
}

// experiment 1: K = 20 N·m exceeds |D| on this motion, so s leaves its initial value
// |s_1(0)| = |ė_1 + Λ e_1| = 10·1.785 for a sampling band (a few h K ‖M⁻¹‖ wide) and stays there,
// while the relay keeps switching
TEST(FirstOrderSmc, ReachesTheSurfaceAndChatters) {
  const std::string file =
      std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/galicki2015/experiment1.yaml";
  app::LoadOptions options;
  options.overrides = {"duration=3.0"};
  options.controllers = {"first_order_smc"};
  app::Scenario sc = app::load_scenario(file, app::registry(), options);
  const RunResult res = sc.simulator.run(*sc.controllers[0].controller);
  ASSERT_EQ(res.status, RunStatus::ok);
  ASSERT_TRUE(res.log.column("s_1") && res.log.column("tau_1"));
  const Eigen::Index s1 = test::log_column(res.log, "s_1"), tau1 = test::log_column(res.log, "tau_1");
  const Matrix& d = res.log.data;
  double late_s = 0.0, late_jump = 0.0;
  for (Eigen::Index k = d.rows() / 2; k < d.rows(); ++k) {
    late_s = std::max(late_s, std::abs(d(k, s1)));
    late_jump = std::max(late_jump, std::abs(d(k, tau1) - d(k - 1, tau1)));
  }
  EXPECT_LT(late_s, 1e-2 * std::abs(d(0, s1)));
  EXPECT_GT(late_jump, 20.0);  // the relay switches ±K: jumps of up to 2K = 40 N·m
}

}  // namespace
}  // namespace robosmc
