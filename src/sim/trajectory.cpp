#include "robosmc/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <string>

namespace robosmc {
namespace {

// monotonicity limit of v/d for the septic Hermite basis (see the header)
constexpr double kMonotoneRatio = 35.0 / 19.0;

void throw_if(const MaybeError& error) {
  if (error) throw std::invalid_argument(error->message);
}

// sizes `ref` to n (a no-op, hence no allocation, when it already has that size)
void size_reference(Reference& ref, Eigen::Index n) noexcept {
  ref.q.resize(n);
  ref.qdot.resize(n);
  ref.qddot.resize(n);
  ref.qdddot.resize(n);
}

void fill_nan(Reference& ref) noexcept {
  // (no file-level NaN constant: metrics.cpp has one, and the unity build may batch the two)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ref.q.setConstant(nan);
  ref.qdot.setConstant(nan);
  ref.qddot.setConstant(nan);
  ref.qdddot.setConstant(nan);
}

void hold(const double* q, Reference& ref) noexcept {
  for (Eigen::Index i = 0; i < ref.q.size(); ++i) ref.q[i] = q[i];
  ref.qdot.setZero();
  ref.qddot.setZero();
  ref.qdddot.setZero();
}

// value and first three derivatives in s of sum_j c[j] s^j (Horner; d2 and d3 scaled at the end)
struct Poly {
  double p, d1, d2, d3;
};
Poly horner(const double* c, int n_coeffs, double s) noexcept {
  double p = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
  for (int j = n_coeffs - 1; j >= 0; --j) {
    d3 = d3 * s + d2;
    d2 = d2 * s + d1;
    d1 = d1 * s + p;
    p = p * s + c[j];
  }
  return {p, d1, 2.0 * d2, 6.0 * d3};
}

MaybeError require_finite_scalar(std::string_view name, double v) {
  if (std::isfinite(v)) return std::nullopt;
  return Error{std::string(name) + " = " + format_number(v) + " must be finite"};
}

MaybeError validate_nonempty(std::string_view name, const Vector& v) {
  if (v.size() >= 1) return std::nullopt;
  return Error{std::string(name) + " is empty, expected at least one joint"};
}

// rest-to-rest q0 + Δ σ(τ) with σ given by its coefficients in τ
void evaluate_rest_to_rest(const PointToPointParams& p, const double* sigma, int n_coeffs, double t,
                           Reference& ref) noexcept {
  size_reference(ref, p.q0.size());
  if (std::isnan(t)) return fill_nan(ref);
  if (t < p.t0) return hold(p.q0.data(), ref);
  if (t >= p.t0 + p.duration) return hold(p.q1.data(), ref);
  const double T = p.duration;
  const Poly s = horner(sigma, n_coeffs, (t - p.t0) / T);
  for (Eigen::Index i = 0; i < p.q0.size(); ++i) {
    const double delta = p.q1[i] - p.q0[i];
    ref.q[i] = p.q0[i] + delta * s.p;
    ref.qdot[i] = delta * s.d1 / T;
    ref.qddot[i] = delta * s.d2 / (T * T);
    ref.qdddot[i] = delta * s.d3 / (T * T * T);
  }
}

}  // namespace

Trajectory::~Trajectory() = default;

// ---- constant ----------------------------------------------------------------------------------

MaybeError ConstantParams::validate() const {
  return first_error(validate_nonempty("q", q), require_finite("q", q));
}

ConstantTrajectory::ConstantTrajectory(const ConstantParams& params) : q_(params.q) {
  throw_if(params.validate());
}

void ConstantTrajectory::evaluate(double t, Reference& ref) const noexcept {
  size_reference(ref, q_.size());
  if (std::isnan(t)) return fill_nan(ref);
  hold(q_.data(), ref);
}

// ---- point-to-point ----------------------------------------------------------------------------

MaybeError PointToPointParams::validate() const {
  return first_error(validate_nonempty("q0", q0), require_finite("q0", q0),
                     require_size("q1", q1, q0.size()), require_finite("q1", q1),
                     require_finite_scalar("t0", t0), require_positive("duration", duration));
}

CubicTrajectory::CubicTrajectory(const PointToPointParams& params) : p_(params) {
  throw_if(params.validate());
}

void CubicTrajectory::evaluate(double t, Reference& ref) const noexcept {
  static constexpr double sigma[] = {0.0, 0.0, 3.0, -2.0};  // 3τ² − 2τ³
  evaluate_rest_to_rest(p_, sigma, 4, t, ref);
}

QuinticTrajectory::QuinticTrajectory(const PointToPointParams& params) : p_(params) {
  throw_if(params.validate());
}

void QuinticTrajectory::evaluate(double t, Reference& ref) const noexcept {
  static constexpr double sigma[] = {0.0, 0.0, 0.0, 10.0, -15.0, 6.0};  // 10τ³ − 15τ⁴ + 6τ⁵
  evaluate_rest_to_rest(p_, sigma, 6, t, ref);
}

// ---- sinusoid ----------------------------------------------------------------------------------

MaybeError SinusoidParams::validate() const {
  const Eigen::Index n = offset.size();
  return first_error(validate_nonempty("offset", offset), require_finite("offset", offset),
                     require_size("amplitude", amplitude, n),
                     require_finite("amplitude", amplitude), require_size("omega", omega, n),
                     require_finite("omega", omega), require_size("phase", phase, n),
                     require_finite("phase", phase));
}

SinusoidTrajectory::SinusoidTrajectory(const SinusoidParams& params) : p_(params) {
  throw_if(params.validate());
}

double SinusoidTrajectory::duration() const noexcept {
  for (Eigen::Index i = 0; i < p_.offset.size(); ++i)
    if (p_.amplitude[i] * p_.omega[i] != 0.0) return std::numeric_limits<double>::infinity();
  return 0.0;
}

void SinusoidTrajectory::evaluate(double t, Reference& ref) const noexcept {
  size_reference(ref, p_.offset.size());
  for (Eigen::Index i = 0; i < p_.offset.size(); ++i) {
    const double a = p_.amplitude[i], w = p_.omega[i];
    const double sn = std::sin(w * t + p_.phase[i]), cs = std::cos(w * t + p_.phase[i]);
    ref.q[i] = p_.offset[i] + a * sn;
    ref.qdot[i] = a * w * cs;
    ref.qddot[i] = -a * w * w * sn;
    ref.qdddot[i] = -a * w * w * w * cs;
  }
}

// ---- multisine --------------------------------------------------------------------------------

MaybeError MultisineParams::validate() const {
  const Eigen::Index n = offset.size();
  auto shape = [n, this](const char* name, const Matrix& m) -> MaybeError {
    if (m.rows() != n || m.cols() != amplitude.cols())
      return Error{std::string(name) + " is " + std::to_string(m.rows()) + "x" +
                   std::to_string(m.cols()) + ", expected " + std::to_string(n) + "x" +
                   std::to_string(amplitude.cols()) + " (a row per joint, a column per sine)"};
    if (!m.allFinite()) return Error{std::string(name) + " must be finite"};
    return std::nullopt;
  };
  if (auto err = first_error(validate_nonempty("offset", offset), require_finite("offset", offset)))
    return err;
  if (amplitude.cols() < 1)
    return Error{"amplitude has no sine, expected at least one column"};
  return first_error(shape("amplitude", amplitude), shape("omega", omega),
                     shape("phase", phase));
}

MultisineTrajectory::MultisineTrajectory(const MultisineParams& params) : p_(params) {
  throw_if(params.validate());
}

double MultisineTrajectory::duration() const noexcept {
  return (p_.amplitude.array() * p_.omega.array() != 0.0).any()
             ? std::numeric_limits<double>::infinity()
             : 0.0;
}

void MultisineTrajectory::evaluate(double t, Reference& ref) const noexcept {
  size_reference(ref, p_.offset.size());
  for (Eigen::Index i = 0; i < p_.offset.size(); ++i) {
    double q = p_.offset[i], v = 0.0, a = 0.0, j = 0.0;
    for (Eigen::Index k = 0; k < p_.amplitude.cols(); ++k) {
      const double A = p_.amplitude(i, k), w = p_.omega(i, k);
      const double sn = std::sin(w * t + p_.phase(i, k)), cs = std::cos(w * t + p_.phase(i, k));
      q += A * sn;
      v += A * w * cs;
      a -= A * w * w * sn;
      j -= A * w * w * w * cs;
    }
    ref.q[i] = q;
    ref.qdot[i] = v;
    ref.qddot[i] = a;
    ref.qdddot[i] = j;
  }
}

// ---- via points --------------------------------------------------------------------------------

MaybeError ViaPointParams::validate() const {
  const auto k = static_cast<Eigen::Index>(times.size());
  if (k < 2) return Error{"times has " + std::to_string(k) + " values, expected at least 2"};
  for (std::size_t j = 0; j < times.size(); ++j) {
    if (!std::isfinite(times[j]))
      return Error{"times[" + std::to_string(j) + "] = " + format_number(times[j]) + " must be finite"};
    if (j > 0 && !(times[j] > times[j - 1]))
      return Error{"times[" + std::to_string(j) + "] = " + format_number(times[j]) + " must be > times[" +
                   std::to_string(j - 1) + "] = " + format_number(times[j - 1]) +
                   " (strictly increasing)"};
  }
  if (points.rows() < 1)
    return Error{"points has 0 rows, expected one row per joint (at least one)"};
  if (points.cols() != k)
    return Error{"points has " + std::to_string(points.cols()) + " columns, expected " +
                 std::to_string(k) + " (one per knot time)"};
  for (Eigen::Index c = 0; c < points.cols(); ++c)
    for (Eigen::Index r = 0; r < points.rows(); ++r)
      if (!std::isfinite(points(r, c)))
        return Error{"points(" + std::to_string(r) + ", " + std::to_string(c) +
                     ") = " + format_number(points(r, c)) + " must be finite"};
  if (velocities.size() == 0) return std::nullopt;
  if (velocities.rows() != points.rows() || velocities.cols() != k)
    return Error{"velocities is " + std::to_string(velocities.rows()) + "x" +
                 std::to_string(velocities.cols()) + ", expected " + std::to_string(points.rows()) +
                 "x" + std::to_string(k) + " (like points) or empty for automatic velocities"};
  for (Eigen::Index c = 0; c < velocities.cols(); ++c)
    for (Eigen::Index r = 0; r < velocities.rows(); ++r)
      if (!std::isfinite(velocities(r, c)))
        return Error{"velocities(" + std::to_string(r) + ", " + std::to_string(c) +
                     ") = " + format_number(velocities(r, c)) + " must be finite"};
  return std::nullopt;
}

Matrix ViaPointTrajectory::automatic_velocities(const std::vector<double>& times,
                                                const Matrix& points) {
  const Eigen::Index n = points.rows(), k = points.cols();
  Matrix v = Matrix::Zero(n, k);
  for (Eigen::Index c = 1; c + 1 < k; ++c) {
    const double h0 = times[c] - times[c - 1], h1 = times[c + 1] - times[c];
    // Fritsch–Butland weights
    const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d0 = (points(i, c) - points(i, c - 1)) / h0;
      const double d1 = (points(i, c + 1) - points(i, c)) / h1;
      // zero at extrema and next to flat segments
      if (!(d0 * d1 > 0.0)) continue;
      const double mean = (w1 + w2) / (w1 / d0 + w2 / d1);
      // limit to the monotone region of the septic basis
      const double bound = kMonotoneRatio * std::min(std::abs(d0), std::abs(d1));
      v(i, c) = std::clamp(mean, -bound, bound);
    }
  }
  return v;
}

ViaPointTrajectory::ViaPointTrajectory(const ViaPointParams& params) {
  throw_if(params.validate());
  dof_ = params.points.rows();
  times_ = params.times;
  points_ = params.points;
  velocities_ =
      params.velocities.size() == 0 ? automatic_velocities(times_, points_) : params.velocities;
  // coefficients of q(s) = p0 + Δ h(s) + T (v0 g0(s) + v1 g1(s)) in powers of s
  const Eigen::Index segments = points_.cols() - 1;
  coeffs_.assign(static_cast<std::size_t>(segments * dof_ * 8), 0.0);
  for (Eigen::Index k = 0; k < segments; ++k) {
    const double T = times_[k + 1] - times_[k];
    for (Eigen::Index i = 0; i < dof_; ++i) {
      const double p0 = points_(i, k), delta = points_(i, k + 1) - p0;
      const double v0 = T * velocities_(i, k), v1 = T * velocities_(i, k + 1);
      double* c = &coeffs_[static_cast<std::size_t>((k * dof_ + i) * 8)];
      c[0] = p0;
      c[1] = v0;
      c[4] = 35.0 * delta - 20.0 * v0 - 15.0 * v1;
      c[5] = -84.0 * delta + 45.0 * v0 + 39.0 * v1;
      c[6] = 70.0 * delta - 36.0 * v0 - 34.0 * v1;
      c[7] = -20.0 * delta + 10.0 * v0 + 10.0 * v1;
    }
  }
}

void ViaPointTrajectory::evaluate(double t, Reference& ref) const noexcept {
  size_reference(ref, dof_);
  if (std::isnan(t)) return fill_nan(ref);
  if (t < times_.front()) return hold(points_.col(0).data(), ref);
  if (t >= times_.back()) return hold(points_.col(points_.cols() - 1).data(), ref);
  // segment k with t_k <= t < t_{k+1}
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<Eigen::Index>(it - times_.begin()) - 1;
  const double T = times_[k + 1] - times_[k];
  const double s = (t - times_[k]) / T;
  for (Eigen::Index i = 0; i < dof_; ++i) {
    const Poly p = horner(&coeffs_[static_cast<std::size_t>((k * dof_ + i) * 8)], 8, s);
    ref.q[i] = p.p;
    ref.qdot[i] = p.d1 / T;
    ref.qddot[i] = p.d2 / (T * T);
    ref.qdddot[i] = p.d3 / (T * T * T);
  }
}

// ---- checks ------------------------------------------------------------------------------------

MaybeError check_within_limits(const Trajectory& trajectory, const Vector& q_min,
                               const Vector& q_max, double t_end, double dt) {
  const Eigen::Index n = trajectory.dof();
  if (auto err = first_error(require_size("q_min", q_min, n), require_size("q_max", q_max, n),
                             require_nonnegative("t_end", t_end), require_positive("dt", dt)))
    return err;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(q_min[i] <= q_max[i]))
      return Error{"q_min[" + std::to_string(i) + "] = " + format_number(q_min[i]) + " must be <= q_max[" +
                   std::to_string(i) + "] = " + format_number(q_max[i])};

  Reference ref(n);
  auto check_at = [&](double t) -> MaybeError {
    trajectory.evaluate(t, ref);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::isfinite(ref.q[i]) && q_min[i] <= ref.q[i] && ref.q[i] <= q_max[i]) continue;
      const std::string q = "q[" + std::to_string(i) + "] = " + format_number(ref.q[i]);
      const std::string at = " at t = " + format_number(t) + " s";
      if (!std::isfinite(ref.q[i])) return Error{q + " is not finite" + at};
      if (ref.q[i] < q_min[i])
        return Error{q + " < q_min[" + std::to_string(i) + "] = " + format_number(q_min[i]) + at};
      return Error{q + " > q_max[" + std::to_string(i) + "] = " + format_number(q_max[i]) + at};
    }
    // the derivatives the controllers use must be finite too
    for (const auto& [name, v] : {std::pair<const char*, const Vector&>{"qdot", ref.qdot},
                                  {"qddot", ref.qddot}, {"qdddot", ref.qdddot}})
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
          return Error{std::string(name) + "[" + std::to_string(i) + "] = " + format_number(v[i]) +
                       " is not finite at t = " + format_number(t) + " s"};
    return std::nullopt;
  };
  // t_k = k dt for k = 0..floor(t_end / dt), then t_end itself
  const auto steps = static_cast<long long>(std::floor(t_end / dt));
  for (long long k = 0; k <= steps; ++k)
    if (auto err = check_at(static_cast<double>(k) * dt)) return err;
  if (static_cast<double>(steps) * dt < t_end) return check_at(t_end);
  return std::nullopt;
}

}  // namespace robosmc
