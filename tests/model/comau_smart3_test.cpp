// The COMAU SMART3-S2 stand-in: the kinematics (29), its mapping onto PlanarArm's convention,
// gravity in the vertical plane and the friction in the plant.
#include "robosmc/model/comau_smart3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

const Vector kLengths{{0.59, 0.66, 0.095}};

TEST(ComauSmart3, NamesItselfInOutputs) {
  // summary.json's "plant" and the compare matrix say which arm this is, not "planar_arm(3)"
  EXPECT_EQ(PlanarArm(comau_smart3_params()).name(), "comau_smart3");
  EXPECT_EQ(PlanarArm(PlanarArmParams::uniform(3)).name(), "planar_arm(3)");
}

TEST(ComauSmart3, KinematicsAtKnownPoses) {
  // q = 0: the arm stands upright along +y
  EXPECT_TRUE(near(comau_smart3_pose(kLengths, Vector::Zero(3)),
                   Eigen::Vector3d(0.0, 0.59 + 0.66 + 0.095, 0.0), {1e-15}));
  // q1 = π/2 lays the whole arm along −x (eq. (29): p_x = −l1 sin q1 − ...)
  EXPECT_TRUE(near(comau_smart3_pose(kLengths, Vector{{M_PI / 2, 0.0, 0.0}}),
                   Eigen::Vector3d(-(0.59 + 0.66 + 0.095), 0.0, M_PI / 2), {1e-15}));
  // an elbow: link 1 up, link 2 along −x, link 3 back up
  EXPECT_TRUE(near(comau_smart3_pose(kLengths, Vector{{0.0, M_PI / 2, -M_PI / 2}}),
                   Eigen::Vector3d(-0.66, 0.59 + 0.095, 0.0), {1e-15}));
}

TEST(ComauSmart3, PlanarArmFrameMapsOntoThePapersFrameWithoutAnOffset) {
  PlanarArm arm(comau_smart3_params());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int k = 0; k < 50; ++k) {
    const Vector q{{angle(rng), angle(rng), angle(rng)}};
    const Eigen::Vector3d tip = arm.end_effector_position(q);
    const Eigen::Vector3d pose = comau_smart3_pose(kLengths, q);
    EXPECT_TRUE(near(comau_from_arm_frame(tip.head<2>()), pose.head<2>(), {1e-14}));
    EXPECT_DOUBLE_EQ(q.sum(), pose.z());  // φ = q1 + q2 + q3 is the arm's last absolute angle
  }
}

// V = |g| Σ m_k y_k in the paper's frame (y up), the links' centres at l/2
double potential_in_papers_frame(const Vector& q) {
  const Vector m{{20.0, 12.0, 3.0}};
  double angle = 0.0, y_joint = 0.0, v = 0.0;
  for (int k = 0; k < 3; ++k) {
    angle += q[k];
    v += 9.81 * m[k] * (y_joint + 0.5 * kLengths[k] * std::cos(angle));
    y_joint += kLengths[k] * std::cos(angle);
  }
  return v;
}

TEST(ComauSmart3, GravityActsAlongThePapersMinusY) {
  PlanarArm arm(comau_smart3_params());
  Vector g(3);
  arm.gravity(Vector::Zero(3), g);  // upright: an equilibrium
  EXPECT_TRUE(near(g, Vector::Zero(3), {1e-12}));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double d = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Vector q{{angle(rng), angle(rng), angle(rng)}};
    arm.gravity(q, g);
    for (int i = 0; i < 3; ++i) {
      Vector qp = q, qm = q;
      qp[i] += d;
      qm[i] -= d;
      const double dv = (potential_in_papers_frame(qp) - potential_in_papers_frame(qm)) / (2 * d);
      EXPECT_TRUE(near(g[i], dv, {1e-6, 1e-8})) << "joint " << i;
    }
  }
  // q1 = π/2: the arm lies along −x and gravity pulls it further down (towards larger q1)
  arm.gravity(Vector{{M_PI / 2, 0.0, 0.0}}, g);
  const double moment = 9.81 * (20.0 * 0.295 + 12.0 * (0.59 + 0.33) + 3.0 * (1.25 + 0.0475));
  EXPECT_TRUE(near(g[0], -moment, {1e-9, 1e-12}));
}

TEST(ComauSmart3, StandInFrictionAndInertiaAreInThePlant) {
  PlanarArm arm(comau_smart3_params());
  EXPECT_TRUE(near(arm.viscous_friction(), Vector{{10.0, 10.0, 3.0}}, {0.0}));
  EXPECT_TRUE(near(arm.coulomb_friction(), Vector{{10.0, 10.0, 3.0}}, {0.0}));
  Vector f(3);
  arm.friction(Vector{{0.5, -2.0, 0.0}}, f);
  EXPECT_TRUE(near(f, Vector{{10.0 * 0.5 + 10.0, -20.0 - 10.0, 0.0}}, {1e-12}));
  // M_33 = I_3 + m_3 (l_3/2)² + J_3 = m l²/3 + 1
  Matrix M(3, 3);
  arm.mass_matrix(Vector::Zero(3), M);
  EXPECT_TRUE(near(M(2, 2), 3.0 * 0.095 * 0.095 / 3.0 + 1.0, {1e-12}));
}

}  // namespace
}  // namespace robosmc
