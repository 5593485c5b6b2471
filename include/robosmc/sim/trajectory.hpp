#pragma once
/// \file
/// Desired joint trajectories q_d(t) with their derivatives up to the jerk, and a limit check.
///
/// Every kind is built from a plain parameter struct. Construction validates the parameters and
/// throws `std::invalid_argument` with `validate()`'s message (which names the value, the index
/// and the rule); call `validate()` first to get the error as a value instead. Construction is not
/// real-time safe (it may allocate); `evaluate()` is: noexcept, no allocation, bounded time.
///
/// Conventions shared by every kind:
///  - `evaluate(t, ref)` writes q_d, q̇_d, q̈_d and d³q_d/dt³ into `ref`, which must be pre-sized
///    to dof() (a wrongly sized `ref` is resized, which allocates — do that outside the loop);
///  - a NaN `t` writes NaN everywhere (the controllers' input gate then holds their command);
///  - piecewise definitions are right-continuous: at a switching instant the later piece applies;
///  - outside its active interval a trajectory holds its end point with zero derivatives.
///
/// Usage:
/// \code
///   robosmc::PointToPointParams p;
///   p.q0 = Vector::Zero(2);
///   p.q1 = Vector::Constant(2, 1.0);
///   p.duration = 2.0;
///   if (auto err = p.validate()) { /* report err->message */ }
///   robosmc::QuinticTrajectory traj(p);
///   robosmc::Reference ref(traj.dof());
///   traj.evaluate(0.5, ref);  // every control sample
/// \endcode

#include <limits>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

/// The interface every desired trajectory implements.
class Trajectory {
 public:
  virtual ~Trajectory();

  /// Number of joints.
  virtual Eigen::Index dof() const noexcept = 0;
  /// Absolute time [s] after which the trajectory is constant: 0 for a constant, +inf for a
  /// sinusoid that moves forever.
  virtual double duration() const noexcept = 0;
  /// Fills ref.q, ref.qdot, ref.qddot, ref.qdddot at time t [s]. Real-time safe when `ref` is
  /// pre-sized to dof().
  virtual void evaluate(double t, Reference& ref) const noexcept = 0;
};

// ---- constant ----------------------------------------------------------------------------------

struct ConstantParams {
  Vector q;  ///< the held position [rad]; its size is the dof (>= 1)

  MaybeError validate() const;
};

/// q_d(t) = q, all derivatives zero.
class ConstantTrajectory final : public Trajectory {
 public:
  using Params = ConstantParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit ConstantTrajectory(const ConstantParams& params);

  Eigen::Index dof() const noexcept override { return q_.size(); }
  double duration() const noexcept override { return 0.0; }
  void evaluate(double t, Reference& ref) const noexcept override;

 private:
  Vector q_;
};

// ---- rest-to-rest point-to-point (cubic and quintic) -------------------------------------------

/// A rest-to-rest motion from q0 to q1 over [t0, t0 + duration]; q0 is held before t0 and q1
/// after t0 + duration.
struct PointToPointParams {
  Vector q0;              ///< start position [rad]; its size is the dof (>= 1)
  Vector q1;              ///< end position [rad], same size as q0
  double t0 = 0.0;        ///< start time [s]
  double duration = 1.0;  ///< motion time T [s], > 0

  MaybeError validate() const;
};

/// Cubic rest-to-rest: with τ = (t − t0)/T ∈ [0, 1) and Δ = q1 − q0,
/// \f[ q_d = q_0 + \Delta\,(3\tau^2 - 2\tau^3),\quad
///     \dot q_d = \tfrac{\Delta}{T}(6\tau - 6\tau^2),\quad
///     \ddot q_d = \tfrac{\Delta}{T^2}(6 - 12\tau),\quad
///     q_d^{(3)} = -\tfrac{12\Delta}{T^3}. \f]
/// Zero velocity at both ends; the acceleration jumps at t0 and t0 + T (the jerk is impulsive there
/// and reported as the interior constant on [t0, t0 + T) and 0 outside).
class CubicTrajectory final : public Trajectory {
 public:
  using Params = PointToPointParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit CubicTrajectory(const PointToPointParams& params);

  Eigen::Index dof() const noexcept override { return p_.q0.size(); }
  double duration() const noexcept override { return p_.t0 + p_.duration; }
  void evaluate(double t, Reference& ref) const noexcept override;
  const PointToPointParams& params() const noexcept { return p_; }

 private:
  PointToPointParams p_;
};

/// Quintic rest-to-rest (zero velocity and acceleration at both ends): with τ and Δ as above,
/// \f[ q_d = q_0 + \Delta\,(10\tau^3 - 15\tau^4 + 6\tau^5),\quad
///     \dot q_d = \tfrac{\Delta}{T}(30\tau^2 - 60\tau^3 + 30\tau^4), \f]
/// \f[ \ddot q_d = \tfrac{\Delta}{T^2}(60\tau - 180\tau^2 + 120\tau^3),\quad
///     q_d^{(3)} = \tfrac{\Delta}{T^3}(60 - 360\tau + 360\tau^2). \f]
/// q, q̇, q̈ are continuous; the jerk jumps by 60Δ/T³ at both ends.
class QuinticTrajectory final : public Trajectory {
 public:
  using Params = PointToPointParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit QuinticTrajectory(const PointToPointParams& params);

  Eigen::Index dof() const noexcept override { return p_.q0.size(); }
  double duration() const noexcept override { return p_.t0 + p_.duration; }
  void evaluate(double t, Reference& ref) const noexcept override;
  const PointToPointParams& params() const noexcept { return p_; }

 private:
  PointToPointParams p_;
};

// ---- sinusoid ----------------------------------------------------------------------------------

/// Per joint i: q_i(t) = offset_i + amplitude_i · sin(omega_i t + phase_i). All four vectors have
/// the same size (the dof, >= 1).
struct SinusoidParams {
  Vector offset;     ///< [rad]
  Vector amplitude;  ///< [rad]
  Vector omega;      ///< angular frequency [rad/s]
  Vector phase;      ///< [rad]

  MaybeError validate() const;
};

/// \f[ q_d = o + A\sin(\omega t + \varphi),\ \dot q_d = A\omega\cos(\cdot),\quad
///     \ddot q_d = -A\omega^2\sin(\cdot),\ q_d^{(3)} = -A\omega^3\cos(\cdot) \f] (per joint).
/// duration() is +inf unless every joint has A_i ω_i = 0 (then 0).
class SinusoidTrajectory final : public Trajectory {
 public:
  using Params = SinusoidParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit SinusoidTrajectory(const SinusoidParams& params);

  Eigen::Index dof() const noexcept override { return p_.offset.size(); }
  double duration() const noexcept override;
  void evaluate(double t, Reference& ref) const noexcept override;
  const SinusoidParams& params() const noexcept { return p_; }

 private:
  SinusoidParams p_;
};

/// A sum of K sines per joint: row i of each matrix is joint i, column k sine k.
struct MultisineParams {
  Vector offset;     ///< [rad], one per joint
  Matrix amplitude;  ///< dof × K [rad]
  Matrix omega;      ///< dof × K angular frequencies [rad/s]
  Matrix phase;      ///< dof × K [rad]

  MaybeError validate() const;
};

/// \f[ q_d = o + \sum_k A_k\sin(\omega_k t + \varphi_k) \f] per joint, and its derivatives
/// term by term. What an identification excitation needs when one sine per joint is not enough
/// (with one sine, q − o and q̈ are collinear: a position-dependent torque cannot be told from
/// inertia; estimation/diagonal_identification.hpp). duration() as SinusoidTrajectory's.
class MultisineTrajectory final : public Trajectory {
 public:
  using Params = MultisineParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit MultisineTrajectory(const MultisineParams& params);

  Eigen::Index dof() const noexcept override { return p_.offset.size(); }
  double duration() const noexcept override;
  void evaluate(double t, Reference& ref) const noexcept override;
  const MultisineParams& params() const noexcept { return p_; }

 private:
  MultisineParams p_;
};

// ---- via points --------------------------------------------------------------------------------

/// Knots (t_k, p_k), k = 0..K−1, K >= 2, with strictly increasing finite times.
struct ViaPointParams {
  std::vector<double> times;  ///< knot times t_k [s], strictly increasing
  Matrix points;              ///< dof × K: column k is p_k, the position at t_k [rad]
  Matrix velocities;          ///< dof × K knot velocities v_k [rad/s]; empty (0 × 0) = automatic

  MaybeError validate() const;
};

/// A via-point trajectory continuous up to the jerk, made of septic (7th-order) Hermite segments.
///
/// On segment k, with T = t_{k+1} − t_k, s = (t − t_k)/T and Δ = p_{k+1} − p_k,
/// \f[ q_d(s) = p_k + \Delta\,h(s) + T\,(v_k\,g_0(s) + v_{k+1}\,g_1(s)), \f]
/// \f[ h = 35s^4 - 84s^5 + 70s^6 - 20s^7,\quad g_0 = s - 20s^4 + 45s^5 - 36s^6 + 10s^7,\quad
///     g_1 = -15s^4 + 39s^5 - 34s^6 + 10s^7, \f]
/// so that every knot has q = p_k, q̇ = v_k and q̈ = q⁽³⁾ = 0 from both sides: q, q̇, q̈ and the
/// jerk are continuous (the snap is not). p_0 is held before t_0 and p_{K−1} after t_{K−1}.
///
/// Automatic knot velocities (when `velocities` is empty), with the slopes
/// d_k = (p_{k+1} − p_k)/(t_{k+1} − t_k), per joint:
///  - v_0 = v_{K−1} = 0, and v_k = 0 where d_{k−1} d_k <= 0 (a local extremum or a flat side);
///  - otherwise the Fritsch–Butland weighted harmonic mean
///    \f$ v_k = \frac{w_1 + w_2}{w_1/d_{k-1} + w_2/d_k},\ w_1 = 2T_k + T_{k-1},\quad
///        w_2 = T_k + 2T_{k-1} \f$,
///    limited to \f$ |v_k| \le \tfrac{35}{19}\min(|d_{k-1}|, |d_k|) \f$.
/// The bound 35/19 is this basis' monotonicity limit (for 0 <= v/d <= 35/19 at both ends the
/// segment is monotone; the analogue of 3 for cubic Hermite), so monotone data give a monotone
/// trajectory without overshoot.
class ViaPointTrajectory final : public Trajectory {
 public:
  using Params = ViaPointParams;
  /// Throws std::invalid_argument with params.validate()'s message.
  explicit ViaPointTrajectory(const ViaPointParams& params);

  Eigen::Index dof() const noexcept override { return dof_; }
  double duration() const noexcept override { return times_.back(); }
  void evaluate(double t, Reference& ref) const noexcept override;

  const std::vector<double>& times() const noexcept { return times_; }
  const Matrix& points() const noexcept { return points_; }
  /// The knot velocities in use (given or automatic), dof × K [rad/s].
  const Matrix& knot_velocities() const noexcept { return velocities_; }

  /// The automatic knot velocities for given knots (the rule above). Parameters must be valid.
  static Matrix automatic_velocities(const std::vector<double>& times, const Matrix& points);

 private:
  Eigen::Index dof_ = 0;
  std::vector<double> times_;
  Matrix points_, velocities_;
  std::vector<double> coeffs_;  // per segment, per joint: 8 coefficients in s
};

// ---- checks ------------------------------------------------------------------------------------

/// Samples the trajectory at t = 0, dt, 2dt, ... and at t_end and returns an error at the first
/// sample where some q_i leaves [q_min_i, q_max_i] (or is not finite), naming the joint index, the
/// time, the value and the limit, e.g. `"q[1] = 1.6 > q_max[1] = 1.5 at t = 0.35 s"`, or where a
/// derivative is not finite (`"qddot[0] = inf is not finite at t = 0.5 s"`). Also an error
/// for bad arguments (sizes, q_min > q_max, dt <= 0, t_end < 0). Not real-time safe.
MaybeError check_within_limits(const Trajectory& trajectory, const Vector& q_min,
                               const Vector& q_max, double t_end, double dt);

}  // namespace robosmc
