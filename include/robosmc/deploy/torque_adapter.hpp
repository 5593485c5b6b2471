#pragma once
/// \file
/// The core of a robosmc controller inside a robot framework's torque loop (ros2_control's
/// update, libfranka's torque callback, a fieldbus cycle): plain C++, no framework header. It owns
/// a configured Controller, maps the framework's arrays (std::array, std::vector, raw pointers)
/// onto ControlInput, takes the reference from a Trajectory or from arrays the caller gives,
/// clamps the command to the torque limits and never writes a non-finite torque.
/// docs/deployment.md shows the thin ros2_control and libfranka wrappers around it.
///
/// Real-time: the constructor and set_trajectory() may allocate; reset() and every update() are
/// noexcept, allocation-free and lock-free.
///
/// With limits that do not bind (the default, +inf) an update() writes exactly the controller's
/// own command: the same bits as calling Controller::update() with the same input.
///
/// Usage:
/// \code
///   robosmc::TorqueAdapter adapter(std::move(controller), torque_limit);
///   adapter.set_trajectory(&trajectory);            // or pass the reference to update()
///   adapter.reset(q0.data(), qdot0.data(), 0.0);
///   robosmc::Status st = adapter.update(t, q, dq, tau);  // every cycle: std::array<double, 7>
/// \endcode

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "robosmc/control/controller.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc {

class TorqueAdapter {
 public:
  /// `controller` must be configured. `torque_limit`: per joint, > 0 [N·m] (+inf: no limit);
  /// empty = no limits. Throws std::invalid_argument naming the rule otherwise. Not real-time.
  explicit TorqueAdapter(std::unique_ptr<Controller> controller, Vector torque_limit = {})
      : controller_(std::move(controller)) {
    if (!controller_ || !controller_->configured())
      throw std::invalid_argument("TorqueAdapter: the controller must be configured");
    const Eigen::Index n = controller_->dof();
    if (torque_limit.size() == 0)
      torque_limit = Vector::Constant(n, std::numeric_limits<double>::infinity());
    if (torque_limit.size() != n)
      throw std::invalid_argument("TorqueAdapter: torque_limit has " +
                                  std::to_string(torque_limit.size()) +
                                  " entries, the controller " + std::to_string(n) + " joints");
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(torque_limit[i] > 0.0))  // also refuses NaN
        throw std::invalid_argument("TorqueAdapter: torque_limit[" + std::to_string(i) +
                                    "] = " + std::to_string(torque_limit[i]) + " must be > 0");
    limit_ = std::move(torque_limit);
    measured_ = JointState(n);
    reference_ = Reference(n);
    tau_ = Vector::Zero(n);
    output_ = Vector::Zero(n);
  }

  Eigen::Index dof() const noexcept { return controller_->dof(); }
  Controller& controller() noexcept { return *controller_; }
  const Vector& torque_limit() const noexcept { return limit_; }

  /// The reference for the updates that take none (not owned; nullptr: none, those updates then
  /// hold the reference last given). Its dof must be dof(). Not real-time.
  void set_trajectory(const Trajectory* trajectory) {
    if (trajectory && trajectory->dof() != dof())
      throw std::invalid_argument("TorqueAdapter: the trajectory has " +
                                  std::to_string(trajectory->dof()) + " joints, the controller " +
                                  std::to_string(dof()));
    trajectory_ = trajectory;
  }

  /// Starts a run at t0 from the state (q, q̇), dof() entries each; a null pointer means zeros.
  /// Real-time safe.
  void reset(const double* q, const double* qdot, double t0) noexcept {
    copy_or_zero(q, measured_.q);
    copy_or_zero(qdot, measured_.qdot);
    output_.setZero();
    controller_->reset(measured_, t0);
  }

  /// One cycle with the reference from the trajectory (or the one last given): reads dof()
  /// entries of q and q̇, writes dof() entries of tau. A null pointer is size_mismatch (tau, when
  /// given, holds the last command). Real-time safe.
  Status update(double t, const double* q, const double* qdot, double* tau) noexcept {
    if (!q || !qdot) return hold(tau);
    if (trajectory_) trajectory_->evaluate(t, reference_);
    return step(t, q, qdot, tau);
  }

  /// One cycle with the reference given: q_d, q̇_d, q̈_d, d³q_d/dt³ (a null derivative = zeros).
  Status update(double t, const double* q, const double* qdot, const double* q_d,
                const double* qd_dot, const double* qd_ddot, const double* qd_dddot,
                double* tau) noexcept {
    if (!q || !qdot || !q_d) return hold(tau);
    copy_or_zero(q_d, reference_.q);
    copy_or_zero(qd_dot, reference_.qdot);
    copy_or_zero(qd_ddot, reference_.qddot);
    copy_or_zero(qd_dddot, reference_.qdddot);
    return step(t, q, qdot, tau);
  }

  /// Fixed-size arrays (libfranka's std::array<double, 7>): N must be dof(), else size_mismatch
  /// and tau is not written.
  template <std::size_t N>
  Status update(double t, const std::array<double, N>& q, const std::array<double, N>& qdot,
                std::array<double, N>& tau) noexcept {
    if (static_cast<Eigen::Index>(N) != dof()) return Status::size_mismatch;
    return update(t, q.data(), qdot.data(), tau.data());
  }

  /// std::vector (ros2_control's interfaces copied out): every size must be dof(), else
  /// size_mismatch, and tau holds the last command when its size is dof() (it is never resized).
  Status update(double t, const std::vector<double>& q, const std::vector<double>& qdot,
                std::vector<double>& tau) noexcept {
    const auto n = static_cast<std::size_t>(dof());
    if (tau.size() != n) return Status::size_mismatch;
    if (q.size() != n || qdot.size() != n) return hold(tau.data());
    return update(t, q.data(), qdot.data(), tau.data());
  }

  /// The last command written [N·m] (zeros after reset()).
  const Vector& last_command() const noexcept { return output_; }

 private:
  Status step(double t, const double* q, const double* qdot, double* tau) noexcept {
    const Eigen::Index n = dof();
    measured_.q = Eigen::Map<const Vector>(q, n);
    measured_.qdot = Eigen::Map<const Vector>(qdot, n);
    Status status = controller_->update({t, measured_, reference_}, tau_);
    // the controller's command is finite (it holds its last finite one otherwise); a limit that
    // binds clips it
    for (Eigen::Index i = 0; i < n; ++i) {
      const double clipped = std::clamp(tau_[i], -limit_[i], limit_[i]);
      if (clipped != tau_[i]) status = worst(status, Status::saturated);
      output_[i] = clipped;
    }
    if (tau) Eigen::Map<Vector>(tau, n) = output_;
    return status;
  }

  Status hold(double* tau) noexcept {
    if (tau) Eigen::Map<Vector>(tau, dof()) = output_;
    return Status::size_mismatch;
  }

  static void copy_or_zero(const double* values, Vector& into) noexcept {
    if (values)
      into = Eigen::Map<const Vector>(values, into.size());
    else
      into.setZero();
  }

  std::unique_ptr<Controller> controller_;
  const Trajectory* trajectory_ = nullptr;
  Vector limit_;
  JointState measured_;
  Reference reference_;
  Vector tau_, output_;
};

}  // namespace robosmc
