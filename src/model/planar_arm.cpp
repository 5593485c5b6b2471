#include "robosmc/model/planar_arm.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "small_llt.hpp"

namespace robosmc {
namespace {

// an optional per-link vector: empty, or n values checked by `check`
template <typename Check>
MaybeError optional_vector(std::string_view name, const Vector& v, Eigen::Index n, Check check) {
  if (v.size() == 0) return std::nullopt;
  return first_error(require_size(name, v, n), check(name, v));
}

Vector or_default(const Vector& v, const Vector& fallback) {
  return v.size() ? v : fallback;
}

// numbers in messages as the core checks print them
}  // namespace

PlanarArmParams PlanarArmParams::uniform(Eigen::Index n, double length, double mass) {
  PlanarArmParams p;
  p.lengths = Vector::Constant(n, length);
  p.masses = Vector::Constant(n, mass);
  return p;
}

MaybeError PlanarArmParams::validate() const {
  const Eigen::Index n = lengths.size();
  if (n == 0) return Error{"lengths has 0 values, expected at least 1 link"};
  auto nonneg = [](std::string_view name, const Vector& v) { return require_nonnegative(name, v); };
  auto finite = [](std::string_view name, const Vector& v) { return require_finite(name, v); };
  auto any = [](std::string_view, const Vector&) -> MaybeError { return std::nullopt; };
  auto limit = [](std::string_view name, const Vector& v) { return require_limit(name, v); };
  if (auto e = first_error(
          require_positive("lengths", lengths), require_size("masses", masses, n),
          require_positive("masses", masses), optional_vector("com", com, n, finite),
          optional_vector("inertia", inertia, n, nonneg),
          optional_vector("armature", armature, n, nonneg), require_nonnegative("gravity", gravity),
          optional_vector("viscous_friction", viscous_friction, n, nonneg),
          optional_vector("coulomb_friction", coulomb_friction, n, nonneg),
          optional_vector("q_min", q_min, n, any), optional_vector("q_max", q_max, n, any),
          optional_vector("torque_limit", torque_limit, n, limit)))
    return e;
  if (!gravity_direction.allFinite() || !(gravity_direction.norm() > 0.0))
    return Error{"gravity_direction = (" + format_number(gravity_direction.x()) + ", " +
                 format_number(gravity_direction.y()) + ") must be finite and non-zero"};
  if (q_min.size() != q_max.size())
    return Error{"q_min and q_max must both be given or both be empty"};
  for (Eigen::Index i = 0; i < q_min.size(); ++i)
    if (!(q_min[i] < q_max[i]))
      return Error{"q_min[" + std::to_string(i) + "] = " + format_number(q_min[i]) + " must be < q_max[" +
                   std::to_string(i) + "] = " + format_number(q_max[i])};
  // each link must resist rotation about its own joint, so that M(q) > 0 everywhere
  const Vector lc = or_default(com, 0.5 * lengths);
  const Vector I = or_default(inertia, masses.cwiseProduct(lengths.cwiseAbs2()) / 12.0);
  const Vector J = or_default(armature, Vector::Zero(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    const double about_joint = I[k] + masses[k] * lc[k] * lc[k] + J[k];
    if (!(about_joint > 0.0))
      return Error{"link " + std::to_string(k) + ": inertia + mass * com^2 + armature = " +
                   format_number(about_joint) + " must be > 0 (M would be singular)"};
  }
  // a payload only adds to the last link's inertia about its joint
  if (auto e = payload.validate()) return e;
  if (payload.offset.y() != 0.0)
    return Error{"payload_offset[1] = " + format_number(payload.offset.y()) +
                 " must be 0 for a planar arm (its centres of mass lie on the links' lines)"};
  return std::nullopt;
}

PlanarArm::PlanarArm(const PlanarArmParams& params) : params_(params), n_(params.lengths.size()) {
  if (auto e = params.validate()) throw std::invalid_argument("planar_arm: " + e->message);
  const Vector& l = params.lengths;
  init_dof(n_);
  masses_ = params.masses;
  lc_ = or_default(params.com, 0.5 * l);
  inertia_ = or_default(params.inertia, masses_.cwiseProduct(l.cwiseAbs2()) / 12.0);
  armature_ = or_default(params.armature, Vector::Zero(n_));
  ghat_ = params.gravity_direction.normalized();

  // the payload becomes part of the last link (in its frame: x along the link, z the joint axis);
  // none (mass 0) leaves every number as it is
  if (!params.payload.empty()) {
    const Eigen::Index k = n_ - 1;
    MassProperties link;
    link.mass = masses_[k];
    link.com = Eigen::Vector3d(lc_[k], 0.0, 0.0);
    link.inertia(2, 2) = inertia_[k];
    MassProperties load{params.payload.mass, params.payload.offset, params.payload.inertia};
    load.com.x() += l[k];
    const MassProperties sum = combine(link, load);
    masses_[k] = sum.mass;
    lc_[k] = sum.com.x();
    inertia_[k] = sum.inertia(2, 2);
  }
  const Vector& m = masses_;

  // r_ka = l_a (a < k), lc_k (a = k); P_ab = Σ_{k≥max(a,b)} m_k r_ka r_kb; ρ_a = Σ_{k≥a} m_k r_ka
  auto r = [&](Eigen::Index k, Eigen::Index a) { return a < k ? l[a] : lc_[k]; };
  P_ = Matrix::Zero(n_, n_);
  rho_ = Vector::Zero(n_);
  for (Eigen::Index a = 0; a < n_; ++a) {
    for (Eigen::Index k = a; k < n_; ++k) rho_[a] += m[k] * r(k, a);
    for (Eigen::Index b = 0; b < n_; ++b)
      for (Eigen::Index k = std::max(a, b); k < n_; ++k) P_(a, b) += m[k] * r(k, a) * r(k, b);
  }

  // validate() has checked what the setters check
  MaybeError err = set_friction(or_default(params.viscous_friction, Vector::Zero(n_)),
                                or_default(params.coulomb_friction, Vector::Zero(n_)));
  if (!err && params.q_min.size()) err = set_joint_limits(params.q_min, params.q_max);
  if (!err && params.torque_limit.size()) err = set_torque_limit(params.torque_limit);
  if (err) throw std::invalid_argument("planar_arm: " + err->message);

  phi_ = cos_ = sin_ = omega_ = y_ = angles_q_ = Vector::Zero(n_);
}

std::string PlanarArm::name() const {
  return params_.model_name.empty() ? "planar_arm(" + std::to_string(n_) + ")" : params_.model_name;
}

std::unique_ptr<RobotModel> PlanarArm::clone() const {
  return std::make_unique<PlanarArm>(*this);
}

void PlanarArm::angles(const Vector& q) {
  // the same q bit for bit gives the same angles and sines
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(n_);
  if (angles_valid_ && std::memcmp(q.data(), angles_q_.data(), bytes) == 0) return;
  angles_q_ = q;
  angles_valid_ = true;
  double phi = 0.0;
  for (Eigen::Index a = 0; a < n_; ++a) {
    phi += q[a];
    phi_[a] = phi;
    cos_[a] = std::cos(phi);
    sin_[a] = std::sin(phi);
  }
}

double PlanarArm::dV_dphi(Eigen::Index a) const {
  // V = -|g| Σ ρ_a ĝ·(cos φ_a, sin φ_a)  =>  ∂V/∂φ_a = |g| ρ_a (ĝx sin φ_a − ĝy cos φ_a)
  return params_.gravity * rho_[a] * (ghat_.x() * sin_[a] - ghat_.y() * cos_[a]);
}

void PlanarArm::suffix_sum(Eigen::Ref<Matrix> X) {
  const Eigen::Index n = X.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = n - 2; i >= 0; --i) X(i, j) += X(i + 1, j);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = n - 2; j >= 0; --j) X(i, j) += X(i, j + 1);
}

void PlanarArm::mass_matrix(const Vector& q, Eigen::Ref<Matrix> M) {
  angles(q);
  // H_ab = P_ab cos(φ_a − φ_b) + δ_ab I_a in absolute angles, then M = Lᵀ H L + diag(J)
  for (Eigen::Index b = 0; b < n_; ++b)
    for (Eigen::Index a = 0; a < n_; ++a)
      M(a, b) = P_(a, b) * (cos_[a] * cos_[b] + sin_[a] * sin_[b]);
  M.diagonal() += inertia_;
  suffix_sum(M);
  M.diagonal() += armature_;
}

void PlanarArm::coriolis_matrix(const Vector& q, const Vector& qdot, Eigen::Ref<Matrix> C) {
  angles(q);
  double w = 0.0;
  for (Eigen::Index a = 0; a < n_; ++a) omega_[a] = (w += qdot[a]);
  // Christoffel matrix of H in absolute angles: (C_φ)_ab = P_ab sin(φ_a − φ_b) ω_b; C = Lᵀ C_φ L
  for (Eigen::Index b = 0; b < n_; ++b)
    for (Eigen::Index a = 0; a < n_; ++a)
      C(a, b) = P_(a, b) * (sin_[a] * cos_[b] - cos_[a] * sin_[b]) * omega_[b];
  suffix_sum(C);
}

void PlanarArm::gravity(const Vector& q, Eigen::Ref<Vector> g) {
  angles(q);
  // g = Lᵀ ∂V/∂φ: g_i = Σ_{a≥i} ∂V/∂φ_a
  double acc = 0.0;
  for (Eigen::Index a = n_ - 1; a >= 0; --a) g[a] = (acc += dV_dphi(a));
}

void PlanarArm::bias(const Vector& q, const Vector& qdot, Eigen::Ref<Vector> h) {
  angles(q);
  double w = 0.0;
  for (Eigen::Index a = 0; a < n_; ++a) omega_[a] = (w += qdot[a]);
  // y = C_φ ω + ∂V/∂φ, then h = Lᵀ y
  for (Eigen::Index a = 0; a < n_; ++a) {
    double ya = dV_dphi(a);
    for (Eigen::Index b = 0; b < n_; ++b)
      ya += P_(a, b) * (sin_[a] * cos_[b] - cos_[a] * sin_[b]) * omega_[b] * omega_[b];
    y_[a] = ya;
  }
  double acc = 0.0;
  for (Eigen::Index a = n_ - 1; a >= 0; --a) h[a] = (acc += y_[a]);
}

template <int N>
void PlanarArm::small_forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                       Eigen::Ref<Vector> qddot) const noexcept {
  // mass_matrix, bias and RobotModel::friction written out for N links, in their order of
  // operations (the generic path is the reference: tests/model/planar_arm_test.cpp)
  double c[N], s[N], w[N];
  double phi = 0.0, omega = 0.0;
  for (int a = 0; a < N; ++a) {
    phi += q[a];
    c[a] = std::cos(phi);
    s[a] = std::sin(phi);
    w[a] = (omega += qdot[a]);
  }
  double m[3][3], y[N];
  for (int a = 0; a < N; ++a) {
    y[a] = params_.gravity * rho_[a] * (ghat_.x() * s[a] - ghat_.y() * c[a]);
    for (int b = 0; b < N; ++b) {
      m[a][b] = P_(a, b) * (c[a] * c[b] + s[a] * s[b]);
      y[a] += P_(a, b) * (s[a] * c[b] - c[a] * s[b]) * w[b] * w[b];
    }
    m[a][a] += inertia_[a];
  }
  // Lᵀ (·) L as suffix_sum does it: down the columns, then along the rows
  for (int j = 0; j < N; ++j)
    for (int i = N - 2; i >= 0; --i) m[i][j] += m[i + 1][j];
  for (int i = 0; i < N; ++i)
    for (int j = N - 2; j >= 0; --j) m[i][j] += m[i][j + 1];
  double rhs[N], h = 0.0;
  for (int a = N - 1; a >= 0; --a) {
    m[a][a] += armature_[a];
    h += y[a];
    const double sign = qdot[a] > 0.0 ? 1.0 : (qdot[a] < 0.0 ? -1.0 : 0.0);
    const double f = viscous_friction()[a] * qdot[a] + coulomb_friction()[a] * sign;
    rhs[a] = tau[a] - h - f;
  }
  detail::small_llt_solve(N, m, rhs, qddot.data());
}

void PlanarArm::forward_dynamics(const Vector& q, const Vector& qdot, const Vector& tau,
                                 Eigen::Ref<Vector> qddot) {
  switch (n_) {
    case 1: return small_forward_dynamics<1>(q, qdot, tau, qddot);
    case 2: return small_forward_dynamics<2>(q, qdot, tau, qddot);
    case 3: return small_forward_dynamics<3>(q, qdot, tau, qddot);
    default: RobotModel::forward_dynamics(q, qdot, tau, qddot);
  }
}

double PlanarArm::potential_energy(const Vector& q) {
  angles(q);
  double v = 0.0;
  for (Eigen::Index a = 0; a < n_; ++a)
    v -= params_.gravity * rho_[a] * (ghat_.x() * cos_[a] + ghat_.y() * sin_[a]);
  return v;
}

Eigen::Vector3d PlanarArm::end_effector_position(const Vector& q) {
  angles(q);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (Eigen::Index a = 0; a < n_; ++a) {
    p.x() += params_.lengths[a] * cos_[a];
    p.y() += params_.lengths[a] * sin_[a];
  }
  return p;
}

}  // namespace robosmc
