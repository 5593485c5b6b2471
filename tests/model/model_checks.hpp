#pragma once
/// \file
/// Property checks shared by the model tests: each holds for any rigid-body RobotModel.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdint>
#include <cstdlib>
#include <random>

#include "robosmc/model/robot_model.hpp"
#include "support/tolerance.hpp"

namespace robosmc::test {

/// Seed of the randomised checks: ROBOSMC_TEST_SEED from the environment, else a fixed value.
inline std::uint32_t test_seed() {
  const char* s = std::getenv("ROBOSMC_TEST_SEED");
  return s ? static_cast<std::uint32_t>(std::strtoul(s, nullptr, 10)) : 20240611u;
}

/// Uniform in [-scale, scale] per element.
inline Vector random_vector(std::mt19937& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// A random configuration inside the model's joint limits (or within ±pi where unlimited).
inline Vector random_configuration(std::mt19937& rng, const RobotModel& model) {
  Vector q(model.dof());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double lo = std::isfinite(model.q_min()[i]) ? model.q_min()[i] : -M_PI;
    const double hi = std::isfinite(model.q_max()[i]) ? model.q_max()[i] : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/// M(q) symmetric (to rounding) and positive definite.
inline void expect_mass_matrix_spd(RobotModel& model, const Vector& q) {
  const Eigen::Index n = model.dof();
  Matrix M(n, n);
  model.mass_matrix(q, M);
  const double scale = M.cwiseAbs().maxCoeff();
  EXPECT_TRUE(near(M, M.transpose(), {1e-14 * scale, 0.0}));
  Eigen::SelfAdjointEigenSolver<Matrix> eig(M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "M = \n" << M;
}

/// Ṁ by central differences along q̇: (M(q + ε q̇) − M(q − ε q̇)) / 2ε.
inline Matrix mass_matrix_rate(RobotModel& model, const Vector& q, const Vector& qdot) {
  const Eigen::Index n = model.dof();
  const double eps = 1e-6;
  Matrix Mp(n, n), Mm(n, n);
  model.mass_matrix(q + eps * qdot, Mp);
  model.mass_matrix(q - eps * qdot, Mm);
  return (Mp - Mm) / (2.0 * eps);
}

/// Ṁ − 2C skew-symmetric, i.e. Ṁ = C + Cᵀ (Christoffel C).
inline void expect_mdot_minus_2c_skew(RobotModel& model, const Vector& q, const Vector& qdot) {
  const Eigen::Index n = model.dof();
  Matrix C(n, n);
  model.coriolis_matrix(q, qdot, C);
  const Matrix Mdot = mass_matrix_rate(model, q, qdot);
  const Matrix S = Mdot - 2.0 * C;
  const double scale = 1.0 + Mdot.cwiseAbs().maxCoeff() + C.cwiseAbs().maxCoeff();
  EXPECT_TRUE(near(S + S.transpose(), Matrix::Zero(n, n), {1e-7 * scale, 0.0}));
}

/// bias(q, q̇) = C(q, q̇) q̇ + g(q), and gravity(q) = bias(q, 0).
inline void expect_bias_consistent(RobotModel& model, const Vector& q, const Vector& qdot) {
  const Eigen::Index n = model.dof();
  Matrix C(n, n);
  Vector g(n), h(n), h0(n);
  model.coriolis_matrix(q, qdot, C);
  model.gravity(q, g);
  model.bias(q, qdot, h);
  model.bias(q, Vector::Zero(n), h0);
  const double scale = 1.0 + h.cwiseAbs().maxCoeff();
  EXPECT_TRUE(near(h, Vector(C * qdot + g), {1e-11 * scale, 0.0}));
  EXPECT_TRUE(near(h0, g, {1e-12 * scale, 0.0}));
}

/// Lagrange's equations with the model's own energies, by central differences:
/// C q̇ = Ṁ q̇ − ∂T/∂q and g = ∂V/∂q, with T = ½ q̇ᵀ M(q) q̇.
inline void expect_lagrangian(RobotModel& model, const Vector& q, const Vector& qdot) {
  const Eigen::Index n = model.dof();
  const double eps = 1e-6;
  Vector dT(n), dV(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Vector qp = q, qm = q;
    qp[k] += eps;
    qm[k] -= eps;
    dT[k] = (model.kinetic_energy(qp, qdot) - model.kinetic_energy(qm, qdot)) / (2.0 * eps);
    dV[k] = (model.potential_energy(qp) - model.potential_energy(qm)) / (2.0 * eps);
  }
  Matrix C(n, n);
  Vector g(n);
  model.coriolis_matrix(q, qdot, C);
  model.gravity(q, g);
  const Vector expected_cqdot = mass_matrix_rate(model, q, qdot) * qdot - dT;
  const double scale = 1.0 + expected_cqdot.cwiseAbs().maxCoeff() + g.cwiseAbs().maxCoeff();
  EXPECT_TRUE(near(Vector(C * qdot), expected_cqdot, {1e-6 * scale, 0.0}));
  EXPECT_TRUE(near(g, dV, {1e-6 * scale, 0.0}));
}

/// Integrates q̈ = forward_dynamics(q, q̇, 0) with classic RK4 at step h for `duration` seconds
/// (friction must be zero) and returns max |E(t) − E(0)| / max T(t), E = T + V.
inline double relative_energy_drift(RobotModel& model, Vector q, Vector qdot, double h,
                                    double duration) {
  const Eigen::Index n = model.dof();
  const Vector tau = Vector::Zero(n);
  auto energy = [&](const Vector& qq, const Vector& vv) {
    return model.kinetic_energy(qq, vv) + model.potential_energy(qq);
  };
  const double e0 = energy(q, qdot);
  double max_dev = 0.0, max_t = model.kinetic_energy(q, qdot);
  Vector a1(n), a2(n), a3(n), a4(n);
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int s = 0; s < steps; ++s) {
    model.forward_dynamics(q, qdot, tau, a1);
    const Vector v2 = qdot + 0.5 * h * a1;
    model.forward_dynamics(q + 0.5 * h * qdot, v2, tau, a2);
    const Vector v3 = qdot + 0.5 * h * a2;
    model.forward_dynamics(q + 0.5 * h * v2, v3, tau, a3);
    const Vector v4 = qdot + h * a3;
    model.forward_dynamics(q + h * v3, v4, tau, a4);
    q += h / 6.0 * (qdot + 2.0 * v2 + 2.0 * v3 + v4);
    qdot += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    max_dev = std::max(max_dev, std::abs(energy(q, qdot) - e0));
    max_t = std::max(max_t, model.kinetic_energy(q, qdot));
  }
  return max_dev / max_t;
}

}  // namespace robosmc::test
