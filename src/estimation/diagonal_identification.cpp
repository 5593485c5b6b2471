#include "robosmc/estimation/diagonal_identification.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/QR>

namespace robosmc {

namespace {

std::string size_text(const Matrix& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

}  // namespace

MaybeError identify_diagonal_model(const Matrix& qdot, const Matrix& qddot, const Matrix& tau,
                                   DiagonalModel& model, const DiagonalFit& fit) {
  const Eigen::Index N = tau.rows(), n = tau.cols();
  if (qdot.rows() != N || qdot.cols() != n || qddot.rows() != N || qddot.cols() != n)
    return Error{"qdot is " + size_text(qdot) + ", qddot " + size_text(qddot) + ", tau " +
                 size_text(tau) + ": must all have the same size"};
  for (const auto& [name, m] : {std::pair{"q", fit.q}, std::pair{"known_torque", fit.known_torque}})
    if (m && (m->rows() != N || m->cols() != n))
      return Error{std::string(name) + " is " + size_text(*m) + ", tau " + size_text(tau) +
                   ": must have the same size"};
  const bool stiffness = fit.q != nullptr;
  const Eigen::Index p = stiffness ? 4 : 3;  // parameters per joint
  if (N < p) return Error{"samples = " + std::to_string(N) + " must be >= " + std::to_string(p)};
  if (n < 1) return Error{"joints = 0 must be >= 1"};
  if (!qdot.allFinite() || !qddot.allFinite() || !tau.allFinite() ||
      (fit.q && !fit.q->allFinite()) || (fit.known_torque && !fit.known_torque->allFinite()))
    return Error{"samples must be finite"};
  model.m_o.resize(n);
  model.c_o.resize(n);
  model.b.resize(n);
  model.k = Vector::Zero(n);
  model.residual_rms.resize(n);
  model.r_squared.resize(n);
  Matrix A(N, p);
  for (Eigen::Index j = 0; j < n; ++j) {
    A.col(0) = qddot.col(j);
    A.col(1) = qdot.col(j);
    if (stiffness) A.col(2) = fit.q->col(j);
    A.col(p - 1).setOnes();
    const Eigen::ColPivHouseholderQR<Matrix> qr(A);
    if (qr.rank() < p)
      return Error{"joint[" + std::to_string(j) + "]: regressor " +
                   (stiffness ? "[qddot, qdot, q, 1]" : "[qddot, qdot, 1]") + " has rank " +
                   std::to_string(qr.rank()) + ", must be " + std::to_string(p) +
                   (stiffness ? " (joint not excited, or q and qddot collinear: one frequency)"
                              : " (joint not excited)")};
    const Vector y = fit.known_torque ? Vector(tau.col(j) - fit.known_torque->col(j))
                                      : Vector(tau.col(j));
    const Vector x = qr.solve(y);
    const Vector r = y - A * x;
    const double ss_res = r.squaredNorm();
    const double ss_tot = (y.array() - y.mean()).square().sum();
    model.m_o[j] = x[0];
    model.c_o[j] = x[1];
    if (stiffness) model.k[j] = x[2];
    model.b[j] = x[p - 1];
    model.residual_rms[j] = std::sqrt(ss_res / static_cast<double>(N));
    model.r_squared[j] =
        ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : std::numeric_limits<double>::quiet_NaN();
  }
  return std::nullopt;
}

}  // namespace robosmc
