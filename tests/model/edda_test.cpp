// EDDA (Galicki 2015, Section 4) with the stand-in θ: the paper's quoted initial acceleration, the
// rigid-body properties, the uniform-rod interpretation, and the same arm in MuJoCo.
#include "robosmc/model/edda.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/model_checks.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

const Vector kQ0{{-M_PI / 4.0, M_PI / 4.0}};  // Galicki 2015, Section 4: q(0)

TEST(Edda, StandInReproducesThePapersInitialAcceleration) {
  // q̈(0) = (−22.1, 5.7) at q(0) = (−π/4, π/4), q̇ = 0, v = 0, D = 0 (the paper, Section 4)
  EddaModel edda;
  Vector qddot(2);
  edda.forward_dynamics(kQ0, Vector::Zero(2), Vector::Zero(2), qddot);
  EXPECT_TRUE(near(qddot, Vector{{-22.1, 5.7}}, {0.005, 0.0})) << qddot.transpose();
}

TEST(Edda, ClosedFormsAtAKnownState) {
  // M, C_s q̇ and G by hand at q = (0, π/2) with θ = (1, 2, 0.3, 0.5)
  EddaParams p;
  p.theta = Eigen::Vector4d(1.0, 2.0, 0.3, 0.5);
  EddaModel edda(p);
  const Vector q{{0.0, M_PI / 2.0}}, qdot{{1.0, 2.0}};
  Matrix M(2, 2);
  edda.mass_matrix(q, M);
  EXPECT_TRUE(near(M, Matrix{{1.0, 0.3}, {0.3, 0.3}}, {1e-15, 0.0}));
  Vector h(2);
  edda.bias(q, qdot, h);
  // 0.3θ4 sin q2 = 0.15: B q̇1q̇2 + C q̇² = 0.15 (−2·2 − 4, 1); G = 9.81 (2 + 0.5 cos(π/2), 0)
  EXPECT_TRUE(near(h, Vector{{0.15 * -8.0 + 9.81 * 2.0, 0.15}}, {1e-12, 0.0}));
}

TEST(Edda, RigidBodyProperties) {
  EddaModel edda;
  std::mt19937 rng(test::test_seed());
  for (int k = 0; k < 20; ++k) {
    const Vector q = test::random_vector(rng, 2, M_PI);
    const Vector qdot = test::random_vector(rng, 2, 3.0);
    test::expect_mass_matrix_spd(edda, q);
    test::expect_mdot_minus_2c_skew(edda, q, qdot);
    test::expect_bias_consistent(edda, q, qdot);
    test::expect_lagrangian(edda, q, qdot);
  }
  EXPECT_LT(test::relative_energy_drift(edda, kQ0, Vector{{1.0, -1.0}}, 1e-3, 2.0), 1e-6);
}

TEST(Edda, UniformRodInterpretationGivesTheStandIn) {
  // NOTES.md §2: l1 = 0.3 m, l2 = 0.4685 m, m2 = 5 kg, m1 = 1.915 m2, uniform rods
  PlanarArmParams rods;
  rods.lengths = Vector{{0.3, 0.4685}};
  rods.masses = Vector{{1.915 * 5.0, 5.0}};
  PlanarArm arm(rods);
  EddaModel edda;  // the stand-in θ, rounded to 4 decimals
  std::mt19937 rng(test::test_seed());
  Matrix Ma(2, 2), Me(2, 2);
  Vector ha(2), he(2);
  for (int k = 0; k < 10; ++k) {
    const Vector q = test::random_vector(rng, 2, M_PI);
    const Vector qdot = test::random_vector(rng, 2, 3.0);
    arm.mass_matrix(q, Ma);
    edda.mass_matrix(q, Me);
    arm.bias(q, qdot, ha);
    edda.bias(q, qdot, he);
    // θ is the rods' θ rounded to 1e-4: M to 1e-4 kg·m², bias to 9.81·1e-4·(1 + |q̇|²)
    EXPECT_TRUE(near(Ma, Me, {1.5e-4, 0.0}));
    EXPECT_TRUE(near(ha, he, {1e-3 * (1.0 + qdot.squaredNorm()), 0.0}));
  }
}

TEST(Edda, MujocoFileIsTheSameArm) {
  auto mj = MujocoModel::load(std::string(ROBOSMC_SOURCE_DIR) + "/robots/edda.xml");
  ASSERT_EQ(mj->dof(), 2);
  EddaModel edda;
  std::mt19937 rng(test::test_seed());
  Matrix Mm(2, 2), Me(2, 2);
  Vector hm(2), he(2);
  for (int k = 0; k < 20; ++k) {
    const Vector q = test::random_vector(rng, 2, M_PI);
    const Vector qdot = test::random_vector(rng, 2, 3.0);
    mj->mass_matrix(q, Mm);
    edda.mass_matrix(q, Me);
    mj->bias(q, qdot, hm);
    edda.bias(q, qdot, he);
    EXPECT_TRUE(near(Mm, Me, {1e-9, 0.0}));
    EXPECT_TRUE(near(hm, he, {1e-9, 0.0}));
  }
}

TEST(Edda, ValidationNamesTheRule) {
  EddaParams p;
  p.theta[2] = -1.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "theta[2] = -1 must be > 0 (M22 = θ3)");
  p = EddaParams();
  p.theta[0] = 0.4;  // θ1θ3 − θ3² − 0.09θ4² < 0
  ASSERT_TRUE(p.validate());
  EXPECT_NE(p.validate()->message.find("must be > 0 (M would be singular"), std::string::npos);
  p = EddaParams();
  p.coulomb_friction = Vector{{5.0, -1.0}};
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "coulomb_friction[1] = -1 must be >= 0 and finite");
  EXPECT_THROW(EddaModel{p}, std::invalid_argument);
}

TEST(Edda, ForwardDynamicsIsTheGenericPathBitForBit) {
  // the fused path against RobotModel's mass_matrix + bias + friction + solve, with friction
  // (both signs of q̇ and q̇ = 0), at random states
  EddaParams p;
  p.viscous_friction = Vector{{1.5, 0.7}};
  p.coulomb_friction = Vector{{2.0, 1.1}};
  EddaModel edda(p);
  std::mt19937 rng(test::test_seed());
  Vector fused(2), generic(2);
  for (int k = 0; k < 200; ++k) {
    const Vector q = test::random_vector(rng, 2, 4.0);
    Vector qd = test::random_vector(rng, 2, 5.0);
    if (k % 4 == 0) qd[k % 2] = 0.0;
    const Vector tau = test::random_vector(rng, 2, 50.0);
    edda.forward_dynamics(q, qd, tau, fused);
    edda.RobotModel::forward_dynamics(q, qd, tau, generic);
    ASSERT_EQ(fused[0], generic[0]) << "sample " << k;
    ASSERT_EQ(fused[1], generic[1]) << "sample " << k;
  }
}

TEST(Edda, QueriesDoNotAllocate) {
  EddaModel edda;
  const Vector q = kQ0, qdot{{0.5, -0.5}}, tau{{1.0, 2.0}};
  Vector out(2);
  Matrix M(2, 2);
  test::AllocationScope scope;
  edda.mass_matrix(q, M);
  edda.bias(q, qdot, out);
  edda.forward_dynamics(q, qdot, tau, out);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace robosmc
