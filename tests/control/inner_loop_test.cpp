// The inner loop tau = B(q) u + n_hat (Ferrara 2015, (33)): with the plant's own model the closed
// loop is q̈ = u − η with η = B⁻¹ F_s sgn(q̇) exactly (static friction left out of n_hat), (34).
#include "robosmc/control/inner_loop.hpp"

#include <gtest/gtest.h>

#include "robosmc/model/comau_smart3.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

// PD with zero gains and no feedforward is the bare inner loop: u = kp e with e set per test
InnerLoopPdParams unit_gain_params() {
  InnerLoopPdParams p;
  p.kp = Vector::Ones(3);
  p.kd = Vector::Zero(3);
  p.feedforward = false;
  return p;
}

TEST(InnerLoop, ClosedLoopAccelerationIsUMinusEta) {
  PlanarArm plant(comau_smart3_params());
  InnerLoopPdController c;
  ASSERT_FALSE(c.configure(unit_gain_params(), plant.clone()));
  JointState x(3);
  x.q = Vector{{0.3, -0.7, 1.1}};
  x.qdot = Vector{{0.5, -1.2, 0.0}};
  Reference r(3);
  r.q = x.q + Vector{{2.0, -3.0, 5.0}};  // u = e
  Vector tau(3), qddot(3);
  c.reset(x, 0.0);
  ASSERT_EQ(c.update({0.0, x, r}, tau), Status::ok);
  plant.forward_dynamics(x.q, x.qdot, tau, qddot);
  // η = B⁻¹ F_s sgn(q̇): the static friction the design neglects
  Matrix B(3, 3);
  plant.mass_matrix(x.q, B);
  const Vector fs_sgn{{10.0, -10.0, 0.0}};
  const Vector eta = B.llt().solve(fs_sgn);
  EXPECT_TRUE(near(qddot, Vector{{2.0, -3.0, 5.0}} - eta, {1e-10}));
  EXPECT_TRUE(near(c.acceleration_command(), Vector{{2.0, -3.0, 5.0}}, {1e-12}));

  // with F_s in n_hat the loop is exact: η = 0
  InnerLoopPdParams exact = unit_gain_params();
  exact.inner_loop.static_friction = true;
  InnerLoopPdController c2;
  ASSERT_FALSE(c2.configure(exact, plant.clone()));
  c2.reset(x, 0.0);
  ASSERT_EQ(c2.update({0.0, x, r}, tau), Status::ok);
  plant.forward_dynamics(x.q, x.qdot, tau, qddot);
  EXPECT_TRUE(near(qddot, Vector{{2.0, -3.0, 5.0}}, {1e-10}));
}

TEST(InnerLoop, ScaleMismatchesTheNonlinearTerms) {
  PlanarArm plant(comau_smart3_params());
  InnerLoopPdParams p = unit_gain_params();
  p.inner_loop.scale = 0.5;
  InnerLoopPdController c;
  ASSERT_FALSE(c.configure(p, plant.clone()));
  JointState x(3);
  x.q = Vector{{0.4, 0.2, -0.3}};
  x.qdot = Vector{{1.0, 2.0, -1.0}};
  Reference r(3);
  r.q = x.q;  // u = 0: τ = n_hat only
  Vector tau(3), h(3);
  c.reset(x, 0.0);
  ASSERT_EQ(c.update({0.0, x, r}, tau), Status::ok);
  plant.bias(x.q, x.qdot, h);
  const Vector fv_qdot{{10.0, 20.0, -3.0}};
  EXPECT_TRUE(near(tau, 0.5 * (h + fv_qdot), {1e-10}));
}

TEST(InnerLoop, RejectsMissingModelAndBadGains) {
  InnerLoopPdController c;
  EXPECT_TRUE(c.configure(unit_gain_params(), nullptr));
  InnerLoopPdParams p = unit_gain_params();
  p.kp[1] = -1.0;
  auto err = c.configure(p, std::make_unique<PlanarArm>(comau_smart3_params()));
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("kp[1]"), std::string::npos) << err->message;
}

}  // namespace
}  // namespace robosmc
