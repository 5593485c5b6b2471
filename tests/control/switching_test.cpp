// One controller, then another (control/switching.hpp): bit for bit the first before the switch
// and a take_over() of the second after it, a switch on request, no allocation across the
// switch, refused set-ups; and the bundled scenario: with the blend the torque does not jump at
// the switch, without it it does (the run's log).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "app/papers/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/switching.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/sim_fixtures.hpp"

namespace robosmc {
namespace {

constexpr double kH = 1e-3;

std::unique_ptr<Controller> make_pd() {
  auto c = std::make_unique<PdController>();
  EXPECT_FALSE(c->configure(PdParams::defaults(2)));
  return c;
}
std::unique_ptr<Controller> make_ct() {
  auto c = std::make_unique<ComputedTorqueController>();
  EXPECT_FALSE(c->configure(ComputedTorqueParams::defaults(2),
                            std::make_unique<PlanarArm>(PlanarArmParams::uniform(2, 1.0, 2.0))));
  return c;
}

// a fixed sequence of inputs: the state drifts, the reference is a sine
void input(int k, JointState& x, Reference& r) {
  const double t = k * kH;
  x.q = Vector{{0.1 + 0.2 * t, -0.3 * t}};
  x.qdot = Vector{{0.2, -0.3}};
  r.q = Vector{{0.5 * std::sin(t), 0.2 * std::cos(t)}};
  r.qdot = Vector{{0.5 * std::cos(t), -0.2 * std::sin(t)}};
  r.qddot = Vector{{-0.5 * std::sin(t), -0.2 * std::cos(t)}};
  r.qdddot = Vector{{-0.5 * std::cos(t), 0.2 * std::sin(t)}};
}

TEST(Switching, IsTheFirstBeforeAndATakeOverOfTheSecondAfter) {
  SwitchingController sw;
  ASSERT_FALSE(sw.configure(make_pd(), make_ct(), {.at = 0.05, .blend_time = 0.02, .sample_time = kH}));
  auto first = make_pd(), then = make_ct();
  JointState x(2);
  Reference r(2);
  Vector tau(2), expected(2);
  sw.reset(x, 0.0);
  first->reset(x, 0.0);
  for (int k = 0; k < 100; ++k) {
    input(k, x, r);
    if (k == 50) {
      EXPECT_FALSE(sw.switched());
      EXPECT_FALSE(then->take_over(x, k * kH, expected, 0.02));  // computed torque: no integrator
    }
    const Status a = sw.update({k * kH, x, r}, tau);
    const Status b = (k < 50 ? *first : *then).update({k * kH, x, r}, expected);
    ASSERT_EQ(a, b) << k;
    ASSERT_EQ(tau, expected) << "sample " << k;
  }
  EXPECT_TRUE(sw.switched());
  EXPECT_DOUBLE_EQ(sw.switch_time(), 0.05);
  EXPECT_FALSE(sw.seeded());
  // the signals: switched, then the first's and the second's (neither has any)
  ASSERT_EQ(sw.signal_names().size(), 1u);
  Vector sig(1);
  sw.signals(sig);
  EXPECT_EQ(sig[0], 1.0);
  // reset() starts with the first again
  sw.reset(x, 0.0);
  EXPECT_FALSE(sw.switched());
  EXPECT_TRUE(std::isnan(sw.switch_time()));
}

TEST(Switching, OnRequestAtTheNextSampleWithoutAllocating) {
  SwitchingController sw;
  ASSERT_FALSE(sw.configure(make_pd(), make_ct(), {.sample_time = kH}));  // at = inf
  JointState x(2);
  Reference r(2);
  Vector tau(2);
  sw.reset(x, 0.0);
  for (int k = 0; k < 200; ++k) {
    input(k, x, r);  // (allocates: outside the scope)
    test::AllocationScope scope;
    if (k == 120) sw.request_switch();
    ASSERT_EQ(sw.update({k * kH, x, r}, tau), Status::ok);
    ASSERT_EQ(scope.count(), 0u) << "sample " << k;
    ASSERT_EQ(sw.switched(), k >= 120) << k;
  }
  EXPECT_DOUBLE_EQ(sw.switch_time(), 0.12);
}

TEST(Switching, RefusedSetUpsNameTheProblem) {
  auto message = [](std::unique_ptr<Controller> a, std::unique_ptr<Controller> b,
                    SwitchingParams p) {
    SwitchingController sw;
    auto err = sw.configure(std::move(a), std::move(b), p);
    return err ? err->message : std::string();
  };
  auto pd3 = std::make_unique<PdController>();
  ASSERT_FALSE(pd3->configure(PdParams::defaults(3)));
  EXPECT_NE(message(make_pd(), std::move(pd3), {}).find("first has 2 joints, then has 3"),
            std::string::npos);
  EXPECT_NE(message(make_pd(), std::make_unique<PdController>(), {}).find("then:"),
            std::string::npos);
  EXPECT_NE(message(make_pd(), make_ct(), {.at = std::nan("")}).find("at must not be NaN"),
            std::string::npos);
  EXPECT_NE(message(make_pd(), make_ct(), {.at = 1.0, .blend_time = -1.0}).find("blend_time"),
            std::string::npos);
}

// the largest |Δτ| between two samples over rows [a, b) of a run's log
double largest_step(const RunLog& log, Eigen::Index col, Eigen::Index a, Eigen::Index b) {
  double m = 0.0;
  for (Eigen::Index k = a; k < b; ++k)
    m = std::max(m, std::abs(log.data(k, col) - log.data(k - 1, col)));
  return m;
}

TEST(Switching, TheBundledScenarioSwitchesWithoutAJumpOnlyWithTheBlend) {
  app::Scenario sc = app::load_scenario(
      ROBOSMC_SOURCE_DIR "/scenarios/basics/siso_axis_pd_then_ffotsmc_spo.yaml", app::registry());
  ASSERT_EQ(sc.controllers.size(), 4u);
  double jump[2], normal[2];
  for (int i = 0; i < 2; ++i) {
    const RunResult run = sc.simulator.run(*sc.controllers[i].controller);
    ASSERT_EQ(run.status, RunStatus::ok) << run.message;
    const Eigen::Index tau = test::log_column(run.log, "tau_1");
    const Eigen::Index switched = test::log_column(run.log, "switched");
    Eigen::Index k_switch = 0;
    while (run.log.data(k_switch, switched) == 0.0) ++k_switch;
    EXPECT_NEAR(run.log.data(k_switch, test::log_column(run.log, "t")), 1.0, 1e-9);
    normal[i] = largest_step(run.log, tau, k_switch - 100, k_switch);
    jump[i] = std::abs(run.log.data(k_switch, tau) - run.log.data(k_switch - 1, tau));
    std::printf("%s: PD's largest change per sample %.3g N m, at the switch %.3g N m\n",
                sc.controllers[i].name.c_str(), normal[i], jump[i]);
    EXPECT_LT(run.metrics.max_abs.maxCoeff(), 0.01);
  }
  EXPECT_LE(jump[0], normal[0]);         // blended: within one sample's normal change
  EXPECT_GT(jump[1], 10.0 * normal[1]);  // unblended: the cold start's jump
}

}  // namespace
}  // namespace robosmc
