#pragma once
/// \file
/// The one interface every controller in robosmc implements. It carries only what a real robot
/// can give; simulation-only signals from the true state are control/truth_signals.hpp.
///
/// Lifecycle (the real-time contract of DESIGN.md):
///  - `configure(params, ...)` is specific to each controller (it takes that controller's plain
///    parameter struct), validates, may allocate, and sizes every buffer. It calls `set_dof()`.
///  - `reset(x0, t0)` prepares a run. Real-time safe: no allocation.
///  - `update(input, tau)` computes one command. Real-time safe: noexcept, no allocation, no
///    logging, bounded time. It never writes a non-finite command: on a non-finite input or output
///    it holds the last finite command and says so in the returned Status (core/status.hpp). It
///    checks every size first: q, q̇, q_d and its three derivatives and tau must have dof()
///    entries, otherwise it returns Status::size_mismatch without reading the inputs (a tau of
///    size dof() then holds the last finite command; a tau of another size is not written).
///
/// Usage:
/// \code
///   robosmc::PdController pd;
///   if (auto err = pd.configure(params)) { /* report err->message */ }
///   pd.reset(x0, 0.0);
///   robosmc::Status st = pd.update({t, measured, reference}, tau);  // every sample
/// \endcode

#include <string>
#include <string_view>
#include <vector>

#include "robosmc/core/status.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

/// What a controller sees at one sample instant.
struct ControlInput {
  double t;                    ///< sample instant [s]
  const JointState& measured;  ///< q, q̇ as the sensors report them
  const Reference& reference;  ///< q_d and its derivatives at t
};

class Controller {
 public:
  virtual ~Controller() = default;

  /// Short type name as used in scenario files, e.g. "pd", "computed_torque".
  virtual std::string_view type() const noexcept = 0;

  /// Degrees of freedom set by configure(); 0 before.
  Eigen::Index dof() const noexcept { return dof_; }
  bool configured() const noexcept { return dof_ > 0; }

  /// Starts a run at t0 from state x0. Real-time safe.
  void reset(const JointState& x0, double t0) noexcept {
    last_tau_.setZero();
    if (configured()) do_reset(x0, t0);
  }

  /// One control sample: writes the joint torque command into `tau` (size dof()).
  /// Real-time safe. Wrong sizes return size_mismatch (see the file comment); non-finite inputs
  /// or outputs hold the last finite command.
  [[nodiscard]] Status update(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
    if (!configured()) {
      tau.setZero();
      return Status::not_configured;
    }
    const Eigen::Index n = dof();
    if (tau.size() != n) return Status::size_mismatch;
    if (in.measured.q.size() != n || in.measured.qdot.size() != n || in.reference.q.size() != n ||
        in.reference.qdot.size() != n || in.reference.qddot.size() != n ||
        in.reference.qdddot.size() != n) {
      tau = last_tau_;
      return Status::size_mismatch;
    }
    if (!in.measured.q.allFinite() || !in.measured.qdot.allFinite() ||
        !in.reference.q.allFinite() || !in.reference.qdot.allFinite() ||
        !in.reference.qddot.allFinite() || !in.reference.qdddot.allFinite()) {
      tau = last_tau_;
      return Status::input_not_finite;
    }
    const Status status = compute(in, tau);
    if (!tau.allFinite()) {
      tau = last_tau_;
      return Status::output_not_finite;
    }
    last_tau_ = tau;
    return status;
  }

  /// Names of the internal signals worth logging (e.g. "s_1", "psi_hat_1"); fixed at configure.
  const std::vector<std::string>& signal_names() const noexcept { return signal_names_; }

  /// Writes the current values of signal_names() into `out` (same order). Real-time safe.
  virtual void signals(Eigen::Ref<Vector> out) const noexcept { out.setZero(); }

 protected:
  /// Called by the derived configure(): sizes the held command. May allocate.
  void set_dof(Eigen::Index n, std::vector<std::string> signal_names = {}) {
    dof_ = n;
    last_tau_ = Vector::Zero(n);
    signal_names_ = std::move(signal_names);
  }

  /// Derived reset; called only when configured. Must not allocate.
  virtual void do_reset(const JointState& x0, double t0) noexcept = 0;

  /// Derived control law with finite inputs of size dof(). Must not allocate. May leave `tau`
  /// non-finite only if the law itself broke down (the base class then holds the last command).
  virtual Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept = 0;

 private:
  Eigen::Index dof_ = 0;
  Vector last_tau_;
  std::vector<std::string> signal_names_;
};

}  // namespace robosmc
