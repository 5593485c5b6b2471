// JointDifferentiators: one LevantDifferentiator per joint, vectors in and out; a wrong-size
// sample is refused without being read.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "robosmc/estimation/levant_differentiator.hpp"

namespace {

using robosmc::DifferentiatorDiscretization;
using robosmc::JointDifferentiators;
using robosmc::LevantDifferentiator;
using robosmc::LevantParams;
using robosmc::Status;
using Vector = robosmc::RealVector;  // JointDifferentiators computes in Real (docs/float.md)

constexpr auto kImplicit = DifferentiatorDiscretization::implicit_euler;

LevantParams params(int n, double L, double tau) {
  LevantParams p;
  p.order = n;
  p.lipschitz = L;
  p.sample_time = tau;
  p.discretization = kImplicit;
  return p;
}

LevantDifferentiator make(const LevantParams& p) {
  LevantDifferentiator d;
  const auto e = d.configure(p);
  EXPECT_FALSE(e) << e->message;
  return d;
}

TEST(JointDifferentiators, EachJointIsTheScalarDifferentiator) {
  const auto p = params(2, 1.1, 1e-3);
  JointDifferentiators joints;
  EXPECT_EQ(joints.configure(p, 0)->message, "dof = 0 must be >= 1");
  ASSERT_FALSE(joints.configure(p, 2));
  std::vector<LevantDifferentiator> scalar(2, make(p));
  Vector q0(2), qd0(2), qdd0(2);
  q0 << -0.785, 0.785;
  qd0 << 0.0, 0.0;
  qdd0 << -22.1, 5.7;  // Galicki 2015: y_1(0) = q̇(0), y_2(0) = q̈(0)
  const std::vector<Vector> init = {qd0, qdd0};
  joints.reset(q0, init);
  for (int j = 0; j < 2; ++j)
    scalar[std::size_t(j)].reset(q0[j], std::vector<robosmc::Real>{0, qdd0[j]});
  EXPECT_EQ(joints.z(2), qdd0);
  Vector q(2);
  for (int k = 1; k <= 500; ++k) {
    const double t = k * 1e-3;
    q << std::cos(t) - 1.785, std::sin(t) + 0.785;
    if (k == 250) q[1] = std::numeric_limits<double>::quiet_NaN();  // holds joint 1 only
    EXPECT_EQ(joints.update(q, 50.0), k == 250 ? Status::input_not_finite : Status::ok) << k;
    for (int j = 0; j < 2; ++j) (void)scalar[std::size_t(j)].update(q[j], 50.0);
  }
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(joints.z(i)[j], scalar[std::size_t(j)].z(i));
  EXPECT_EQ(joints.joint(1).non_finite_inputs(), 1u);
  EXPECT_EQ(joints.z(3).size(), 2);
  EXPECT_EQ(joints.z(3), Vector::Zero(2));
}

TEST(JointDifferentiators, AWrongSizeSampleIsRefusedAndHoldsEveryJoint) {
  JointDifferentiators joints;
  EXPECT_EQ(joints.update(Vector::Zero(2)), Status::not_configured);
  ASSERT_FALSE(joints.configure(params(2, 1.1, 1e-3), 2));
  joints.reset(Vector::Constant(2, 0.5));
  ASSERT_EQ(joints.update(Vector::Constant(2, 0.6)), Status::ok);
  const Vector z0 = joints.z(0), z1 = joints.z(1);
  for (Eigen::Index size : {0, 1, 3}) {
    // the sample is never read: a short one would be read past its end
    EXPECT_EQ(joints.update(Vector::Constant(size, 9.0)), Status::size_mismatch) << size;
    EXPECT_EQ(joints.status(), Status::size_mismatch);
    EXPECT_EQ(joints.z(0), z0);
    EXPECT_EQ(joints.z(1), z1);
    EXPECT_EQ(joints.joint(0).steps(), 1u);
  }
  EXPECT_EQ(joints.update(Vector::Constant(2, 0.7)), Status::ok);
}

}  // namespace
