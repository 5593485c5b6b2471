#include "robosmc/model/payload.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace robosmc {
namespace {

// S(d) = |d|² 1 − d dᵀ: the inertia of a unit point mass at d about the origin
Eigen::Matrix3d steiner(const Eigen::Vector3d& d) {
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
}

}  // namespace

MaybeError Payload::validate() const {
  if (auto e = first_error(require_nonnegative("payload_mass", mass),
                           require_finite("payload_offset", Vector(offset)),
                           require_finite("payload_inertia", Vector(inertia.reshaped()))))
    return e;
  if (inertia != inertia.transpose())
    return Error{
        "payload_inertia must be symmetric (about the payload's centre, end-effector frame)"};
  if (mass == 0.0) {
    if (!inertia.isZero(0.0))
      return Error{"payload_inertia must be 0 when payload_mass = 0 (no payload)"};
    return std::nullopt;
  }
  // principal moments of a rigid body: >= 0 and each at most the sum of the other two
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double tol = 1e-12 * l.cwiseAbs().maxCoeff();
  if (l.minCoeff() < -tol || l[2] > l[0] + l[1] + tol)
    return Error{"payload_inertia has principal moments (" + format_number(l[0]) + ", " +
                 format_number(l[1]) + ", " + format_number(l[2]) +
                 "): each must be >= 0 and at most the sum of the other two (a rigid body)"};
  return std::nullopt;
}

MassProperties combine(const MassProperties& a, const MassProperties& b) noexcept {
  MassProperties c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  c.inertia =
      a.inertia + a.mass * steiner(a.com - c.com) + b.inertia + b.mass * steiner(b.com - c.com);
  return c;
}

}  // namespace robosmc
