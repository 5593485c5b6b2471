#include "robosmc/model/mujoco_model.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "model/model_checks.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"
#include "support/scratch_dir.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

constexpr int kSamples = 10;
const std::string kRobots = std::string(ROBOSMC_SOURCE_DIR) + "/robots/";

std::unique_ptr<MujocoModel> panda() {
  return MujocoModel::load(kRobots + "panda_arm_torque.xml");
}
std::unique_ptr<MujocoModel> planar2() {
  return MujocoModel::load(kRobots + "planar2.xml");
}

// the same arm as robots/planar2.xml
PlanarArm planar2_analytic() {
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  return PlanarArm(p);
}

// a file in the temporary directory, removed at the end of the test
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / name) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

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
#ifndef ROBOSMC_ALLOC_COUNTER
  GTEST_SKIP() << "allocation counter not available (sanitizer build)";
#else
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
    test::AllocationScope scope;  // the counter is live
    Vector v = Vector::Constant(64, sink);
    sink += v.sum();
    EXPECT_GT(scope.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sink));
#endif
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

// ---- a payload at the end effector --------------------------------------------------------------

// not a point, not at the site, not aligned with it: every term of the sum shows. Its inertia is
// diag(3, 4, 5)·1e-3 in axes turned by the quaternion kPayloadQuat, as an MJCF <inertial
// quat="..." diaginertia="..."/> spells it: the compiler takes that exactly (a `fullinertia`
// goes through mju_eig3, which stops at off-diagonals below 1e-12, too coarse for a reference)
const char* kPayloadQuat = "0.8 0.2 0.4 -0.1";
Payload test_payload() {
  Payload p;
  p.mass = 1.7;
  p.offset = Eigen::Vector3d(0.03, -0.02, 0.06);
  mjtNum quat[4] = {0.8, 0.2, 0.4, -0.1}, mat[9];
  mju_normalize4(quat);
  mju_quat2Mat(mat, quat);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(mat);
  p.inertia = R * Eigen::Vector3d(3e-3, 4e-3, 5e-3).asDiagonal() * R.transpose();
  p.inertia = (0.5 * (p.inertia + p.inertia.transpose())).eval();  // symmetric to the last bit
  return p;
}

double total_mass(const mjModel* m) {
  double sum = 0.0;
  for (int b = 0; b < m->nbody; ++b) sum += m->body_mass[b];
  return sum;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `text` with `from` (which must occur once) replaced by `to`
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(MujocoPayload, PandaGravityChangesByTheLeverArmOfTheWeight) {
  // Δg_i = ∂(m |g| z_p)/∂q_i = m |g| (a_i × (p − o_i))_z for hinge i (axis a_i through o_i) and the
  // payload's centre p; for joint 2 (a horizontal axis) that is m |g| times the signed horizontal
  // distance from the axis to the payload
  auto bare = panda();
  auto loaded = panda();
  const Payload load = test_payload();
  ASSERT_FALSE(loaded->attach_payload(load));
  const mjModel* m = bare->mj_model();
  mjData* d = bare->mj_data();
  const double g0 = 9.81;
  std::mt19937 rng(test::test_seed() + 20);
  for (int s = 0; s < kSamples; ++s) {
    const Vector q = test::random_configuration(rng, *bare);
    Vector g_bare(7), g_loaded(7);
    bare->gravity(q, g_bare);
    loaded->gravity(q, g_loaded);
    std::copy(q.data(), q.data() + 7, d->qpos);
    mj_kinematics(m, d);
    const int site = mj_name2id(m, mjOBJ_SITE, "ee");
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
    const Eigen::Vector3d p =
        Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site) + R * load.offset;
    for (int j = 0; j < 7; ++j) {
      const Eigen::Vector3d a = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * j);
      const Eigen::Vector3d o = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * j);
      const double expected = load.mass * g0 * a.cross(p - o).z();
      EXPECT_TRUE(near(g_loaded[j] - g_bare[j], expected, {1e-11, 0.0})) << "joint " << j + 1;
    }
    // joint 2's axis is horizontal: the lever arm is the horizontal distance to the payload
    const Eigen::Vector3d a2 = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3);
    const Eigen::Vector3d r2 = p - Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3);
    ASSERT_TRUE(near(a2.z(), 0.0, {1e-12, 0.0}));
    const double horizontal = a2.x() * r2.y() - a2.y() * r2.x();
    EXPECT_TRUE(near(g_loaded[1] - g_bare[1], load.mass * g0 * horizontal, {1e-11, 0.0}));
  }
  // the mass and the subtree masses (mj_setConst) grow by m
  EXPECT_TRUE(near(total_mass(loaded->mj_model()), total_mass(m) + load.mass, {1e-13, 0.0}));
  EXPECT_TRUE(near(loaded->mj_model()->body_subtreemass[0], m->body_subtreemass[0] + load.mass,
                   {1e-13, 0.0}));
  EXPECT_TRUE(near(loaded->mj_model()->body_subtreemass[1], m->body_subtreemass[1] + load.mass,
                   {1e-13, 0.0}));
}

TEST(MujocoPayload, PandaEqualsTheModelWithThePayloadAsABodyInTheFile) {
  // the site turned, so that the payload's frame is not the body's; the variant file fixes a
  // body with the payload's inertial at the site
  test::ScratchDir dir("mujoco_payload");
  const std::string original = read_text(kRobots + "panda_arm_torque.xml");
  const std::string site = R"(<site name="ee" pos="0 0 0.107" size="0.01"/>)";
  const std::string turned =
      R"(<site name="ee" pos="0 0 0.107" quat="0.9 0.1 -0.3 0.2" size="0.01"/>)";
  const std::string body = R"(<body name="payload" pos="0 0 0.107" quat="0.9 0.1 -0.3 0.2">
    <inertial mass="1.7" pos="0.03 -0.02 0.06" quat=")" +
                           std::string(kPayloadQuat) +
                           R"(" diaginertia="0.003 0.004 0.005"/></body>)";
  const std::string base_file = (dir / "panda_turned_site.xml").string();
  const std::string body_file = (dir / "panda_payload_body.xml").string();
  std::ofstream(base_file) << replaced(original, site, turned);
  std::ofstream(body_file) << replaced(original, site, turned + body);
  auto loaded = MujocoModel::load(base_file);
  auto reference = MujocoModel::load(body_file);
  ASSERT_FALSE(loaded->attach_payload(test_payload()));
  const Eigen::Index n = 7;
  std::mt19937 rng(test::test_seed() + 21);
  for (int s = 0; s < kSamples; ++s) {
    const Vector q = test::random_configuration(rng, *loaded);
    const Vector qd = test::random_vector(rng, n, 2.0), qdd = test::random_vector(rng, n, 5.0);
    Matrix M1(n, n), M2(n, n);
    Vector h1(n), h2(n), t1(n), t2(n);
    loaded->mass_matrix(q, M1);
    reference->mass_matrix(q, M2);
    loaded->bias(q, qd, h1);
    reference->bias(q, qd, h2);
    loaded->inverse_dynamics(q, qd, qdd, t1);
    reference->inverse_dynamics(q, qd, qdd, t2);
    EXPECT_TRUE(near(M1, M2, {1e-12, 1e-12}));
    EXPECT_TRUE(near(h1, h2, {1e-11, 1e-12}));
    EXPECT_TRUE(near(t1, t2, {1e-11, 1e-12}));
    EXPECT_TRUE(near(loaded->potential_energy(q), reference->potential_energy(q), {1e-11, 0.0}));
  }
  // what mj_setConst derives, as the compiler derived it for the file with the body
  const mjModel* a = loaded->mj_model();
  const mjModel* b = reference->mj_model();
  ASSERT_EQ(b->nbody, a->nbody + 1);  // the payload body comes last, after link7
  for (int i = 0; i < a->nbody; ++i)
    EXPECT_TRUE(near(a->body_subtreemass[i], b->body_subtreemass[i], {1e-13, 0.0})) << i;
  for (int i = 0; i < a->nv; ++i) {
    EXPECT_TRUE(near(a->dof_M0[i], b->dof_M0[i], {1e-13, 1e-12})) << i;
    EXPECT_TRUE(near(a->dof_invweight0[i], b->dof_invweight0[i], {1e-12, 1e-10})) << i;
  }
  for (int i = 0; i < a->nu; ++i)
    EXPECT_TRUE(near(a->actuator_acc0[i], b->actuator_acc0[i], {1e-12, 1e-10})) << i;
  EXPECT_TRUE(near(a->stat.meaninertia, b->stat.meaninertia, {1e-13, 1e-12}));
  // MuJoCo's own step (the plant's path) from the same state with the same torque
  mjData* da = loaded->mj_data();
  mjData* db = reference->mj_data();
  const Vector q0 = test::random_configuration(rng, *loaded);
  for (mjData* dd : {da, db}) {
    std::copy(q0.data(), q0.data() + n, dd->qpos);
    for (int i = 0; i < n; ++i) dd->qfrc_applied[i] = 3.0 * std::sin(i + 1.0);
  }
  for (int k = 0; k < 200; ++k) {
    mj_step(a, da);
    mj_step(b, db);
  }
  EXPECT_TRUE(near(Eigen::Map<const Vector>(da->qpos, n), Eigen::Map<const Vector>(db->qpos, n),
                   {1e-10, 0.0}));
  EXPECT_TRUE(near(Eigen::Map<const Vector>(da->qvel, n), Eigen::Map<const Vector>(db->qvel, n),
                   {1e-9, 0.0}));
}

TEST(MujocoPayload, PointMassAtTheSiteOfPlanar2EqualsTheAnalyticArm) {
  auto mj = planar2();
  PlanarArmParams p;
  p.lengths = Vector{{1.0, 0.8}};
  p.masses = Vector{{2.0, 1.5}};
  Payload load;
  load.mass = 0.6;
  load.offset = Eigen::Vector3d(0.12, 0.0, 0.0);  // along link 2, beyond the tip
  load.inertia = Eigen::Vector3d(1e-4, 2e-4, 3e-4).asDiagonal();
  p.payload = load;
  ASSERT_FALSE(mj->attach_payload(load));
  PlanarArm arm(p);
  std::mt19937 rng(test::test_seed() + 22);
  for (int s = 0; s < 20; ++s) {
    const Vector q = test::random_vector(rng, 2, M_PI), qd = test::random_vector(rng, 2, 3.0);
    Matrix M1(2, 2), M2(2, 2);
    Vector h1(2), h2(2), g1(2), g2(2);
    mj->mass_matrix(q, M1);
    arm.mass_matrix(q, M2);
    mj->bias(q, qd, h1);
    arm.bias(q, qd, h2);
    mj->gravity(q, g1);
    arm.gravity(q, g2);
    EXPECT_TRUE(near(M1, M2, {1e-9, 0.0}));
    EXPECT_TRUE(near(h1, h2, {1e-9, 0.0}));
    EXPECT_TRUE(near(g1, g2, {1e-9, 0.0}));
    EXPECT_TRUE(near(mj->potential_energy(q), arm.potential_energy(q), {1e-9, 0.0}));
  }
}

TEST(MujocoPayload, OnASimpleBodyTheFlagsFollow) {
  // a slide-slide-hinge body child of the world is "simple" (diagonal M, copied from dof_M0);
  // a payload off its origin moves its centre, so M couples the slides with the hinge: the model
  // must stop treating it as simple and equal the file with the payload as a body
  test::ScratchDir dir("mujoco_payload");
  const std::string head = R"(<mujoco model="puck"><option gravity="0 0 -9.81"/><worldbody>
    <body name="puck"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/>
      <joint type="hinge" axis="0 0 1"/>
      <inertial mass="2" pos="0 0 0" diaginertia="0.1 0.1 0.2"/><site name="ee" pos="0.3 0 0"/>)";
  const std::string tail = "</body></worldbody></mujoco>";
  const std::string base_file = (dir / "puck.xml").string();
  const std::string body_file = (dir / "puck_payload.xml").string();
  std::ofstream(base_file) << head + tail;
  std::ofstream(body_file) << head +
                                  R"(<body pos="0.3 0 0"><inertial mass="0.5" pos="0 0.1 0"
                                  diaginertia="0.01 0.01 0.01"/></body>)" +
                                  tail;
  auto loaded = MujocoModel::load(base_file);
  auto reference = MujocoModel::load(body_file);
  ASSERT_EQ(loaded->mj_model()->body_simple[1], 1);
  Payload load;
  load.mass = 0.5;
  load.offset = Eigen::Vector3d(0.0, 0.1, 0.0);
  load.inertia = 0.01 * Eigen::Matrix3d::Identity();
  ASSERT_FALSE(loaded->attach_payload(load));
  EXPECT_EQ(loaded->mj_model()->body_simple[1], 0);
  EXPECT_EQ(loaded->mj_model()->body_sameframe[1], 0);
  EXPECT_EQ(loaded->mj_model()->dof_simplenum[0], 0);
  EXPECT_EQ(reference->mj_model()->dof_simplenum[0], 0);
  for (double angle : {0.0, 0.7, -2.0}) {
    const Vector q{{0.1, -0.2, angle}};
    Matrix M1(3, 3), M2(3, 3);
    loaded->mass_matrix(q, M1);
    reference->mass_matrix(q, M2);
    EXPECT_TRUE(near(M1, M2, {1e-14, 1e-13})) << angle;
    EXPECT_NE(M1(0, 2), 0.0);
  }
}

TEST(MujocoPayload, NoPayloadIsBitIdentical) {
  auto bare = panda();
  auto zero = panda();
  Payload none;
  none.offset = Eigen::Vector3d(0.1, 0.2, 0.3);  // no mass: the offset does not matter
  ASSERT_FALSE(zero->attach_payload(none));
  const mjModel* a = bare->mj_model();
  const mjModel* b = zero->mj_model();
  ASSERT_EQ(a->nbuffer, b->nbuffer);
  EXPECT_EQ(std::memcmp(a->buffer, b->buffer, static_cast<std::size_t>(a->nbuffer)), 0);
  EXPECT_EQ(std::memcmp(&a->stat, &b->stat, sizeof(a->stat)), 0);
  const Vector q = Vector::LinSpaced(7, 0.3, -0.5), qd = Vector::LinSpaced(7, 1.0, -2.0);
  Matrix M1(7, 7), M2(7, 7);
  Vector h1(7), h2(7);
  bare->mass_matrix(q, M1);
  zero->mass_matrix(q, M2);
  bare->bias(q, qd, h1);
  zero->bias(q, qd, h2);
  EXPECT_EQ(M1, M2);
  EXPECT_EQ(h1, h2);
}

TEST(MujocoPayload, CloneKeepsThePayload) {
  auto loaded = panda();
  ASSERT_FALSE(loaded->attach_payload(test_payload()));
  auto copy = loaded->clone();
  const Vector q = Vector::LinSpaced(7, 0.3, -0.5);
  Vector g1(7), g2(7);
  loaded->gravity(q, g1);
  copy->gravity(q, g2);
  EXPECT_EQ(g1, g2);
}

TEST(MujocoPayload, ErrorsNameTheKeyAndChangeNothing) {
  auto error = [](MujocoModel& m, const Payload& p) {
    auto e = m.attach_payload(p);
    return e ? e->message : std::string("(attached)");
  };
  auto m = panda();
  const double mass = total_mass(m->mj_model());
  Payload p;
  p.mass = -2.0;
  EXPECT_EQ(error(*m, p), "payload_mass = -2 must be >= 0 and finite");
  p.mass = 1.0;
  p.inertia(0, 0) = std::nan("");
  EXPECT_EQ(error(*m, p), "payload_inertia[0] = nan must be finite");
  EXPECT_EQ(total_mass(m->mj_model()), mass);
  // no end effector
  MujocoModelOptions none;
  none.ee_site = "no_such_site";
  auto headless = MujocoModel::load(kRobots + "planar2.xml", none);
  p = Payload{};
  p.mass = 1.0;
  EXPECT_EQ(error(*headless, p),
            "payload_mass = 1 needs an end effector: the model has no site 'no_such_site' and no "
            "ee_body is given");
  // the end effector on the world body
  TempFile file("robosmc_model_test_world_site.xml", R"(<mujoco model="w"><worldbody>
    <site name="ee" pos="1 0 0"/><body><joint type="hinge"/>
    <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)");
  auto world = MujocoModel::load(file.path.string());
  EXPECT_EQ(error(*world, p),
            "payload_mass = 1: the end effector is on the world body, where a payload does not "
            "move");
  // ee_body: the payload in the body frame
  MujocoModelOptions body = none;
  body.ee_body = "link2";
  auto on_body = MujocoModel::load(kRobots + "planar2.xml", body);
  p.offset = Eigen::Vector3d(0.8, 0.0, 0.0);  // at the tip of link 2, as the site
  ASSERT_FALSE(on_body->attach_payload(p));
  auto on_site = planar2();
  p.offset.setZero();
  ASSERT_FALSE(on_site->attach_payload(p));
  Vector g1(2), g2(2);
  on_body->gravity(Vector{{0.3, 0.4}}, g1);
  on_site->gravity(Vector{{0.3, 0.4}}, g2);
  EXPECT_TRUE(near(g1, g2, {1e-13, 0.0}));
}

// ---- options and errors -------------------------------------------------------------------------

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
