#include "robosmc/model/planar_arm.hpp"

#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "model/model_checks.hpp"
#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

constexpr int kSamples = 20;

// n links with distinct, non-uniform parameters, so that index mistakes show
PlanarArmParams varied(Eigen::Index n) {
  PlanarArmParams p;
  p.lengths = Vector::LinSpaced(n, 1.0, 0.4);
  p.masses = Vector::LinSpaced(n, 3.0, 0.7);
  p.com = 0.45 * p.lengths;
  p.com[0] = 0.3;
  p.inertia = Vector::LinSpaced(n, 0.05, 0.01);
  p.armature = Vector::LinSpaced(n, 0.0, 0.02);
  return p;
}

class PlanarArmN : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(Links, PlanarArmN, ::testing::Values(1, 2, 3, 5));

TEST_P(PlanarArmN, MassMatrixSymmetricPositiveDefinite) {
  PlanarArm arm(varied(GetParam()));
  std::mt19937 rng(test::test_seed());
  for (int s = 0; s < kSamples; ++s)
    test::expect_mass_matrix_spd(arm, test::random_configuration(rng, arm));
}

TEST_P(PlanarArmN, MdotMinus2CSkewSymmetric) {
  PlanarArm arm(varied(GetParam()));
  std::mt19937 rng(test::test_seed() + 1);
  for (int s = 0; s < kSamples; ++s)
    test::expect_mdot_minus_2c_skew(arm, test::random_configuration(rng, arm),
                                    test::random_vector(rng, arm.dof(), 3.0));
}

TEST_P(PlanarArmN, BiasEqualsCoriolisTimesQdotPlusGravity) {
  PlanarArm arm(varied(GetParam()));
  std::mt19937 rng(test::test_seed() + 2);
  for (int s = 0; s < kSamples; ++s)
    test::expect_bias_consistent(arm, test::random_configuration(rng, arm),
                                 test::random_vector(rng, arm.dof(), 3.0));
}

TEST_P(PlanarArmN, CoriolisAndGravityFollowFromTheEnergies) {
  PlanarArm arm(varied(GetParam()));
  std::mt19937 rng(test::test_seed() + 3);
  for (int s = 0; s < kSamples; ++s)
    test::expect_lagrangian(arm, test::random_configuration(rng, arm),
                            test::random_vector(rng, arm.dof(), 3.0));
}

TEST_P(PlanarArmN, EnergyConservedWithoutFrictionAndTorque) {
  PlanarArm arm(varied(GetParam()));
  std::mt19937 rng(test::test_seed() + 4);
  const Vector q0 = test::random_configuration(rng, arm);
  const Vector qd0 = test::random_vector(rng, arm.dof(), 1.0);
  // RK4 at 0.25 ms for 3 s: the drift is O(h⁴)
  const double drift = test::relative_energy_drift(arm, q0, qd0, 2.5e-4, 3.0);
  EXPECT_TRUE(near(drift, 0.0, {1e-7, 0.0}));
}

TEST_P(PlanarArmN, EndEffectorIsTheTipOfTheLastLink) {
  const auto p = varied(GetParam());
  PlanarArm arm(p);
  std::mt19937 rng(test::test_seed() + 5);
  const Vector q = test::random_configuration(rng, arm);
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  double phi = 0.0;
  for (Eigen::Index a = 0; a < arm.dof(); ++a) {
    phi += q[a];
    tip += p.lengths[a] * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  }
  ASSERT_TRUE(arm.has_end_effector());
  EXPECT_TRUE(near(arm.end_effector_position(q), tip, {1e-14, 0.0}));
}

TEST_P(PlanarArmN, ForwardDynamicsIsTheGenericPathBitForBit) {
  // the fused small-n path (n <= 3) against RobotModel's mass_matrix + bias + friction + solve,
  // with friction (both signs of q̇ and q̇ = 0) and a payload, at random states
  const Eigen::Index n = GetParam();
  PlanarArmParams p = varied(n);
  p.viscous_friction = Vector::LinSpaced(n, 2.0, 0.5);
  p.coulomb_friction = Vector::LinSpaced(n, 3.0, 1.0);
  p.payload.mass = 1.3;
  p.payload.offset = Eigen::Vector3d(0.05, 0.0, 0.02);
  PlanarArm arm(p);
  std::mt19937 rng(test::test_seed());
  Vector fused(n), generic(n);
  for (int k = 0; k < 200; ++k) {
    const Vector q = test::random_vector(rng, n, 4.0);
    Vector qd = test::random_vector(rng, n, 5.0);
    if (k % 4 == 0) qd[k % n] = 0.0;
    const Vector tau = test::random_vector(rng, n, 50.0);
    arm.forward_dynamics(q, qd, tau, fused);
    arm.RobotModel::forward_dynamics(q, qd, tau, generic);
    for (Eigen::Index i = 0; i < n; ++i)
      ASSERT_EQ(fused[i], generic[i]) << "n " << n << " sample " << k << " joint " << i;
  }
}

TEST_P(PlanarArmN, QueriesDoNotAllocate) {
  const Eigen::Index n = GetParam();
  PlanarArm arm(varied(n));
  const Vector q = Vector::LinSpaced(n, 0.3, -0.5), qd = Vector::LinSpaced(n, 1.0, -2.0);
  const Vector tau = Vector::Ones(n);
  Matrix M(n, n), C(n, n);
  Vector g(n), h(n), qdd(n);
  double sink = 0.0;
  {
    test::AllocationScope scope;
    arm.mass_matrix(q, M);
    arm.coriolis_matrix(q, qd, C);
    arm.gravity(q, g);
    arm.bias(q, qd, h);
    arm.forward_dynamics(q, qd, tau, qdd);
    arm.inverse_dynamics(q, qd, qdd, h);
    sink += arm.end_effector_position(q).x() + arm.potential_energy(q) + arm.kinetic_energy(q, qd);
    EXPECT_EQ(scope.count(), 0u);
  }
  {
    test::AllocationScope scope;  // the counter is live (a std::vector: both counters see it)
    const std::vector<double> v(64, sink);
    sink += v.back();
    EXPECT_GT(scope.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

// ---- closed forms ------------------------------------------------------------------------------

TEST(PlanarArm, OneLinkClosedForm) {
  PlanarArmParams p;
  p.lengths = Vector::Constant(1, 0.7);
  p.masses = Vector::Constant(1, 2.5);
  p.com = Vector::Constant(1, 0.3);
  p.inertia = Vector::Constant(1, 0.04);
  p.armature = Vector::Constant(1, 0.01);
  PlanarArm arm(p);
  const double lc = 0.3, m = 2.5, grav = 9.81;
  for (double q0 : {-2.0, -0.3, 0.0, 0.9, 3.0}) {
    const Vector q = Vector::Constant(1, q0), qd = Vector::Constant(1, 1.7);
    Matrix M(1, 1), C(1, 1);
    Vector g(1), h(1);
    arm.mass_matrix(q, M);
    arm.coriolis_matrix(q, qd, C);
    arm.gravity(q, g);
    arm.bias(q, qd, h);
    // M = I + m lc² + armature, C = 0, g = m g lc cos q, V = m g lc sin q
    EXPECT_TRUE(near(M(0, 0), 0.04 + m * lc * lc + 0.01, {1e-15, 0.0}));
    EXPECT_TRUE(near(C(0, 0), 0.0, {1e-15, 0.0}));
    EXPECT_TRUE(near(g[0], m * grav * lc * std::cos(q0), {1e-14, 0.0}));
    EXPECT_TRUE(near(h[0], g[0], {1e-14, 0.0}));
    EXPECT_TRUE(near(arm.potential_energy(q), m * grav * lc * std::sin(q0), {1e-14, 0.0}));
  }
}

TEST(PlanarArm, TwoLinkTextbookClosedForm) {
  // Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control", §7.4.1 (two-link planar arm)
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  PlanarArm arm(p);
  const double l1 = 1.0, lc1 = 0.5, lc2 = 0.4, m1 = 2.0, m2 = 1.5, g0 = 9.81;
  const double I1 = m1 * 1.0 / 12.0, I2 = m2 * 0.64 / 12.0;
  std::mt19937 rng(test::test_seed() + 6);
  for (int s = 0; s < kSamples; ++s) {
    const Vector q = test::random_vector(rng, 2, M_PI), qd = test::random_vector(rng, 2, 3.0);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Matrix Me(2, 2), Ce(2, 2);
    const double d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
    Me << m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2, d12, d12,
        m2 * lc2 * lc2 + I2;
    const double hh = -m2 * l1 * lc2 * s2;
    Ce << hh * qd[1], hh * qd[1] + hh * qd[0], -hh * qd[0], 0.0;
    Vector ge(2);
    ge << (m1 * lc1 + m2 * l1) * g0 * std::cos(q[0]) + m2 * lc2 * g0 * std::cos(q[0] + q[1]),
        m2 * lc2 * g0 * std::cos(q[0] + q[1]);
    Matrix M(2, 2), C(2, 2);
    Vector g(2);
    arm.mass_matrix(q, M);
    arm.coriolis_matrix(q, qd, C);
    arm.gravity(q, g);
    EXPECT_TRUE(near(M, Me, {1e-13, 0.0}));
    EXPECT_TRUE(near(C, Ce, {1e-13, 0.0}));
    EXPECT_TRUE(near(g, ge, {1e-13, 0.0}));
  }
}

TEST(PlanarArm, GravityDirectionAndMagnitude) {
  // gravity along −x: the stretched arm at q = 0 hangs, g = 0; at q1 = π/2 it is horizontal
  PlanarArmParams p = PlanarArmParams::uniform(2, 1.0, 1.0);
  p.gravity = 3.0;
  p.gravity_direction = Eigen::Vector2d(-2.0, 0.0);
  PlanarArm arm(p);
  Vector g(2);
  arm.gravity(Vector::Zero(2), g);
  EXPECT_TRUE(near(g, Vector::Zero(2), {1e-15, 0.0}));
  arm.gravity(Vector{{M_PI / 2, 0.0}}, g);
  // arm along +y, pulled towards −x, which turns it the positive way: g = ∂V/∂q < 0, with first
  // moments ρ = (1·0.5 + 1·1.0, 1·0.5)
  EXPECT_TRUE(near(g, Vector{{-3.0 * (1.5 + 0.5), -3.0 * 0.5}}, {1e-14, 0.0}));
  p.gravity = 0.0;
  PlanarArm horizontal(p);
  horizontal.gravity(Vector{{0.4, 1.1}}, g);
  EXPECT_TRUE(near(g, Vector::Zero(2), {0.0, 0.0}));
  EXPECT_EQ(horizontal.potential_energy(Vector{{0.4, 1.1}}), 0.0);
}

// ---- a payload at the tip ----------------------------------------------------------------------

// a payload that is not a point and not at the tip, so that every term shows
Payload tip_payload() {
  Payload load;
  load.mass = 1.3;
  load.offset = Eigen::Vector3d(0.1, 0.0, 0.25);  // z: out of the plane, no effect
  load.inertia << 0.03, 0.001, 0.002, 0.001, 0.04, -0.003, 0.002, -0.003, 0.02;
  return load;
}

TEST_P(PlanarArmN, PayloadEqualsTheLastLinkWithTheCombinedMassCentreAndInertia) {
  PlanarArmParams with = varied(GetParam());
  with.payload = tip_payload();
  const PlanarArm arm(with);
  // by hand: m' = m_n + m, l_c' = (m_n l_c + m (l_n + x)) / m',
  // I' = I_n + m_n (l_c − l_c')² + I_zz + m (l_n + x − l_c')²
  PlanarArmParams combined = varied(GetParam());
  const Eigen::Index k = combined.lengths.size() - 1;
  const double mn = combined.masses[k], lc = combined.com[k], ln = combined.lengths[k];
  const double m = 1.3, x = ln + 0.1, mp = mn + m, lcp = (mn * lc + m * x) / mp;
  combined.masses[k] = mp;
  combined.com[k] = lcp;
  combined.inertia[k] += mn * (lc - lcp) * (lc - lcp) + 0.02 + m * (x - lcp) * (x - lcp);
  PlanarArm expected(combined);
  EXPECT_TRUE(near(arm.link_masses(), expected.link_masses(), {1e-15, 0.0}));
  EXPECT_TRUE(near(arm.link_com(), expected.link_com(), {1e-15, 0.0}));
  EXPECT_TRUE(near(arm.link_inertia(), expected.link_inertia(), {1e-15, 0.0}));

  PlanarArm a = arm;
  const Eigen::Index n = arm.dof();
  std::mt19937 rng(test::test_seed() + 7);
  for (int s = 0; s < kSamples; ++s) {
    const Vector q = test::random_configuration(rng, a), qd = test::random_vector(rng, n, 3.0);
    Matrix M1(n, n), M2(n, n), C1(n, n), C2(n, n);
    Vector g1(n), g2(n), h1(n), h2(n);
    a.mass_matrix(q, M1);
    expected.mass_matrix(q, M2);
    a.coriolis_matrix(q, qd, C1);
    expected.coriolis_matrix(q, qd, C2);
    a.gravity(q, g1);
    expected.gravity(q, g2);
    a.bias(q, qd, h1);
    expected.bias(q, qd, h2);
    EXPECT_TRUE(near(M1, M2, {1e-13, 0.0}));
    EXPECT_TRUE(near(C1, C2, {1e-13, 0.0}));
    EXPECT_TRUE(near(g1, g2, {1e-12, 0.0}));
    EXPECT_TRUE(near(h1, h2, {1e-12, 0.0}));
    EXPECT_TRUE(near(a.potential_energy(q), expected.potential_energy(q), {1e-12, 0.0}));
    // the tip does not move with the payload
    EXPECT_EQ(a.end_effector_position(q), expected.end_effector_position(q));
  }
}

TEST(PlanarArm, PayloadGravityOfTheHorizontalArmClosedForm) {
  // uniform rods l = (1, 0.8), m = (2, 1.5), gravity −y; q = 0 stretches the arm along +x:
  // τ1 = g (m1 l1/2 + m2 (l1 + l2/2) + m (l1 + l2 + x)), τ2 = g (m2 l2/2 + m (l2 + x))
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  const double g0 = 9.81, m = 0.7;
  for (double x : {0.0, 0.15}) {
    p.payload.mass = m;
    p.payload.offset.x() = x;
    PlanarArm arm(p);
    Vector g(2);
    arm.gravity(Vector::Zero(2), g);
    EXPECT_TRUE(near(g[0], g0 * (2.0 * 0.5 + 1.5 * 1.4 + m * (1.8 + x)), {1e-13, 0.0})) << x;
    EXPECT_TRUE(near(g[1], g0 * (1.5 * 0.4 + m * (0.8 + x)), {1e-13, 0.0})) << x;
    // q2 = π/2: link 2 (and the payload on its line) straight up, no moment about joint 2
    arm.gravity(Vector{{0.0, M_PI / 2}}, g);
    EXPECT_TRUE(near(g[1], 0.0, {1e-14, 0.0}));
    EXPECT_TRUE(near(g[0], g0 * (2.0 * 0.5 + 1.5 * 1.0 + m * 1.0), {1e-13, 0.0}));
  }
}

TEST(PlanarArm, PayloadPointMassAtTheTipAddsMTimesTheTipRadiusSquared) {
  // M11 at q = 0 grows by m (l1 + l2)², M22 by m l2²: a point mass at the tip
  PlanarArmParams p = varied(3);
  PlanarArm bare(p);
  p.payload.mass = 0.9;
  PlanarArm loaded(p);
  Matrix M0(3, 3), M1(3, 3);
  bare.mass_matrix(Vector::Zero(3), M0);
  loaded.mass_matrix(Vector::Zero(3), M1);
  const double L = p.lengths.sum(), l3 = p.lengths[2], l23 = l3 + p.lengths[1];
  EXPECT_TRUE(near(M1(0, 0) - M0(0, 0), 0.9 * L * L, {1e-13, 0.0}));
  EXPECT_TRUE(near(M1(1, 1) - M0(1, 1), 0.9 * l23 * l23, {1e-13, 0.0}));
  EXPECT_TRUE(near(M1(2, 2) - M0(2, 2), 0.9 * l3 * l3, {1e-13, 0.0}));
  EXPECT_TRUE(near(M1(0, 2) - M0(0, 2), 0.9 * L * l3, {1e-13, 0.0}));
}

TEST(PlanarArm, NoPayloadIsBitIdentical) {
  // mass 0 (whatever the offset) leaves every number as it is
  PlanarArmParams p = varied(3);
  PlanarArm bare(p);
  p.payload.offset = Eigen::Vector3d(0.3, 0.0, -0.2);
  PlanarArm zero(p);
  EXPECT_EQ(zero.link_masses(), bare.link_masses());
  EXPECT_EQ(zero.link_com(), bare.link_com());
  EXPECT_EQ(zero.link_inertia(), bare.link_inertia());
  const Vector q{{0.3, -1.1, 2.0}}, qd{{1.0, -0.5, 0.25}};
  Matrix M0(3, 3), M1(3, 3);
  Vector h0(3), h1(3);
  bare.mass_matrix(q, M0);
  zero.mass_matrix(q, M1);
  bare.bias(q, qd, h0);
  zero.bias(q, qd, h1);
  EXPECT_EQ(M0, M1);
  EXPECT_EQ(h0, h1);
}

TEST(PlanarArm, PayloadValidationNamesTheKeyAndTheRule) {
  auto message = [](const PlanarArmParams& p) {
    auto e = p.validate();
    return e ? e->message : std::string("(valid)");
  };
  PlanarArmParams p = PlanarArmParams::uniform(2);
  p.payload.mass = -0.5;
  EXPECT_EQ(message(p), "payload_mass = -0.5 must be >= 0 and finite");
  p.payload.mass = 0.5;
  p.payload.offset.y() = 0.1;
  EXPECT_EQ(message(p),
            "payload_offset[1] = 0.1 must be 0 for a planar arm (its centres of mass lie on the "
            "links' lines)");
  p.payload.offset = Eigen::Vector3d(-0.2, 0.0, 5.0);  // back along the link, out of the plane
  EXPECT_EQ(message(p), "(valid)");
  try {
    p.payload.mass = -1.0;
    PlanarArm arm(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "planar_arm: payload_mass = -1 must be >= 0 and finite");
  }
}

// ---- parameters --------------------------------------------------------------------------------

TEST(PlanarArm, DefaultsAreUniformRods) {
  PlanarArm arm(PlanarArmParams{});
  EXPECT_EQ(arm.dof(), 2);
  EXPECT_EQ(arm.name(), "planar_arm(2)");
  Matrix M(2, 2);
  // q2 = π/2: M22 = m lc² + m l²/12 = 1/4 + 1/12 = 1/3
  arm.mass_matrix(Vector{{0.0, M_PI / 2}}, M);
  EXPECT_TRUE(near(M(1, 1), 1.0 / 3.0, {1e-15, 0.0}));
  EXPECT_TRUE((arm.torque_limit().array() == std::numeric_limits<double>::infinity()).all());
  EXPECT_TRUE((arm.q_min().array() == -std::numeric_limits<double>::infinity()).all());
  EXPECT_TRUE((arm.viscous_friction().array() == 0.0).all());
}

TEST(PlanarArm, LimitsAndFrictionArePassedToTheModel) {
  PlanarArmParams p = PlanarArmParams::uniform(3);
  p.viscous_friction = Vector{{0.1, 0.2, 0.3}};
  p.coulomb_friction = Vector{{0.0, 0.5, 0.0}};
  p.q_min = Vector::Constant(3, -1.0);
  p.q_max = Vector::Constant(3, 2.0);
  p.torque_limit = Vector{{50.0, 20.0, std::numeric_limits<double>::infinity()}};
  PlanarArm arm(p);
  EXPECT_EQ(arm.viscous_friction(), p.viscous_friction);
  EXPECT_EQ(arm.coulomb_friction(), p.coulomb_friction);
  EXPECT_EQ(arm.q_min(), p.q_min);
  EXPECT_EQ(arm.q_max(), p.q_max);
  EXPECT_EQ(arm.torque_limit(), p.torque_limit);
  Vector f(3);
  arm.friction(Vector{{1.0, -2.0, 0.0}}, f);
  EXPECT_TRUE(near(f, Vector{{0.1, -0.4 - 0.5, 0.0}}, {1e-15, 0.0}));
}

TEST(PlanarArm, ValidateNamesTheFieldTheIndexAndTheRule) {
  auto message = [](const PlanarArmParams& p) {
    auto e = p.validate();
    return e ? e->message : std::string("(valid)");
  };
  PlanarArmParams p = PlanarArmParams::uniform(3);
  EXPECT_EQ(message(p), "(valid)");
  p.lengths[1] = -0.5;
  EXPECT_EQ(message(p), "lengths[1] = -0.5 must be > 0 and finite");
  p = PlanarArmParams::uniform(3);
  p.masses = Vector::Ones(2);
  EXPECT_EQ(message(p), "masses has 2 values, expected 3");
  p = PlanarArmParams::uniform(3);
  p.inertia = Vector{{0.1, -0.2, 0.1}};
  EXPECT_EQ(message(p), "inertia[1] = -0.2 must be >= 0 and finite");
  p = PlanarArmParams::uniform(3);
  p.armature = Vector{{0.0, 0.0, std::nan("")}};
  EXPECT_EQ(message(p), "armature[2] = nan must be >= 0 and finite");
  p = PlanarArmParams::uniform(3);
  p.gravity = -9.81;
  EXPECT_EQ(message(p), "gravity = -9.81 must be >= 0 and finite");
  p = PlanarArmParams::uniform(3);
  p.gravity_direction = Eigen::Vector2d::Zero();
  EXPECT_NE(message(p).find("gravity_direction"), std::string::npos);
  p = PlanarArmParams::uniform(3);
  p.q_min = Vector::Zero(3);
  p.q_max = Vector{{1.0, 0.0, 1.0}};
  EXPECT_EQ(message(p), "q_min[1] = 0 must be < q_max[1] = 0");
  p = PlanarArmParams::uniform(3);
  p.torque_limit = Vector{{1.0, 0.0, 1.0}};
  EXPECT_EQ(message(p), "torque_limit[1] = 0 must be > 0 (+inf for no limit)");
  p = PlanarArmParams::uniform(2);
  p.com = Vector::Zero(2);
  p.inertia = Vector::Zero(2);
  EXPECT_EQ(message(p),
            "link 0: inertia + mass * com^2 + armature = 0 must be > 0 (M would be singular)");
  p = PlanarArmParams::uniform(1);
  p.lengths = Vector();
  EXPECT_NE(message(p).find("lengths"), std::string::npos) << message(p);
}

TEST(PlanarArm, ConstructorThrowsTheValidationMessage) {
  PlanarArmParams p = PlanarArmParams::uniform(2);
  p.masses[0] = 0.0;
  try {
    PlanarArm arm(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("masses[0] = 0 must be > 0"), std::string::npos)
        << e.what();
  }
}

TEST(PlanarArm, CloneIsIndependentAndEqual) {
  PlanarArm arm(varied(3));
  auto copy = arm.clone();
  ASSERT_EQ(copy->dof(), 3);
  const Vector q{{0.1, 0.2, 0.3}};
  Matrix M1(3, 3), M2(3, 3);
  arm.mass_matrix(q, M1);
  copy->mass_matrix(q, M2);
  EXPECT_TRUE(near(M1, M2, {0.0, 0.0}));
  EXPECT_EQ(copy->name(), arm.name());
}

}  // namespace
}  // namespace robosmc
