// RobotModel's default forward dynamics: for n <= 3 it solves M q̈ = τ − h − f without Eigen's
// dynamic LLT but must give its numbers bit for bit, on positive definite M and on the
// non-positive-definite M where Eigen stops the factorization early. The setters' errors.
#include "robosmc/model/robot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>

namespace robosmc {
namespace {

/// M and h set by the test; no friction, no gravity beyond h.
class FixedModel final : public RobotModel {
 public:
  explicit FixedModel(Eigen::Index n) : M(Matrix::Zero(n, n)), h(Vector::Zero(n)) { init_dof(n); }
  std::string name() const override { return "fixed"; }
  std::unique_ptr<RobotModel> clone() const override { return std::make_unique<FixedModel>(*this); }
  void mass_matrix(const Vector&, Eigen::Ref<Matrix> out) override { out = M; }
  void coriolis_matrix(const Vector&, const Vector&, Eigen::Ref<Matrix> C) override { C.setZero(); }
  void gravity(const Vector&, Eigen::Ref<Vector> g) override { g = h; }
  double potential_energy(const Vector&) override { return 0.0; }
  Matrix M;
  Vector h;
};

TEST(RobotModel, SmallForwardDynamicsEqualsEigenLltBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (Eigen::Index n = 1; n <= 3; ++n) {
    FixedModel model(n);
    int indefinite = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      Matrix a(n, n);
      for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = unit(rng);
      // mostly positive definite, sometimes not (a shifted diagonal), sometimes a zero torque
      model.M = a * a.transpose() + (trial % 5 == 0 ? -0.5 : 0.1) * Matrix::Identity(n, n);
      for (Eigen::Index i = 0; i < n; ++i) model.h[i] = trial % 7 == 0 && i == 0 ? 0.0 : unit(rng);
      const Vector q = Vector::Zero(n), qdot = Vector::Zero(n), tau = Vector::Zero(n);
      Vector qddot(n);
      model.forward_dynamics(q, qdot, tau, qddot);
      Eigen::LLT<Matrix> llt(model.M);
      if (llt.info() != Eigen::Success) ++indefinite;
      const Vector rhs = tau - model.h - Vector::Zero(n);
      const Vector expected = llt.solve(rhs);
      for (Eigen::Index i = 0; i < n; ++i)
        ASSERT_EQ(bits(qddot[i]), bits(expected[i])) << "n = " << n << ", trial " << trial;
    }
    EXPECT_GT(indefinite, 100) << "n = " << n;  // the early stop was exercised
  }
}

/// The message of a setter's error ("" when it accepted).
std::string message(const MaybeError& err) { return err ? err->message : ""; }

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RobotModel, SetFrictionNamesValueIndexAndRule) {
  FixedModel model(3);
  const Vector ok = Vector::Constant(3, 0.5);
  EXPECT_EQ(message(model.set_friction(ok, Vector{{0.0, 1.0, -1.0}})),
            "coulomb_friction[2] = -1 must be >= 0 and finite");
  EXPECT_EQ(message(model.set_friction(Vector{{0.0, std::nan(""), 1.0}}, ok)),
            "viscous_friction[1] = nan must be >= 0 and finite");
  EXPECT_EQ(message(model.set_friction(Vector::Zero(2), ok)),
            "viscous_friction has 2 values, expected 3");
  EXPECT_EQ(message(model.set_friction(ok, Vector::Zero(4))),
            "coulomb_friction has 4 values, expected 3");
  // nothing changed by the refused calls; an accepted one sets both
  EXPECT_EQ(model.viscous_friction(), Vector::Zero(3));
  EXPECT_EQ(model.coulomb_friction(), Vector::Zero(3));
  EXPECT_FALSE(model.set_friction(ok, 2.0 * ok));
  EXPECT_EQ(model.coulomb_friction(), 2.0 * ok);
}

TEST(RobotModel, SetJointLimitsNamesValueIndexAndRule) {
  FixedModel model(2);
  EXPECT_EQ(message(model.set_joint_limits(Vector{{-1.0, 2.0}}, Vector{{1.0, 1.5}})),
            "q_min[1] = 2 must be <= q_max[1] = 1.5");
  EXPECT_EQ(message(model.set_joint_limits(Vector{{-1.0, 0.0}}, Vector{{std::nan(""), 1.0}})),
            "q_max[0] = nan must be a number (+-inf for no limit)");
  EXPECT_EQ(message(model.set_joint_limits(Vector::Zero(3), Vector::Zero(2))),
            "q_min has 3 values, expected 2");
  EXPECT_EQ(message(model.set_joint_limits(Vector::Zero(2), Vector::Zero(1))),
            "q_max has 1 values, expected 2");
  EXPECT_EQ(model.q_min(), Vector::Constant(2, -kInf));  // unchanged
  EXPECT_FALSE(model.set_joint_limits(Vector{{-kInf, -1.0}}, Vector{{kInf, -1.0}}));
  EXPECT_EQ(model.q_max(), (Vector{{kInf, -1.0}}));
}

TEST(RobotModel, SetTorqueLimitNamesValueIndexAndRule) {
  FixedModel model(3);
  EXPECT_EQ(message(model.set_torque_limit(Vector{{1.0, 0.0, 2.0}})),
            "torque_limit[1] = 0 must be > 0 (+inf for no limit)");
  EXPECT_EQ(message(model.set_torque_limit(Vector{{1.0, 1.0, std::nan("")}})),
            "torque_limit[2] = nan must be > 0 (+inf for no limit)");
  EXPECT_EQ(message(model.set_torque_limit(Vector{{-3.0, 1.0, 1.0}})),
            "torque_limit[0] = -3 must be > 0 (+inf for no limit)");
  EXPECT_EQ(message(model.set_torque_limit(Vector::Ones(2))),
            "torque_limit has 2 values, expected 3");
  EXPECT_EQ(model.torque_limit(), Vector::Constant(3, kInf));  // unchanged
  EXPECT_FALSE(model.set_torque_limit(Vector{{kInf, 5.0, 1.0}}));
  EXPECT_EQ(model.torque_limit()[1], 5.0);
}

}  // namespace
}  // namespace robosmc
