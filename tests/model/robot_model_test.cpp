// RobotModel's default forward dynamics: for n <= 3 it solves M q̈ = τ − h − f without Eigen's
// dynamic LLT but must give its numbers bit for bit, on positive definite M and on the
// non-positive-definite M where Eigen stops the factorization early.
#include "robosmc/model/robot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <bit>
#include <cstdint>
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

}  // namespace
}  // namespace robosmc
