// Baseline controllers against their closed forms, and the real-time contract of the base class.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/control/zero_torque.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/tolerance.hpp"
#include "support/float_build.hpp"

namespace robosmc {
namespace {

using test::near;
using test::Tolerance;

std::unique_ptr<RobotModel> arm() {
  return std::make_unique<PlanarArm>(PlanarArmParams::uniform(2, 0.8, 1.5));
}

struct Sample {
  JointState x{2};
  Reference r{2};
  Sample() {
    x.q << 0.3, -0.2;
    x.qdot << 0.5, 1.0;
    r.q << 0.4, 0.1;
    r.qdot << -0.2, 0.3;
    r.qddot << 1.0, -2.0;
  }
};

// The PD law's rounding in the float build (docs/float.md), to first order in u = 2^-24: the
// gains and the four inputs rounded on entry (u each), then the two differences, the two products
// and the sum (u of each result): u (kp (|q_d| + |q|) + kd (|q̇_d| + |q̇|)) + 4 u (kp |e| + kd |ė|),
// the largest over the joints. The double build keeps its 1e-12.
double pd_tolerance(const Sample& s, double kp, double kd) {
  if (!test::kFloatBuild) return 1e-12;
  const Vector in = kp * (s.r.q.cwiseAbs() + s.x.q.cwiseAbs()) +
                    kd * (s.r.qdot.cwiseAbs() + s.x.qdot.cwiseAbs());
  const Vector law = kp * (s.r.q - s.x.q).cwiseAbs() + kd * (s.r.qdot - s.x.qdot).cwiseAbs();
  return test::kRealRoundoff * (in + 4.0 * law).maxCoeff();
}

TEST(PdController, MatchesTheClosedForm) {
  PdParams p;
  p.kp = Vector::Constant(2, 100.0);
  p.kd = Vector::Constant(2, 10.0);
  PdController pd;
  ASSERT_FALSE(pd.configure(p));
  Sample s;
  pd.reset(s.x, 0.0);
  Vector tau(2);
  EXPECT_EQ(pd.update({0.0, s.x, s.r}, tau), Status::ok);
  Vector expected = 100.0 * (s.r.q - s.x.q) + 10.0 * (s.r.qdot - s.x.qdot);
  EXPECT_TRUE(near(tau, expected, {pd_tolerance(s, 100.0, 10.0)}));
}

TEST(PdController, GravityCompensationAddsTheModelsGravity) {
  PdParams p;
  p.kp = Vector::Constant(2, 100.0);
  p.kd = Vector::Constant(2, 10.0);
  p.gravity_compensation = true;
  PdController pd;
  ASSERT_FALSE(pd.configure(p, arm()));
  Sample s;
  Vector tau(2), g(2);
  pd.reset(s.x, 0.0);
  ASSERT_EQ(pd.update({0.0, s.x, s.r}, tau), Status::ok);
  arm()->gravity(s.x.q, g);
  Vector expected = 100.0 * (s.r.q - s.x.q) + 10.0 * (s.r.qdot - s.x.qdot) + g;
  // g(q) is the model's, in double in both builds; its sum with the law's float torque is double
  EXPECT_TRUE(near(tau, expected, {pd_tolerance(s, 100.0, 10.0)}));
}

TEST(PdController, ValidationNamesTheGainAndIndex) {
  PdParams p;
  p.kp = Vector::Constant(2, 100.0);
  p.kd = Vector::Constant(2, 10.0);
  p.kd[1] = -1.0;
  PdController pd;
  auto err = pd.configure(p);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "kd[1] = -1 must be >= 0 and finite");
  p.kd[1] = 1.0;
  p.gravity_compensation = true;
  err = pd.configure(p);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("needs a model"), std::string::npos);
  EXPECT_FALSE(pd.configured());
}

TEST(ComputedTorque, EqualsTheInverseDynamicsOfTheCommandedAcceleration) {
  ROBOSMC_SKIP_IN_FLOAT_BUILD("the commanded acceleration is float; the test checks it through the model's inverse and forward dynamics to 1e-10");
  ComputedTorqueParams p;
  p.kp = Vector::Constant(2, 400.0);
  p.kd = Vector::Constant(2, 40.0);
  ComputedTorqueController ct;
  ASSERT_FALSE(ct.configure(p, arm()));
  Sample s;
  ct.reset(s.x, 0.0);
  Vector tau(2), expected(2);
  ASSERT_EQ(ct.update({0.0, s.x, s.r}, tau), Status::ok);
  const Vector a = s.r.qddot + 400.0 * (s.r.q - s.x.q) + 40.0 * (s.r.qdot - s.x.qdot);
  Matrix M(2, 2);
  Vector h(2);
  auto model = arm();
  model->mass_matrix(s.x.q, M);
  model->bias(s.x.q, s.x.qdot, h);
  expected = M * a + h;
  EXPECT_TRUE(near(tau, expected, {1e-10}));
  // and the model's forward dynamics of that torque is the commanded acceleration
  Vector qdd(2);
  model->forward_dynamics(s.x.q, s.x.qdot, tau, qdd);
  EXPECT_TRUE(near(qdd, a, {1e-9}));
}

TEST(ComputedTorque, RejectsAMissingModel) {
  ComputedTorqueController ct;
  ComputedTorqueParams p;
  p.kp = Vector::Constant(2, 1.0);
  p.kd = Vector::Constant(2, 1.0);
  EXPECT_TRUE(ct.configure(p, nullptr));
}

TEST(Controller, NonFiniteMeasurementHoldsTheLastFiniteCommand) {
  PdParams p;
  p.kp = Vector::Constant(2, 100.0);
  p.kd = Vector::Constant(2, 10.0);
  PdController pd;
  ASSERT_FALSE(pd.configure(p));
  Sample s;
  pd.reset(s.x, 0.0);
  Vector good(2), tau(2);
  ASSERT_EQ(pd.update({0.0, s.x, s.r}, good), Status::ok);
  double t = 0.0;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    JointState broken = s.x;
    broken.q[1] = bad;
    tau.setConstant(123.0);
    EXPECT_EQ(pd.update({t += 0.001, broken, s.r}, tau), Status::input_not_finite);
    EXPECT_TRUE(near(tau, good, {0.0}));
    Reference broken_ref = s.r;
    broken_ref.qdddot[0] = bad;
    EXPECT_EQ(pd.update({t += 0.001, s.x, broken_ref}, tau), Status::input_not_finite);
    EXPECT_TRUE(near(tau, good, {0.0}));
  }
  // it recovers as soon as the input is finite again
  s.x.q[0] += 0.1;
  EXPECT_EQ(pd.update({t += 0.001, s.x, s.r}, tau), Status::ok);
  EXPECT_FALSE(near(tau, good, {1e-6}));
}

TEST(Controller, NonFiniteLawHoldsTheLastCommand) {
  // a huge gain times a huge error overflows to inf: the law's output is rejected
  PdParams p;
  p.kp = Vector::Constant(2, std::numeric_limits<Real>::max());  // a gain that fits Real
  p.kd = Vector::Constant(2, 0.0);
  PdController pd;
  ASSERT_FALSE(pd.configure(p));
  Sample s;
  pd.reset(s.x, 0.0);
  Vector tau(2);
  s.r.q = s.x.q;  // zero error: finite command 0
  ASSERT_EQ(pd.update({0.0, s.x, s.r}, tau), Status::ok);
  s.r.q << 1e300, 0.0;
  EXPECT_EQ(pd.update({0.001, s.x, s.r}, tau), Status::output_not_finite);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_TRUE(near(tau, Vector::Zero(2), {0.0}));
}

TEST(Controller, WrongSizesReturnSizeMismatchAndWriteNothingPastTheEnd) {
  PdParams p;
  p.kp = Vector::Constant(2, 100.0);
  p.kd = Vector::Constant(2, 10.0);
  PdController pd;
  ASSERT_FALSE(pd.configure(p));
  Sample s;
  pd.reset(s.x, 0.0);
  Vector good(2);
  ASSERT_EQ(pd.update({0.0, s.x, s.r}, good), Status::ok);
  // a tau of the wrong size, inside a larger buffer: not one element of the buffer is written
  for (Eigen::Index size : {0, 1, 3}) {
    Vector buffer = Vector::Constant(4, 7.0);
    EXPECT_EQ(pd.update({0.001, s.x, s.r}, buffer.head(size)), Status::size_mismatch) << size;
    EXPECT_TRUE(near(buffer, Vector::Constant(4, 7.0), {0.0})) << size;
  }
  // any input of the wrong size: the last finite command is held
  const auto shorten = [](Vector& v) { v = Vector(v.head(1)); };
  for (int which = 0; which < 6; ++which) {
    JointState x = s.x;
    Reference r = s.r;
    Vector* inputs[] = {&x.q, &x.qdot, &r.q, &r.qdot, &r.qddot, &r.qdddot};
    shorten(*inputs[which]);
    Vector tau = Vector::Constant(2, 123.0);
    EXPECT_EQ(pd.update({0.001, x, r}, tau), Status::size_mismatch) << which;
    EXPECT_TRUE(near(tau, good, {0.0})) << which;
  }
  // and a longer one too
  JointState longer(3);
  Vector tau(2);
  EXPECT_EQ(pd.update({0.001, longer, s.r}, tau), Status::size_mismatch);
  EXPECT_TRUE(near(tau, good, {0.0}));
}

TEST(Controller, UpdateBeforeConfigureCommandsZero) {
  PdController pd;
  Sample s;
  Vector tau = Vector::Constant(2, 5.0);
  EXPECT_EQ(pd.update({0.0, s.x, s.r}, tau), Status::not_configured);
  EXPECT_TRUE(near(tau, Vector::Zero(2), {0.0}));
}

TEST(ZeroTorque, CommandsZero) {
  ZeroTorqueController z;
  ASSERT_FALSE(z.configure(2));
  EXPECT_TRUE(z.configure(0));
  Sample s;
  Vector tau = Vector::Constant(2, 5.0);
  z.reset(s.x, 0.0);
  EXPECT_EQ(z.update({0.0, s.x, s.r}, tau), Status::ok);
  EXPECT_TRUE(near(tau, Vector::Zero(2), {0.0}));
}

}  // namespace
}  // namespace robosmc
