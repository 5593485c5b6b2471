#include "robosmc/model/mujoco_model.hpp"

#include <gtest/gtest.h>

#include <vector>
#include <mujoco/mujoco.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "model/model_checks.hpp"
#include "model/mujoco_robots.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/scratch_dir.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

constexpr int kSamples = 10;
using test::kRobots;
using test::panda;
using test::planar2;
using test::TempFile;

// the same arm as robots/planar2.xml
PlanarArm planar2_analytic() {
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  return PlanarArm(p);
}

std::string load_error(const std::string& path) {
  try {
    MujocoModel::load(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(loaded)";
}

// ---- the properties every rigid-body model has ----------------------------------------------

class MujocoRobot : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model = MujocoModel::load(kRobots + GetParam()); }
  std::unique_ptr<MujocoModel> model;
};
std::string robot_name(const ::testing::TestParamInfo<std::string>& p) {
  return p.param.substr(0, p.param.find_first_of("_."));
}
INSTANTIATE_TEST_SUITE_P(Robots, MujocoRobot,
                         ::testing::Values("panda_arm_torque.xml", "planar2.xml"), robot_name);

TEST_P(MujocoRobot, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937 rng(test::test_seed());
  for (int s = 0; s < kSamples; ++s)
    test::expect_mass_matrix_spd(*model, test::random_configuration(rng, *model));
}

TEST_P(MujocoRobot, MdotMinus2CSkewSymmetric) {
  std::mt19937 rng(test::test_seed() + 1);
  for (int s = 0; s < kSamples; ++s)
    test::expect_mdot_minus_2c_skew(*model, test::random_configuration(rng, *model),
                                    test::random_vector(rng, model->dof(), 2.0));
}

TEST_P(MujocoRobot, BiasEqualsCoriolisTimesQdotPlusGravity) {
  std::mt19937 rng(test::test_seed() + 2);
  for (int s = 0; s < kSamples; ++s)
    test::expect_bias_consistent(*model, test::random_configuration(rng, *model),
                                 test::random_vector(rng, model->dof(), 2.0));
}

TEST_P(MujocoRobot, CoriolisAndGravityFollowFromTheEnergies) {
  std::mt19937 rng(test::test_seed() + 3);
  for (int s = 0; s < kSamples; ++s)
    test::expect_lagrangian(*model, test::random_configuration(rng, *model),
                            test::random_vector(rng, model->dof(), 2.0));
}

TEST_P(MujocoRobot, EnergyConservedWithoutFrictionAndTorque) {
  const Eigen::Index n = model->dof();
  ASSERT_FALSE(model->set_friction(Vector::Zero(n), Vector::Zero(n)));
  std::mt19937 rng(test::test_seed() + 4);
  const Vector q0 = test::random_configuration(rng, *model);
  const Vector qd0 = test::random_vector(rng, n, 1.0);
  // RK4 at 0.25 ms for 3 s (joint limits are not enforced by the model)
  const double drift = test::relative_energy_drift(*model, q0, qd0, 2.5e-4, 3.0);
  EXPECT_TRUE(near(drift, 0.0, {1e-7, 0.0}));
}

TEST_P(MujocoRobot, QueriesDoNotAllocate) {
  const Eigen::Index n = model->dof();
  const Vector q = Vector::LinSpaced(n, 0.3, -0.5), qd = Vector::LinSpaced(n, 1.0, -2.0);
  const Vector tau = Vector::Ones(n);
  Matrix M(n, n), C(n, n);
  Vector g(n), h(n), qdd(n);
  double sink = 0.0;
  {
    test::AllocationScope scope;
    model->mass_matrix(q, M);
    model->coriolis_matrix(q, qd, C);
    model->gravity(q, g);
    model->bias(q, qd, h);
    model->forward_dynamics(q, qd, tau, qdd);
    model->inverse_dynamics(q, qd, qdd, h);
    sink += model->end_effector_position(q).x() + model->potential_energy(q) +
            model->kinetic_energy(q, qd);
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

TEST_P(MujocoRobot, CloneIsIndependentAndEqual) {
  const Eigen::Index n = model->dof();
  ASSERT_FALSE(model->set_torque_limit(Vector::Constant(n, 5.0)));
  auto copy = model->clone();
  EXPECT_EQ(copy->name(), model->name());
  EXPECT_EQ(copy->torque_limit(), model->torque_limit());
  std::mt19937 rng(test::test_seed() + 5);
  const Vector q = test::random_configuration(rng, *model), qd = test::random_vector(rng, n, 1.0);
  Matrix M1(n, n), M2(n, n);
  Vector h1(n), h2(n);
  model->mass_matrix(q, M1);
  model->bias(q, qd, h1);
  model.reset();  // the copy owns its own mjModel and mjData
  copy->mass_matrix(q, M2);
  copy->bias(q, qd, h2);
  EXPECT_TRUE(near(M1, M2, {0.0, 0.0}));
  EXPECT_TRUE(near(h1, h2, {0.0, 0.0}));
}

// ---- planar2.xml against the closed-form PlanarArm ---------------------------------------------

TEST(MujocoModel, Planar2EqualsTheAnalyticTwoLinkArm) {
  auto mj = planar2();
  PlanarArm arm = planar2_analytic();
  ASSERT_EQ(mj->dof(), 2);
  EXPECT_EQ(mj->name(), "planar2");
  std::mt19937 rng(test::test_seed() + 6);
  for (int s = 0; s < 50; ++s) {
    const Vector q = test::random_vector(rng, 2, M_PI), qd = test::random_vector(rng, 2, 3.0);
    Matrix M1(2, 2), M2(2, 2), C1(2, 2), C2(2, 2);
    Vector h1(2), h2(2), g1(2), g2(2);
    mj->mass_matrix(q, M1);
    arm.mass_matrix(q, M2);
    mj->bias(q, qd, h1);
    arm.bias(q, qd, h2);
    mj->coriolis_matrix(q, qd, C1);
    arm.coriolis_matrix(q, qd, C2);
    mj->gravity(q, g1);
    arm.gravity(q, g2);
    EXPECT_TRUE(near(M1, M2, {1e-9, 0.0}));
    EXPECT_TRUE(near(h1, h2, {1e-9, 0.0}));
    EXPECT_TRUE(near(C1, C2, {1e-9, 0.0}));
    EXPECT_TRUE(near(g1, g2, {1e-9, 0.0}));
    EXPECT_TRUE(near(mj->potential_energy(q), arm.potential_energy(q), {1e-9, 0.0}));
    EXPECT_TRUE(near(mj->end_effector_position(q), arm.end_effector_position(q), {1e-12, 0.0}));
  }
  // no damping, no limits in the file
  EXPECT_EQ(mj->viscous_friction(), Vector::Zero(2));
  EXPECT_TRUE((mj->torque_limit().array() == std::numeric_limits<double>::infinity()).all());
  EXPECT_TRUE((mj->q_max().array() == std::numeric_limits<double>::infinity()).all());
}

// ---- the Panda against robots/README.md ---------------------------------------------------------

TEST(MujocoModel, PandaHomeKeyframeMatchesTheReadme) {
  auto m = panda();
  ASSERT_EQ(m->dof(), 7);
  EXPECT_EQ(m->name(), "panda_arm_torque");
  const mjModel* raw = m->mj_model();
  const int key = mj_name2id(raw, mjOBJ_KEY, "home");
  ASSERT_GE(key, 0);
  const Vector q = Eigen::Map<const Vector>(raw->key_qpos + key * raw->nq, raw->nq);
  Matrix M(7, 7);
  Vector g(7);
  m->mass_matrix(q, M);
  m->gravity(q, g);
  // the README prints 3 decimals for M and 1–2 for g: half a unit of the last digit, and a margin
  Vector m_diag(7), g_readme(7);
  m_diag << 1.273, 2.508, 1.236, 0.885, 0.127, 0.133, 0.105;
  g_readme << 0.0, -25.2, 0.0, 18.5, 0.74, 1.65, 0.0;
  EXPECT_TRUE(near(Vector(M.diagonal()), m_diag, {1e-3, 0.0}));
  EXPECT_TRUE(near(g, g_readme, {0.06, 0.0}));
  // MuJoCo's own qfrc_bias at rest is the same gravity torque
  mjData* d = m->mj_data();
  mj_resetDataKeyframe(raw, d, key);
  mj_forward(raw, d);
  EXPECT_TRUE(near(g, Eigen::Map<const Vector>(d->qfrc_bias, 7), {1e-12, 0.0}));
  ASSERT_TRUE(m->has_end_effector());
  EXPECT_TRUE(
      near(m->end_effector_position(q),
           Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * mj_name2id(raw, mjOBJ_SITE, "ee")),
           {1e-12, 0.0}));
}

TEST(MujocoModel, PandaLimitsAndFrictionComeFromTheFile) {
  auto m = panda();
  Vector tau(7), q_max(7), damping = Vector::Ones(7);
  tau << 87, 87, 87, 87, 12, 12, 12;
  q_max << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
  EXPECT_TRUE(near(m->torque_limit(), tau, {1e-12, 0.0}));
  EXPECT_TRUE(near(m->q_max(), q_max, {1e-12, 0.0}));
  EXPECT_TRUE(near(m->q_min()[3], -3.0718, {1e-12, 0.0}));
  EXPECT_TRUE(near(m->viscous_friction(), damping, {1e-12, 0.0}));  // dof_damping
  EXPECT_TRUE(near(m->coulomb_friction(), Vector::Zero(7), {0.0, 0.0}));
}

TEST(MujocoModel, ArmatureIsInTheMassMatrix) {
  // the Panda's armature 0.1 is on M's diagonal: the last joint's own link adds only ~0.005
  auto m = panda();
  Matrix M(7, 7);
  m->mass_matrix(Vector::Zero(7), M);
  EXPECT_GT(M(6, 6), 0.1);
  EXPECT_LT(M(6, 6), 0.12);
}

// (a payload at the end effector: mujoco_payload_test.cpp)

TEST(MujocoModel, EndEffectorOptions) {
  MujocoModelOptions none;
  none.ee_site = "no_such_site";
  EXPECT_FALSE(MujocoModel::load(kRobots + "planar2.xml", none)->has_end_effector());
  MujocoModelOptions body = none;
  body.ee_body = "link2";
  auto m = MujocoModel::load(kRobots + "planar2.xml", body);
  ASSERT_TRUE(m->has_end_effector());
  // link2's origin is the tip of link 1
  EXPECT_TRUE(near(m->end_effector_position(Vector{{M_PI / 2, 0.3}}), Eigen::Vector3d(0, 1, 0),
                   {1e-15, 0.0}));
  body.ee_body = "no_such_body";
  EXPECT_EQ(load_error(kRobots + "planar2.xml"), "(loaded)");
  try {
    MujocoModel::load(kRobots + "planar2.xml", body);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_body"), std::string::npos) << e.what();
  }
}

TEST(MujocoModel, MissingFileIsAnErrorNamingTheFile) {
  const std::string path = kRobots + "does_not_exist.xml";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cannot load"), std::string::npos) << message;
  EXPECT_NE(message.find("FILE_NOT_FOUND"), std::string::npos) << message;  // MuJoCo 2.2.2's text
}

TEST(MujocoModel, UnparsableFileIsAnErrorNamingTheFileAndMujocosText) {
  TempFile file("robosmc_model_test_unparsable.xml", "<mujoco model=\"x\"><worldbody><body>");
  const std::string message = load_error(file.path.string());
  EXPECT_NE(message.find(file.path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("XML"), std::string::npos) << message;  // MuJoCo's reason
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(MujocoModel, BallAndFreeJointsAreRejected) {
  TempFile file("robosmc_model_test_ball.xml", R"(<mujoco model="ball">
  <worldbody><body><joint name="shoulder" type="ball"/>
    <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)");
  const std::string message = load_error(file.path.string());
  EXPECT_NE(message.find(file.path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("'shoulder' is a ball joint"), std::string::npos) << message;
}

TEST(MujocoModel, LoadsUrdf) {
  TempFile file("robosmc_model_test_pendulum.urdf", R"(<robot name="pendulum">
  <link name="base"/>
  <link name="rod"><inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
    <inertia ixx="0.2" iyy="0.2" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="rod"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="40" velocity="5"/></joint>
</robot>)");
  auto m = MujocoModel::load(file.path.string());
  ASSERT_EQ(m->dof(), 1);
  Matrix M(1, 1);
  m->mass_matrix(Vector::Zero(1), M);
  // I_yy + m lc² about the hinge
  EXPECT_TRUE(near(M(0, 0), 0.2 + 2.0 * 0.25, {1e-12, 0.0}));
}

}  // namespace
}  // namespace robosmc
