#include "robosmc/model/coupling_scaled.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "model/model_checks.hpp"
#include "model/mujoco_robots.hpp"
#include "support/alloc_counter.hpp"

namespace robosmc {
namespace {

using test::panda;

TEST(CouplingScaledModel, OneIsTheBaseModelBitForBit) {
  auto base = panda();
  CouplingScaledModel scaled(panda(), 1.0);
  std::mt19937 rng(test::test_seed());
  const Eigen::Index n = base->dof();
  Matrix Mb(n, n), Ms(n, n);
  Vector ab(n), as(n), hb(n), hs(n);
  for (int k = 0; k < 10; ++k) {
    const Vector q = test::random_configuration(rng, *base);
    const Vector qd = test::random_vector(rng, n, 2.0);
    const Vector tau = test::random_vector(rng, n, 20.0);
    base->mass_matrix(q, Mb);
    scaled.mass_matrix(q, Ms);
    EXPECT_EQ(Mb, Ms);
    base->bias(q, qd, hb);
    scaled.bias(q, qd, hs);
    EXPECT_EQ(hb, hs);
    base->forward_dynamics(q, qd, tau, ab);
    scaled.forward_dynamics(q, qd, tau, as);
    EXPECT_EQ(ab, as);
  }
  EXPECT_EQ(scaled.viscous_friction(), base->viscous_friction());
  EXPECT_EQ(scaled.torque_limit(), base->torque_limit());
  EXPECT_EQ(scaled.q_max(), base->q_max());
  EXPECT_TRUE(scaled.has_end_effector());
}

TEST(CouplingScaledModel, OffDiagonalScaledDiagonalKeptAndSpd) {
  auto base = panda();
  std::mt19937 rng(test::test_seed());
  const Eigen::Index n = base->dof();
  Matrix M(n, n), Mc(n, n);
  for (double c : {0.0, 0.25, 0.5, 0.75}) {
    CouplingScaledModel scaled(panda(), c);
    for (int k = 0; k < 5; ++k) {
      const Vector q = test::random_configuration(rng, *base);
      base->mass_matrix(q, M);
      scaled.mass_matrix(q, Mc);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
          EXPECT_DOUBLE_EQ(Mc(i, j), i == j ? M(i, j) : c * M(i, j)) << c << " " << i << j;
      test::expect_mass_matrix_spd(scaled, q);
    }
  }
}

TEST(CouplingScaledModel, ZeroCouplingATorqueOnOneJointAcceleratesOnlyThatJoint) {
  // q̈ = M_c⁻¹(τ − h − f): with c = 0, δτ on joint i changes q̈_i by δτ / M_ii and nothing else;
  // with c = 1 the Panda's joint 3 (coaxial with joint 1 at q2 = 0) answers a torque on joint 1
  auto base = panda();
  const Eigen::Index n = base->dof();
  const Vector q{{0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853}};  // the Wang scenario's home
  const Vector qd = Vector::Constant(n, 0.1);
  Vector tau = Vector::Zero(n), a0(n), a1(n);
  Matrix M(n, n);
  base->mass_matrix(q, M);
  for (double c : {0.0, 1.0}) {
    CouplingScaledModel model(panda(), c);
    model.forward_dynamics(q, qd, tau, a0);
    Vector pushed = tau;
    pushed[0] += 1.0;
    model.forward_dynamics(q, qd, pushed, a1);
    const Vector delta = a1 - a0;
    if (c == 0.0) {
      EXPECT_NEAR(delta[0], 1.0 / M(0, 0), 1e-12);
      for (Eigen::Index j = 1; j < n; ++j) EXPECT_NEAR(delta[j], 0.0, 1e-12) << j;
    } else {
      EXPECT_GT(std::abs(delta[2]), 0.5 * std::abs(delta[0]));  // M13²/(M11 M33) = 0.82 here
    }
  }
}

TEST(CouplingScaledModel, CloneIsIndependentAndKeepsTheScale) {
  CouplingScaledModel model(panda(), 0.5);
  auto copy = model.clone();
  const Eigen::Index n = model.dof();
  const Vector q = Vector::Constant(n, 0.3);
  Matrix a(n, n), b(n, n);
  model.mass_matrix(q, a);
  copy->mass_matrix(q, b);
  EXPECT_EQ(a, b);
  EXPECT_NE(copy->name().find("inertial coupling x0.5"), std::string::npos) << copy->name();
}

TEST(CouplingScaledModel, CouplingOutsideZeroOneIsAnErrorNamingIt) {
  for (double c : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    auto err = CouplingScaledModel::validate_coupling(c);
    ASSERT_TRUE(err) << c;
    EXPECT_NE(err->message.find("inertial_coupling = "), std::string::npos) << err->message;
    EXPECT_NE(err->message.find("must be in [0, 1]"), std::string::npos) << err->message;
    EXPECT_THROW(CouplingScaledModel(panda(), c), std::invalid_argument);
  }
  EXPECT_FALSE(CouplingScaledModel::validate_coupling(0.0));
  EXPECT_FALSE(CouplingScaledModel::validate_coupling(1.0));
}

TEST(CouplingScaledModel, QueriesDoNotAllocate) {
  CouplingScaledModel model(panda(), 0.25);
  const Eigen::Index n = model.dof();
  const Vector q = Vector::Constant(n, 0.2), qd = Vector::Constant(n, -0.1);
  const Vector tau = Vector::Constant(n, 1.0);
  Matrix M(n, n);
  Vector a(n);
  model.forward_dynamics(q, qd, tau, a);  // warm
  test::AllocationScope scope;
  model.mass_matrix(q, M);
  model.forward_dynamics(q, qd, tau, a);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace robosmc
