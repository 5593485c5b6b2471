#include "robosmc/model/edda.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "small_llt.hpp"

namespace robosmc {
namespace {

MaybeError optional_per_joint(std::string_view name, const Vector& v, bool positive) {
  if (v.size() == 0) return std::nullopt;
  return first_error(require_size(name, v, 2),
                     positive ? require_positive(name, v) : require_nonnegative(name, v));
}

}  // namespace

MaybeError EddaParams::validate() const {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(theta[i]))
      return Error{"theta[" + std::to_string(i) + "] = " + format_number(theta[i]) + " must be finite"};
  if (!(theta[2] > 0.0)) return Error{"theta[2] = " + format_number(theta[2]) + " must be > 0 (M22 = θ3)"};
  // det M = θ1θ3 − θ3² − 0.09 θ4² cos² q2, smallest at cos² q2 = 1
  const double det_min = theta[0] * theta[2] - theta[2] * theta[2] - 0.09 * theta[3] * theta[3];
  if (!(det_min > 0.0))
    return Error{"theta: θ1θ3 − θ3² − 0.09θ4² = " + format_number(det_min) +
                 " must be > 0 (M would be singular at q2 = 0 or π)"};
  return first_error(require_nonnegative("gravity", gravity),
                     optional_per_joint("viscous_friction", viscous_friction, false),
                     optional_per_joint("coulomb_friction", coulomb_friction, false),
                     optional_per_joint("torque_limit", torque_limit, true));
}

EddaModel::EddaModel(const EddaParams& params) : params_(params) {
  if (auto e = params.validate()) throw std::invalid_argument("edda: " + e->message);
  init_dof(2);
  // validate() has checked what the setters check
  MaybeError err =
      set_friction(params.viscous_friction.size() ? params.viscous_friction : Vector::Zero(2),
                   params.coulomb_friction.size() ? params.coulomb_friction : Vector::Zero(2));
  if (!err && params.torque_limit.size()) err = set_torque_limit(params.torque_limit);
  if (err) throw std::invalid_argument("edda: " + err->message);
}

std::unique_ptr<RobotModel> EddaModel::clone() const { return std::make_unique<EddaModel>(*this); }

void EddaModel::mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) {
  const Eigen::Vector4d& th = params_.theta;
  const double c2 = std::cos(q[1]);
  // Galicki 2015, Section 4 (NOTES.md §2)
  M(0, 0) = th[0] + 0.6 * th[3] * c2;
  M(0, 1) = M(1, 0) = th[2] + 0.3 * th[3] * c2;
  M(1, 1) = th[2];
}

void EddaModel::coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) {
  // Christoffel form with h = −0.3 θ4 sin q2
  const double h = -0.3 * params_.theta[3] * std::sin(q[1]);
  C(0, 0) = h * qdot[1];
  C(0, 1) = h * (qdot[0] + qdot[1]);
  C(1, 0) = -h * qdot[0];
  C(1, 1) = 0.0;
}

void EddaModel::gravity(const Vector& q, Eigen::Ref<Vector> g) {
  const Eigen::Vector4d& th = params_.theta;
  const double c12 = std::cos(q[0] + q[1]);
  g[0] = params_.gravity * (th[1] * std::cos(q[0]) + th[3] * c12);
  g[1] = params_.gravity * th[3] * c12;
}

void EddaModel::bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) {
  // B(q̇1q̇2) + C(q̇1², q̇2²) + G: 0.3θ4 sin q2 (−2q̇1q̇2 − q̇2², q̇1²)
  const double k = 0.3 * params_.theta[3] * std::sin(q[1]);
  gravity(q, h);
  h[0] += k * (-2.0 * qdot[0] * qdot[1] - qdot[1] * qdot[1]);
  h[1] += k * qdot[0] * qdot[0];
}

void EddaModel::forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                 Eigen::Ref<Vector> qddot) {
  // mass_matrix, bias and RobotModel::friction in their order of operations (the generic path is
  // the reference: tests/model/edda_test.cpp)
  const Eigen::Vector4d& th = params_.theta;
  const double c2 = std::cos(q[1]), k = 0.3 * th[3] * std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]);
  double m[3][3];
  m[0][0] = th[0] + 0.6 * th[3] * c2;
  m[1][0] = th[2] + 0.3 * th[3] * c2;
  m[1][1] = th[2];
  const double h[2] = {
      params_.gravity * (th[1] * std::cos(q[0]) + th[3] * c12) +
          k * (-2.0 * qdot[0] * qdot[1] - qdot[1] * qdot[1]),
      params_.gravity * th[3] * c12 + k * qdot[0] * qdot[0]};
  double rhs[2];
  for (int i = 0; i < 2; ++i) {
    const double sign = qdot[i] > 0.0 ? 1.0 : (qdot[i] < 0.0 ? -1.0 : 0.0);
    rhs[i] = tau[i] - h[i] - (viscous_friction()[i] * qdot[i] + coulomb_friction()[i] * sign);
  }
  detail::small_llt_solve(2, m, rhs, qddot.data());
}

double EddaModel::potential_energy(const Vector& q) {
  const Eigen::Vector4d& th = params_.theta;
  return params_.gravity * (th[1] * std::sin(q[0]) + th[3] * std::sin(q[0] + q[1]));
}

}  // namespace robosmc
