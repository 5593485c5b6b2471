#include "robosmc/sim/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/alloc_counter.hpp"
#include "support/tolerance.hpp"

namespace robosmc {
namespace {

using robosmc::test::near;
using robosmc::test::Tolerance;

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

Reference at(const Trajectory& traj, double t) {
  Reference ref(traj.dof());
  traj.evaluate(t, ref);
  return ref;
}

PointToPointParams point_to_point() {
  PointToPointParams p;
  p.q0 = vec({0.2, -1.0});
  p.q1 = vec({1.4, 0.5});
  p.t0 = 0.5;
  p.duration = 2.0;
  return p;
}

SinusoidParams sinusoid() {
  SinusoidParams p;
  p.offset = vec({0.1, -0.3});
  p.amplitude = vec({0.5, 1.2});
  p.omega = vec({2.0, 0.7});
  p.phase = vec({0.3, -1.0});
  return p;
}

// two joints, five knots with uneven spacing, a local extremum and a flat side
ViaPointParams via_points() {
  ViaPointParams p;
  p.times = {0.0, 0.7, 1.5, 2.0, 3.2};
  p.points.resize(2, 5);
  p.points << 0.0, 0.8, 0.3, 0.3, 1.0,  //
      1.0, 1.5, 2.5, 2.7, 2.0;
  return p;
}

void expect_hold(const Reference& ref, const Vector& q) {
  EXPECT_TRUE(near(ref.q, q, Tolerance{1e-15}));
  EXPECT_TRUE(near(ref.qdot, Vector::Zero(q.size()), Tolerance{0.0}));
  EXPECT_TRUE(near(ref.qddot, Vector::Zero(q.size()), Tolerance{0.0}));
  EXPECT_TRUE(near(ref.qdddot, Vector::Zero(q.size()), Tolerance{0.0}));
}

// ---- closed forms ------------------------------------------------------------------------------

TEST(ConstantTrajectory, HoldsWithZeroDerivatives) {
  ConstantTrajectory traj({vec({0.5, -2.0, 3.0})});
  EXPECT_EQ(traj.dof(), 3);
  EXPECT_EQ(traj.duration(), 0.0);
  for (double t : {-1.0, 0.0, 7.5}) expect_hold(at(traj, t), vec({0.5, -2.0, 3.0}));
}

TEST(CubicTrajectory, MatchesClosedFormWithDerivativesAndHolds) {
  const PointToPointParams p = point_to_point();
  CubicTrajectory traj(p);
  EXPECT_EQ(traj.duration(), 2.5);
  const Vector delta = p.q1 - p.q0;
  const double T = p.duration;
  for (double tau : {0.0, 0.1, 0.25, 0.5, 0.8, 0.999}) {
    SCOPED_TRACE(tau);
    const Reference ref = at(traj, p.t0 + tau * T);
    const Tolerance tol{1e-14, 1e-13};
    EXPECT_TRUE(near(ref.q, p.q0 + delta * (3 * tau * tau - 2 * tau * tau * tau), tol));
    EXPECT_TRUE(near(ref.qdot, delta * (6 * tau - 6 * tau * tau) / T, tol));
    EXPECT_TRUE(near(ref.qddot, delta * (6 - 12 * tau) / (T * T), tol));
    EXPECT_TRUE(near(ref.qdddot, delta * (-12.0) / (T * T * T), tol));
  }
  expect_hold(at(traj, p.t0 - 0.3), p.q0);
  expect_hold(at(traj, p.t0 + T), p.q1);
  expect_hold(at(traj, 100.0), p.q1);
}

TEST(QuinticTrajectory, MatchesClosedFormWithDerivativesAndHolds) {
  const PointToPointParams p = point_to_point();
  QuinticTrajectory traj(p);
  EXPECT_EQ(traj.duration(), 2.5);
  const Vector delta = p.q1 - p.q0;
  const double T = p.duration;
  for (double tau : {0.0, 0.1, 0.25, 0.5, 0.8, 0.999}) {
    SCOPED_TRACE(tau);
    const Reference ref = at(traj, p.t0 + tau * T);
    const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
    const Tolerance tol{1e-14, 1e-13};
    EXPECT_TRUE(near(ref.q, p.q0 + delta * (10 * t3 - 15 * t4 + 6 * t5), tol));
    EXPECT_TRUE(near(ref.qdot, delta * (30 * t2 - 60 * t3 + 30 * t4) / T, tol));
    EXPECT_TRUE(near(ref.qddot, delta * (60 * tau - 180 * t2 + 120 * t3) / (T * T), tol));
    EXPECT_TRUE(near(ref.qdddot, delta * (60 - 360 * tau + 360 * t2) / (T * T * T), tol));
  }
  // velocity and acceleration vanish at both ends
  const Reference start = at(traj, p.t0);
  EXPECT_TRUE(near(start.qdot, Vector::Zero(2), Tolerance{1e-15}));
  EXPECT_TRUE(near(start.qddot, Vector::Zero(2), Tolerance{1e-15}));
  const Reference before_end = at(traj, p.t0 + T * (1 - 1e-9));
  EXPECT_TRUE(near(before_end.q, p.q1, Tolerance{1e-12}));
  EXPECT_TRUE(near(before_end.qdot, Vector::Zero(2), Tolerance{1e-12}));
  EXPECT_TRUE(near(before_end.qddot, Vector::Zero(2), Tolerance{1e-7}));
  expect_hold(at(traj, p.t0 - 0.3), p.q0);
  expect_hold(at(traj, p.t0 + T), p.q1);
}

TEST(SinusoidTrajectory, MatchesClosedForm) {
  const SinusoidParams p = sinusoid();
  SinusoidTrajectory traj(p);
  EXPECT_TRUE(std::isinf(traj.duration()));
  for (double t : {0.0, 0.4, 3.3, -2.0}) {
    SCOPED_TRACE(t);
    const Reference ref = at(traj, t);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const double a = p.amplitude[i], w = p.omega[i], x = w * t + p.phase[i];
      EXPECT_TRUE(near(ref.q[i], p.offset[i] + a * std::sin(x), Tolerance{1e-15}));
      EXPECT_TRUE(near(ref.qdot[i], a * w * std::cos(x), Tolerance{1e-15}));
      EXPECT_TRUE(near(ref.qddot[i], -a * w * w * std::sin(x), Tolerance{1e-15}));
      EXPECT_TRUE(near(ref.qdddot[i], -a * w * w * w * std::cos(x), Tolerance{1e-15}));
    }
  }
  SinusoidParams still = p;
  still.amplitude.setZero();
  EXPECT_EQ(SinusoidTrajectory(still).duration(), 0.0);
}

// two sines per joint: the first as sinusoid()'s, a second at other frequencies
MultisineParams multisine() {
  const SinusoidParams one = sinusoid();
  MultisineParams p;
  p.offset = one.offset;
  p.amplitude.resize(2, 2);
  p.omega.resize(2, 2);
  p.phase.resize(2, 2);
  p.amplitude << one.amplitude[0], 0.2, one.amplitude[1], 0.05;
  p.omega << one.omega[0], 5.3, one.omega[1], 1.9;
  p.phase << one.phase[0], 0.0, one.phase[1], 2.0;
  return p;
}

TEST(MultisineTrajectory, IsTheSumOfItsSines) {
  // each sine as a SinusoidTrajectory of zero offset, added to the offset
  const MultisineParams p = multisine();
  MultisineTrajectory traj(p);
  EXPECT_TRUE(std::isinf(traj.duration()));
  for (double t : {0.0, 0.4, 3.3, -2.0}) {
    SCOPED_TRACE(t);
    Reference sum(2);
    sum.q = p.offset;
    sum.qdot.setZero();
    sum.qddot.setZero();
    sum.qdddot.setZero();
    for (Eigen::Index k = 0; k < 2; ++k) {
      SinusoidParams one;
      one.offset = Vector::Zero(2);
      one.amplitude = p.amplitude.col(k);
      one.omega = p.omega.col(k);
      one.phase = p.phase.col(k);
      const Reference r = at(SinusoidTrajectory(one), t);
      sum.q += r.q;
      sum.qdot += r.qdot;
      sum.qddot += r.qddot;
      sum.qdddot += r.qdddot;
    }
    const Reference ref = at(traj, t);
    EXPECT_TRUE(near(ref.q, sum.q, Tolerance{1e-15, 1e-15}));
    EXPECT_TRUE(near(ref.qdot, sum.qdot, Tolerance{1e-15, 1e-15}));
    EXPECT_TRUE(near(ref.qddot, sum.qddot, Tolerance{1e-14, 1e-15}));
    EXPECT_TRUE(near(ref.qdddot, sum.qdddot, Tolerance{1e-13, 1e-15}));
  }
  MultisineParams still = p;
  still.amplitude.setZero();
  EXPECT_EQ(MultisineTrajectory(still).duration(), 0.0);
}

TEST(MultisineTrajectory, ShapesAreNamed) {
  MultisineParams p = multisine();
  p.omega.resize(2, 3);
  p.omega.setOnes();
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message,
            "omega is 2x3, expected 2x2 (a row per joint, a column per sine)");
  p = multisine();
  p.amplitude.resize(2, 0);
  ASSERT_TRUE(p.validate());
  EXPECT_NE(p.validate()->message.find("amplitude has no sine"), std::string::npos);
  p = multisine();
  p.phase(1, 1) = std::nan("");
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "phase must be finite");
}

// ---- finite differences ------------------------------------------------------------------------

TEST(Trajectory, DerivativesMatchCentralFiniteDifferences) {
  struct Case {
    std::string name;
    std::unique_ptr<Trajectory> traj;
    std::vector<double> times;  // away from the switching instants
  };
  std::vector<Case> cases;
  cases.push_back(
      {"constant", std::make_unique<ConstantTrajectory>(ConstantParams{vec({1, 2})}), {0.0, 1.0}});
  cases.push_back(
      {"cubic", std::make_unique<CubicTrajectory>(point_to_point()), {0.0, 0.7, 1.3, 2.2, 3.0}});
  cases.push_back({"quintic",
                   std::make_unique<QuinticTrajectory>(point_to_point()),
                   {0.0, 0.7, 1.3, 2.2, 3.0}});
  cases.push_back(
      {"sinusoid", std::make_unique<SinusoidTrajectory>(sinusoid()), {-1.0, 0.0, 0.9, 2.5}});
  cases.push_back(
      {"multisine", std::make_unique<MultisineTrajectory>(multisine()), {-1.0, 0.0, 0.9, 2.5}});
  cases.push_back({"via_points",
                   std::make_unique<ViaPointTrajectory>(via_points()),
                   {-0.5, 0.2, 0.5, 1.1, 1.7, 1.9, 2.4, 3.0, 4.0}});
  ViaPointParams given = via_points();
  given.velocities.resize(2, 5);
  given.velocities << 0.3, -0.5, 0.0, 1.0, -0.2,  //
      0.0, 2.0, 0.7, -1.0, 0.4;
  cases.push_back({"via_points_given_velocities",
                   std::make_unique<ViaPointTrajectory>(given),
                   {0.2, 0.5, 1.1, 1.7, 1.9, 2.4, 3.0}});

  const double d = 1e-6;
  const Tolerance tol{1e-6, 1e-6};
  for (const Case& c : cases) {
    for (double t : c.times) {
      SCOPED_TRACE(c.name + " at t = " + std::to_string(t));
      const Reference lo = at(*c.traj, t - d), mid = at(*c.traj, t), hi = at(*c.traj, t + d);
      EXPECT_TRUE(near(Vector((hi.q - lo.q) / (2 * d)), mid.qdot, tol));
      EXPECT_TRUE(near(Vector((hi.qdot - lo.qdot) / (2 * d)), mid.qddot, tol));
      EXPECT_TRUE(near(Vector((hi.qddot - lo.qddot) / (2 * d)), mid.qdddot, tol));
    }
  }
}

// ---- via points --------------------------------------------------------------------------------

TEST(ViaPointTrajectory, PassesThroughThePointsAtTheirTimesAndHoldsOutside) {
  const ViaPointParams p = via_points();
  ViaPointTrajectory traj(p);
  EXPECT_EQ(traj.dof(), 2);
  EXPECT_EQ(traj.duration(), 3.2);
  for (std::size_t k = 0; k < p.times.size(); ++k) {
    SCOPED_TRACE(k);
    const auto c = static_cast<Eigen::Index>(k);
    const Reference ref = at(traj, p.times[k]);
    EXPECT_TRUE(near(ref.q, p.points.col(c), Tolerance{1e-14}));
    EXPECT_TRUE(near(ref.qdot, traj.knot_velocities().col(c), Tolerance{1e-13}));
    EXPECT_TRUE(near(ref.qddot, Vector::Zero(2), Tolerance{1e-12}));
    EXPECT_TRUE(near(ref.qdddot, Vector::Zero(2), Tolerance{1e-12}));
  }
  expect_hold(at(traj, -1.0), p.points.col(0));
  expect_hold(at(traj, 3.2), p.points.col(4));
  expect_hold(at(traj, 50.0), p.points.col(4));
}

TEST(ViaPointTrajectory, IsContinuousUpToJerkAcrossKnots) {
  ViaPointParams given = via_points();
  given.velocities.resize(2, 5);
  given.velocities << 0.3, -0.5, 0.0, 1.0, -0.2,  //
      0.0, 2.0, 0.7, -1.0, 0.4;
  for (const ViaPointParams& p : {via_points(), given}) {
    ViaPointTrajectory traj(p);
    // interior knots: left limit at t_k − ε against the right value at t_k; the differences are
    // O(ε · next derivative) with ε = 1e-10
    for (std::size_t k = 1; k + 1 < p.times.size(); ++k) {
      SCOPED_TRACE(k);
      const double eps = 1e-10;
      const Reference left = at(traj, p.times[k] - eps), right = at(traj, p.times[k]);
      EXPECT_TRUE(near(left.q, right.q, Tolerance{1e-9}));
      EXPECT_TRUE(near(left.qdot, right.qdot, Tolerance{1e-9}));
      EXPECT_TRUE(near(left.qddot, right.qddot, Tolerance{1e-8}));
      EXPECT_TRUE(near(left.qdddot, right.qdddot, Tolerance{1e-5}));
    }
    // given velocities are used as they are
    if (p.velocities.size() > 0) {
      EXPECT_TRUE(near(traj.knot_velocities(), p.velocities, Tolerance{0.0}));
    }
  }
}

TEST(ViaPointTrajectory, AutomaticVelocitiesAreZeroAtEndsExtremaAndFlatSides) {
  ViaPointTrajectory traj(via_points());
  const Matrix& v = traj.knot_velocities();
  // joint 0: 0 → 0.8 → 0.3 → 0.3 → 1.0 (maximum at knot 1, flat between knots 2 and 3)
  EXPECT_EQ(v(0, 0), 0.0);
  EXPECT_EQ(v(0, 1), 0.0);
  EXPECT_EQ(v(0, 2), 0.0);
  EXPECT_EQ(v(0, 3), 0.0);
  EXPECT_EQ(v(0, 4), 0.0);
  // joint 1: 1.0 → 1.5 → 2.5 → 2.7 → 2.0 (rising through knots 1 and 2, maximum at knot 3)
  EXPECT_GT(v(1, 1), 0.0);
  EXPECT_GT(v(1, 2), 0.0);
  EXPECT_EQ(v(1, 3), 0.0);
  EXPECT_EQ(v(1, 4), 0.0);
  // knot 1 of joint 1: Fritsch–Butland mean of the slopes 0.5/0.7 and 1.0/0.8 (within the limit)
  const double d0 = 0.5 / 0.7, d1 = 1.0 / 0.8, w1 = 2 * 0.8 + 0.7, w2 = 0.8 + 2 * 0.7;
  EXPECT_TRUE(near(v(1, 1), (w1 + w2) / (w1 / d0 + w2 / d1), Tolerance{1e-14}));
}

TEST(ViaPointTrajectory, NoOvershootWithAutomaticVelocitiesOnMonotoneData) {
  // joint 0 is increasing with uneven steps; joint 1 is decreasing and has a short steep segment
  // after a long shallow one, where the unlimited harmonic mean would overshoot
  ViaPointParams p;
  p.times = {0.0, 1.0, 1.1, 1.6, 3.0};
  p.points.resize(2, 5);
  p.points << 0.0, 0.1, 1.0, 1.05, 2.0,  //
      11.0, 10.0, 0.0, -0.5, -0.6;
  ViaPointTrajectory traj(p);
  // the limit 35/19 · min(|d|) is active at joint 1, knot 1 (slopes −1 and −100)
  EXPECT_TRUE(near(traj.knot_velocities()(1, 1), -35.0 / 19.0, Tolerance{1e-14}));

  const int n = 30000;
  Reference ref(2);
  for (int j = 0; j <= n; ++j) {
    const double t = 3.0 * j / n;
    traj.evaluate(t, ref);
    // segment k with t_k <= t <= t_{k+1}
    std::size_t k = 0;
    while (k + 2 < p.times.size() && t >= p.times[k + 1]) ++k;
    const auto c = static_cast<Eigen::Index>(k);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const double lo = std::min(p.points(i, c), p.points(i, c + 1));
      const double hi = std::max(p.points(i, c), p.points(i, c + 1));
      ASSERT_GE(ref.q[i], lo - 1e-12) << "joint " << i << " at t = " << t;
      ASSERT_LE(ref.q[i], hi + 1e-12) << "joint " << i << " at t = " << t;
    }
    ASSERT_GE(ref.qdot[0], -1e-12) << "t = " << t;
    ASSERT_LE(ref.qdot[1], 1e-12) << "t = " << t;
  }
}

// ---- validation --------------------------------------------------------------------------------

TEST(TrajectoryValidation, ViaPointRejectsNonIncreasingTimes) {
  ViaPointParams p = via_points();
  p.times[2] = p.times[1];
  auto err = p.validate();
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "times[2] = 0.7 must be > times[1] = 0.7 (strictly increasing)");
  try {
    ViaPointTrajectory traj(p);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), err->message);
  }
  p.times = {0.0};
  EXPECT_TRUE(p.validate());
}

TEST(TrajectoryValidation, SizeMismatchesAreNamed) {
  ViaPointParams v = via_points();
  v.points.conservativeResize(2, 4);
  ASSERT_TRUE(v.validate());
  EXPECT_EQ(v.validate()->message, "points has 4 columns, expected 5 (one per knot time)");
  v = via_points();
  v.velocities = Matrix::Zero(3, 5);
  ASSERT_TRUE(v.validate());
  EXPECT_NE(v.validate()->message.find("velocities is 3x5, expected 2x5"), std::string::npos);

  PointToPointParams p = point_to_point();
  p.q1 = vec({1.0});
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "q1 has 1 values, expected 2");
  EXPECT_THROW(QuinticTrajectory{p}, std::invalid_argument);

  SinusoidParams s = sinusoid();
  s.phase = vec({0.0, 0.0, 0.0});
  ASSERT_TRUE(s.validate());
  EXPECT_EQ(s.validate()->message, "phase has 3 values, expected 2");
  EXPECT_THROW(SinusoidTrajectory{s}, std::invalid_argument);

  EXPECT_THROW(ConstantTrajectory{ConstantParams{}}, std::invalid_argument);
}

TEST(TrajectoryValidation, PointToPointRejectsNonPositiveDurationAndNonFiniteValues) {
  PointToPointParams p = point_to_point();
  p.duration = -1.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "duration = -1 must be > 0 and finite");
  EXPECT_THROW(CubicTrajectory{p}, std::invalid_argument);
  p.duration = 0.0;
  EXPECT_TRUE(p.validate());
  p = point_to_point();
  p.q0[1] = std::nan("");
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->message, "q0[1] = nan must be finite");
  EXPECT_FALSE(point_to_point().validate());
  EXPECT_FALSE(sinusoid().validate());
  EXPECT_FALSE(via_points().validate());
}

// ---- limits ------------------------------------------------------------------------------------

TEST(CheckWithinLimits, NamesJointTimeValueAndLimitOfTheFirstViolation) {
  CubicTrajectory traj(point_to_point());  // joint 1 from −1 to 0.5 over [0.5, 2.5]
  const Vector q_min = vec({-3.0, -3.0});
  const Vector q_max = vec({3.0, 0.2});
  const double dt = 0.01;
  auto err = check_within_limits(traj, q_min, q_max, 4.0, dt);
  ASSERT_TRUE(err);
  const std::string& msg = err->message;
  EXPECT_EQ(msg.rfind("q[1] = ", 0), 0u) << msg;
  EXPECT_NE(msg.find("> q_max[1] = 0.2 at t = "), std::string::npos) << msg;
  // the reported time is the first sample above the limit
  const double t = std::stod(msg.substr(msg.find("at t = ") + 7));
  EXPECT_GT(at(traj, t).q[1], 0.2);
  EXPECT_LE(at(traj, t - dt).q[1], 0.2);

  EXPECT_FALSE(check_within_limits(traj, q_min, vec({3.0, 0.5}), 4.0, dt));
  // below the lower limit from the start
  err = check_within_limits(traj, vec({0.3, -3.0}), q_max, 4.0, dt);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "q[0] = 0.2 < q_min[0] = 0.3 at t = 0 s");
  // bad arguments
  EXPECT_TRUE(check_within_limits(traj, vec({0.0}), q_max, 4.0, dt));
  EXPECT_TRUE(check_within_limits(traj, q_min, q_max, 4.0, 0.0));
  EXPECT_TRUE(check_within_limits(traj, q_max, q_min, 4.0, dt));
}

TEST(CheckWithinLimits, ADerivativeMustBeFiniteToo) {
  // sin(ω t) is finite for any ω, its derivatives A ω^k overflow: the controllers would see inf
  SinusoidParams p;
  p.offset = vec({0.0});
  p.amplitude = vec({0.1});
  p.omega = vec({1e300});
  p.phase = vec({0.0});
  SinusoidTrajectory traj(p);
  const Vector wide = vec({1e3});
  auto err = check_within_limits(traj, -wide, wide, 1.0, 0.01);
  ASSERT_TRUE(err);  // q̇ = A ω = 1e299 is finite, q̈ = −A ω² sin 0 = inf · 0 is not
  EXPECT_EQ(err->message.rfind("qddot[0] = ", 0), 0u) << err->message;
  EXPECT_NE(err->message.find(" is not finite at t = 0 s"), std::string::npos) << err->message;
  p.omega = vec({1e100});  // A ω, A ω² finite, A ω³ = 1e310 not
  p.amplitude = vec({1e10});
  err = check_within_limits(SinusoidTrajectory(p), -wide, wide, 1.0, 0.01);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message.rfind("qdddot[0] = ", 0), 0u) << err->message;
}

TEST(CheckWithinLimits, SamplesTheEndTimeToo) {
  // ends at 1.0 exactly at t_end = 1.05, which a step of 0.1 would skip
  PointToPointParams p;
  p.q0 = vec({0.0});
  p.q1 = vec({1.0});
  p.duration = 1.05;
  CubicTrajectory traj(p);
  auto err = check_within_limits(traj, vec({-1.0}), vec({0.9999999}), 1.05, 0.1);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("at t = 1.05 s"), std::string::npos) << err->message;
}

// ---- real-time behaviour -----------------------------------------------------------------------

TEST(Trajectory, NanTimeGivesNanAndWrongSizedReferenceIsResized) {
  CubicTrajectory cubic(point_to_point());
  ViaPointTrajectory via(via_points());
  for (const Trajectory* traj : std::initializer_list<const Trajectory*>{&cubic, &via}) {
    Reference ref(2);
    traj->evaluate(std::nan(""), ref);
    EXPECT_TRUE(ref.q.array().isNaN().all());
    EXPECT_TRUE(ref.qdddot.array().isNaN().all());
    Reference small(1);
    traj->evaluate(1.0, small);
    EXPECT_EQ(small.dof(), 2);
    EXPECT_EQ(small.qdddot.size(), 2);
  }
}

TEST(Trajectory, EvaluateDoesNotAllocate) {
  ConstantTrajectory constant(ConstantParams{vec({1.0, 2.0})});
  CubicTrajectory cubic(point_to_point());
  QuinticTrajectory quintic(point_to_point());
  SinusoidTrajectory sine(sinusoid());
  ViaPointTrajectory via(via_points());
  const Trajectory* all[] = {&constant, &cubic, &quintic, &sine, &via};
  Reference ref(2);
  double sum = 0.0;
  {
    robosmc::test::AllocationScope scope;
    for (const Trajectory* traj : all)
      for (double t = -1.0; t < 5.0; t += 0.01) {
        traj->evaluate(t, ref);
        sum += ref.q[0] + ref.qdddot[1];
      }
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace robosmc
