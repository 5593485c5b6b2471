// Diagonal least-squares identification: exact recovery on a known diagonal system, unbiasedness
// under torque noise against the least-squares standard error, R² against its expectation, and the
// errors for bad input.
#include "robosmc/estimation/diagonal_identification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "support/tolerance.hpp"

namespace {

using robosmc::DiagonalModel;
using robosmc::identify_diagonal_model;
using robosmc::Matrix;
using robosmc::Vector;
using robosmc::test::near;

struct Samples {
  Matrix qdot, qddot, tau;
};

// q_j(t) = Σ_i a_i sin(ω_i t + φ_ij), a three-sine excitation, h = 2 ms; τ = M q̈ + C q̇ + b exactly
Samples diagonal_system(const Vector& m, const Vector& c, const Vector& b, Eigen::Index N) {
  const Eigen::Index n = m.size();
  const double a[3] = {0.3, 0.15, 0.08}, w[3] = {1.3, 4.1, 9.7};
  Samples s{Matrix(N, n), Matrix(N, n), Matrix(N, n)};
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = 2e-3 * static_cast<double>(k);
    for (Eigen::Index j = 0; j < n; ++j) {
      double v = 0.0, acc = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double phi = 0.7 * static_cast<double>(i * (j + 1));
        v += a[i] * w[i] * std::cos(w[i] * t + phi);
        acc -= a[i] * w[i] * w[i] * std::sin(w[i] * t + phi);
      }
      s.qdot(k, j) = v;
      s.qddot(k, j) = acc;
      s.tau(k, j) = m[j] * acc + c[j] * v + b[j];
    }
  }
  return s;
}

const Vector kM = (Vector(3) << 1.27, 0.127, 2.5).finished();
const Vector kC = (Vector(3) << 1.0, 0.56, 10.4).finished();
const Vector kB = (Vector(3) << -3.0, 0.0, 25.0).finished();

TEST(DiagonalIdentification, RecoversAKnownDiagonalSystemExactly) {
  const Samples s = diagonal_system(kM, kC, kB, 5000);
  DiagonalModel model;
  ASSERT_FALSE(identify_diagonal_model(s.qdot, s.qddot, s.tau, model));
  for (Eigen::Index j = 0; j < 3; ++j) {
    EXPECT_TRUE(near(model.m_o[j], kM[j], {1e-12, 1e-10})) << j;
    EXPECT_TRUE(near(model.c_o[j], kC[j], {1e-12, 1e-10})) << j;
    EXPECT_TRUE(near(model.b[j], kB[j], {1e-10, 1e-10})) << j;
    EXPECT_LT(model.residual_rms[j], 1e-10) << j;
    EXPECT_TRUE(near(model.r_squared[j], 1.0, {1e-12})) << j;
  }
}

TEST(DiagonalIdentification, TorqueNoiseLeavesTheEstimateUnbiased) {
  // τ + white noise σ: least squares is unbiased with covariance σ² (AᵀA)⁻¹. Over R independent
  // noise draws the mean estimate must lie within 4 standard errors / √R of the truth, and each
  // draw's R² near its expectation 1 − σ²/var(τ).
  const Eigen::Index N = 4000;
  const int R = 200;
  const double sigma = 0.5;  // N·m
  const Samples clean = diagonal_system(kM, kC, kB, N);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  Matrix sum = Matrix::Zero(3, 3);  // rows: m, c, b; columns: joints
  for (int r = 0; r < R; ++r) {
    Samples s = clean;
    for (Eigen::Index k = 0; k < N; ++k)
      for (Eigen::Index j = 0; j < 3; ++j) s.tau(k, j) += noise(rng);
    DiagonalModel model;
    ASSERT_FALSE(identify_diagonal_model(s.qdot, s.qddot, s.tau, model));
    sum.row(0) += model.m_o.transpose();
    sum.row(1) += model.c_o.transpose();
    sum.row(2) += model.b.transpose();
    for (Eigen::Index j = 0; j < 3; ++j) {
      const double var_tau =
          (clean.tau.col(j).array() - clean.tau.col(j).mean()).square().mean() + sigma * sigma;
      EXPECT_TRUE(near(model.r_squared[j], 1.0 - sigma * sigma / var_tau, {0.02})) << j;
      EXPECT_TRUE(near(model.residual_rms[j], sigma, {0.0, 0.05})) << j;
    }
  }
  const Matrix mean = sum / R;
  const Vector truth[3] = {kM, kC, kB};
  for (Eigen::Index j = 0; j < 3; ++j) {
    Matrix A(N, 3);
    A.col(0) = clean.qddot.col(j);
    A.col(1) = clean.qdot.col(j);
    A.col(2).setOnes();
    const Matrix cov = sigma * sigma * (A.transpose() * A).inverse();
    for (Eigen::Index p = 0; p < 3; ++p) {
      const double se_of_mean = std::sqrt(cov(p, p) / R);
      EXPECT_LT(std::abs(mean(p, j) - truth[p][j]), 4.0 * se_of_mean) << "param " << p << " joint "
                                                                       << j;
    }
  }
}

TEST(DiagonalIdentification, RejectsBadInput) {
  const Samples s = diagonal_system(kM, kC, kB, 100);
  DiagonalModel model;
  const auto size = identify_diagonal_model(s.qdot, s.qddot.topRows(99), s.tau, model);
  ASSERT_TRUE(size);
  EXPECT_NE(size->message.find("same size"), std::string::npos);
  EXPECT_TRUE(identify_diagonal_model(s.qdot.topRows(2), s.qddot.topRows(2), s.tau.topRows(2),
                                      model));
  Samples bad = s;
  bad.tau(5, 1) = std::nan("");
  EXPECT_TRUE(identify_diagonal_model(bad.qdot, bad.qddot, bad.tau, model));
  // joint 2 at rest: q̇ = q̈ = 0 leaves only the constant
  Samples rest = s;
  rest.qdot.col(1).setZero();
  rest.qddot.col(1).setZero();
  const auto rank = identify_diagonal_model(rest.qdot, rest.qddot, rest.tau, model);
  ASSERT_TRUE(rank);
  EXPECT_NE(rank->message.find("joint[1]"), std::string::npos);
  EXPECT_NE(rank->message.find("rank 1"), std::string::npos);
}

}  // namespace

namespace {

// q_j(t) of diagonal_system's excitation (its positions: the integral of its q̇)
Matrix positions_of(Eigen::Index N, Eigen::Index n) {
  const double a[3] = {0.3, 0.15, 0.08}, w[3] = {1.3, 4.1, 9.7};
  Matrix q(N, n);
  for (Eigen::Index k = 0; k < N; ++k)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double t = 2e-3 * static_cast<double>(k);
      q(k, j) = 0.5;  // an offset, as a pose about which the arm moves
      for (int i = 0; i < 3; ++i) q(k, j) += a[i] * std::sin(w[i] * t + 0.7 * double(i * (j + 1)));
    }
  return q;
}

TEST(DiagonalIdentification, AStiffnessIsSeparatedFromTheInertiaByASeveralSineExcitation) {
  // τ = M q̈ + C q̇ + K q + b (K < 0: gravity's destabilising slope about a pose): the fit with
  // the stiffness column recovers all four; without it, K q leaks into M_o and b
  const Eigen::Index N = 5000;
  Samples s = diagonal_system(kM, kC, kB, N);
  const Matrix q = positions_of(N, 3);
  const Vector K = (Vector(3) << -37.0, 2.0, -5.0).finished();
  for (Eigen::Index j = 0; j < 3; ++j) s.tau.col(j) += K[j] * q.col(j);
  DiagonalModel with, without;
  robosmc::DiagonalFit fit;
  fit.q = &q;
  ASSERT_FALSE(identify_diagonal_model(s.qdot, s.qddot, s.tau, with, fit));
  ASSERT_FALSE(identify_diagonal_model(s.qdot, s.qddot, s.tau, without));
  for (Eigen::Index j = 0; j < 3; ++j) {
    EXPECT_TRUE(near(with.m_o[j], kM[j], {1e-10, 1e-9})) << j;
    EXPECT_TRUE(near(with.c_o[j], kC[j], {1e-10, 1e-9})) << j;
    EXPECT_TRUE(near(with.k[j], K[j], {1e-9, 1e-9})) << j;
    EXPECT_TRUE(near(with.b[j], kB[j], {1e-8, 1e-9})) << j;
    EXPECT_GT(std::abs(without.m_o[j] - kM[j]), 1e-3) << j;  // the leak the column removes
    EXPECT_EQ(without.k[j], 0.0);
  }
}

TEST(DiagonalIdentification, OneSinePerJointCannotSeparateAStiffness) {
  // q = o + A sin ωt gives q̈ = −ω² (q − o): [q̈, q̇, q, 1] has rank 3
  const Eigen::Index N = 2000;
  Matrix q(N, 1), qd(N, 1), qdd(N, 1), tau(N, 1);
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = 2e-3 * static_cast<double>(k);
    q(k, 0) = 0.2 + 0.3 * std::sin(3.7 * t);
    qd(k, 0) = 0.3 * 3.7 * std::cos(3.7 * t);
    qdd(k, 0) = -0.3 * 3.7 * 3.7 * std::sin(3.7 * t);
    tau(k, 0) = 2.5 * qdd(k, 0) + qd(k, 0) - 37.0 * q(k, 0);
  }
  DiagonalModel model;
  robosmc::DiagonalFit fit;
  fit.q = &q;
  const auto err = identify_diagonal_model(qd, qdd, tau, model, fit);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("[qddot, qdot, q, 1] has rank 3, must be 4"), std::string::npos)
      << err->message;
  // without the column the fit succeeds and reports M_o = M + K/ω² (the spring as inertia)
  ASSERT_FALSE(identify_diagonal_model(qd, qdd, tau, model));
  EXPECT_TRUE(near(model.m_o[0], 2.5 + 37.0 / (3.7 * 3.7), {1e-9, 1e-9})) << model.m_o[0];
}

TEST(DiagonalIdentification, AKnownTorqueIsSubtractedBeforeTheFit) {
  const Eigen::Index N = 3000;
  Samples s = diagonal_system(kM, kC, kB, N);
  Matrix g(N, 3);
  for (Eigen::Index k = 0; k < N; ++k)
    for (Eigen::Index j = 0; j < 3; ++j) g(k, j) = 9.81 * std::cos(0.001 * double(k * (j + 1)));
  s.tau += g;
  DiagonalModel model;
  robosmc::DiagonalFit fit;
  fit.known_torque = &g;
  ASSERT_FALSE(identify_diagonal_model(s.qdot, s.qddot, s.tau, model, fit));
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_TRUE(near(model.m_o[j], kM[j], {1e-10, 1e-9})) << j;
  const Matrix wrong(N - 1, 3);
  fit.known_torque = &wrong;
  const auto err = identify_diagonal_model(s.qdot, s.qddot, s.tau, model, fit);
  ASSERT_TRUE(err);
  EXPECT_NE(err->message.find("known_torque is 2999x3, tau 3000x3"), std::string::npos)
      << err->message;
}

}  // namespace
