// MujocoModel with a payload at its end effector (attach_payload): cross-checks against the same
// payload written into the MJCF file as a body, closed forms of the gravity change, the analytic
// planar arm, and bad input.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "model/model_checks.hpp"
#include "model/mujoco_robots.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/payload.hpp"
#include "robosmc/model/planar_arm.hpp"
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
  const std::string original = test::read_file(kRobots + "panda_arm_torque.xml");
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

}  // namespace
}  // namespace robosmc
