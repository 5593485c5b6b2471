// The payload's mass properties: the parallel-axis sum against closed forms, its frame
// covariance, and the validation messages.
#include "robosmc/model/payload.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using test::near;

std::string message(const Payload& p) {
  auto e = p.validate();
  return e ? e->message : std::string("(valid)");
}

TEST(Payload, TwoPointMassesClosedForm) {
  // 1 kg at x = 1 and 3 kg at x = −1: centre at −0.5, I = μ d² about y and z with the reduced
  // mass μ = 3/4 and d = 2, nothing about the line joining them
  MassProperties a{1.0, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Matrix3d::Zero()};
  MassProperties b{3.0, Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Matrix3d::Zero()};
  const MassProperties c = combine(a, b);
  EXPECT_EQ(c.mass, 4.0);
  EXPECT_TRUE(near(c.com, Eigen::Vector3d(-0.5, 0.0, 0.0), {1e-15}));
  EXPECT_TRUE(
      near(c.inertia, Eigen::Vector3d(0.0, 3.0, 3.0).asDiagonal().toDenseMatrix(), {1e-15}));
}

TEST(Payload, RodPlusTipMassClosedForm) {
  // a uniform rod (m = 2, l = 1, centre at 0.5, I = m l²/12 about y and z) and 0.5 kg at its tip:
  // centre (2·0.5 + 0.5·1)/2.5 = 0.6; I_zz = 1/6 + 2·0.1² + 0.5·0.4² = 0.26667
  MassProperties rod{2.0, Eigen::Vector3d(0.5, 0.0, 0.0),
                     Eigen::Vector3d(0.0, 1.0 / 6.0, 1.0 / 6.0).asDiagonal()};
  MassProperties tip{0.5, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Matrix3d::Zero()};
  const MassProperties c = combine(rod, tip);
  EXPECT_TRUE(near(c.com.x(), 0.6, {1e-15}));
  EXPECT_TRUE(near(c.inertia(2, 2), 1.0 / 6.0 + 0.02 + 0.08, {1e-15}));
  EXPECT_TRUE(near(c.inertia(1, 1), c.inertia(2, 2), {1e-15}));
  EXPECT_TRUE(near(c.inertia(0, 0), 0.0, {1e-15}));
}

TEST(Payload, CombineIsFrameCovariant) {
  // rotating and shifting both bodies rotates and shifts the union
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -0.1, 2.0);
  Eigen::Matrix3d Ia;
  Ia << 0.04, 0.001, -0.002, 0.001, 0.05, 0.003, -0.002, 0.003, 0.03;
  MassProperties a{1.7, Eigen::Vector3d(0.1, 0.2, -0.3), Ia};
  MassProperties b{0.6, Eigen::Vector3d(-0.4, 0.0, 0.25),
                   Eigen::Vector3d(1e-3, 2e-3, 2.5e-3).asDiagonal()};
  const MassProperties c = combine(a, b);
  MassProperties ra{a.mass, R * a.com + t, R * a.inertia * R.transpose()};
  MassProperties rb{b.mass, R * b.com + t, R * b.inertia * R.transpose()};
  const MassProperties rc = combine(ra, rb);
  EXPECT_TRUE(near(rc.com, Eigen::Vector3d(R * c.com + t), {1e-15, 1e-14}));
  EXPECT_TRUE(near(rc.inertia, Eigen::Matrix3d(R * c.inertia * R.transpose()), {1e-15, 1e-13}));
}

TEST(Payload, ValidateNamesTheKeyAndTheRule) {
  Payload p;
  EXPECT_EQ(message(p), "(valid)");
  EXPECT_TRUE(p.empty());
  p.mass = -1.0;
  EXPECT_EQ(message(p), "payload_mass = -1 must be >= 0 and finite");
  p.mass = std::nan("");
  EXPECT_EQ(message(p), "payload_mass = nan must be >= 0 and finite");
  p = Payload{};
  p.mass = 1.0;
  p.offset.y() = INFINITY;
  EXPECT_EQ(message(p), "payload_offset[1] = inf must be finite");
  p = Payload{};
  p.mass = 1.0;
  p.inertia(0, 1) = 1e-3;
  EXPECT_EQ(message(p),
            "payload_inertia must be symmetric (about the payload's centre, end-effector frame)");
  p.inertia(1, 0) = 1e-3;
  EXPECT_EQ(message(p).find("payload_inertia has principal moments (-0.001"), 0u) << message(p);
  p.inertia = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();  // 3 > 1 + 1: no rigid body
  EXPECT_EQ(message(p),
            "payload_inertia has principal moments (1, 1, 3): each must be >= 0 and at most the "
            "sum of the other two (a rigid body)");
  p.inertia = Eigen::Vector3d(1.0, 1.0, 2.0).asDiagonal();  // a thin disc: the limit, allowed
  EXPECT_EQ(message(p), "(valid)");
  p.mass = 0.0;
  EXPECT_EQ(message(p), "payload_inertia must be 0 when payload_mass = 0 (no payload)");
  p = Payload{};
  p.offset = Eigen::Vector3d(1.0, 2.0, 3.0);  // no mass: the offset does not matter
  EXPECT_EQ(message(p), "(valid)");
  EXPECT_TRUE(p.empty());
}

}  // namespace
}  // namespace robosmc
