#include "robosmc/estimation/diagonal_identification.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/QR>

namespace robosmc {

MaybeError identify_diagonal_model(const Matrix& qdot, const Matrix& qddot, const Matrix& tau,
                                   DiagonalModel& model) {
  const Eigen::Index N = tau.rows(), n = tau.cols();
  if (qdot.rows() != N || qdot.cols() != n || qddot.rows() != N || qddot.cols() != n)
    return Error{"qdot is " + std::to_string(qdot.rows()) + "x" + std::to_string(qdot.cols()) +
                 ", qddot " + std::to_string(qddot.rows()) + "x" + std::to_string(qddot.cols()) +
                 ", tau " + std::to_string(N) + "x" + std::to_string(n) +
                 ": must all have the same size"};
  if (N < 3) return Error{"samples = " + std::to_string(N) + " must be >= 3"};
  if (n < 1) return Error{"joints = 0 must be >= 1"};
  if (!qdot.allFinite() || !qddot.allFinite() || !tau.allFinite())
    return Error{"samples must be finite"};
  model.m_o.resize(n);
  model.c_o.resize(n);
  model.b.resize(n);
  model.residual_rms.resize(n);
  model.r_squared.resize(n);
  Matrix A(N, 3);
  for (Eigen::Index j = 0; j < n; ++j) {
    A.col(0) = qddot.col(j);
    A.col(1) = qdot.col(j);
    A.col(2).setOnes();
    const Eigen::ColPivHouseholderQR<Matrix> qr(A);
    if (qr.rank() < 3)
      return Error{"joint[" + std::to_string(j) + "]: regressor [qddot, qdot, 1] has rank " +
                   std::to_string(qr.rank()) + ", must be 3 (joint not excited)"};
    const Eigen::Vector3d x = qr.solve(tau.col(j));
    const Vector r = tau.col(j) - A * x;
    const double ss_res = r.squaredNorm();
    const double ss_tot = (tau.col(j).array() - tau.col(j).mean()).square().sum();
    model.m_o[j] = x[0];
    model.c_o[j] = x[1];
    model.b[j] = x[2];
    model.residual_rms[j] = std::sqrt(ss_res / static_cast<double>(N));
    model.r_squared[j] =
        ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : std::numeric_limits<double>::quiet_NaN();
  }
  return std::nullopt;
}

}  // namespace robosmc
