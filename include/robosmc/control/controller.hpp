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
/// The guards of update(), in the order they are checked, each with its Status (the worst one
/// is returned; StatusCounts counts every one, see below):
///  1. sizes (above): size_mismatch;
///  2. the sample time t: NaN/inf is sample_time_not_finite; t equal to the previous sample's
///     is sample_time_repeated, before it sample_time_backwards. Each holds the last command
///     and leaves the law untouched (a fractional memory or an observer would otherwise take a
///     step of dt <= 0); the previous sample time stays the last valid one, so after a clock
///     jump backwards every sample holds until t passes it again (reset() starts over);
///  3. the inputs: NaN/inf is input_not_finite; a measured q_i outside [q_min_i, q_max_i] or
///     |q̇_i| > qdot_max_i (InputGuards, optional plausibility bounds such as the joint range
///     plus a margin) is input_out_of_range. Both hold the last command: a reading that cannot
///     be true is a sensor fault, and a law fed with it (a 1e30 encoder glitch through a
///     sliding-mode gain) would command a torque spike or wind up its integrators;
///  4. lateness: with an expected sample period h (set_guards()), a sample with
///     t − t_prev > late_factor · h (default 1.5 h: one missed sample) is late_sample. The
///     command is computed as usual (the law's own step stays h: what a real loop does when it
///     missed a deadline), and late_sample is returned unless the law reports worse;
///  5. the law's output: a non-finite tau is output_not_finite, the last command held.
/// The first sample after reset() has no previous sample time: only its finiteness is checked.
///
/// Counts: status_counts() holds, per Status value, how many samples since reset() saw it and
/// the sample time of the first one (MuJoCo's warning counters: mjData.warning[i].number and
/// lastinfo). A fixed array: no allocation, reset by reset().
///
/// Bumpless changes: blend_from_last_command() after a change of gains (LiveGains,
/// control/live_gains.hpp, hands them over from another thread) and take_over() when this
/// controller replaces a running one: the command continues from the last one, and the
/// difference to the law's own fades out linearly (docs/deployment.md, "Bumpless changes").
///
/// Usage:
/// \code
///   robosmc::PdController pd;
///   if (auto err = pd.configure(params)) { /* report err->message */ }
///   pd.reset(x0, 0.0);
///   robosmc::Status st = pd.update({t, measured, reference}, tau);  // every sample
/// \endcode

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/status.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

/// What a controller sees at one sample instant.
struct ControlInput {
  double t;                    ///< sample instant [s]
  const JointState& measured;  ///< q, q̇ as the sensors report them
  const Reference& reference;  ///< q_d and its derivatives at t
};

/// How often one Status came out of update() since reset(), and when first.
struct StatusCount {
  long count = 0;                                           ///< samples
  double first_t = std::numeric_limits<double>::quiet_NaN();  ///< [s] the first one's t
};
/// One StatusCount per Status value, indexed by the value.
using StatusCounts = std::array<StatusCount, kStatusCount>;

/// The optional guards a user sets (see the file comment): lateness and plausibility bounds.
struct InputGuards {
  double late_factor = 1.5;  ///< a sample is late when dt > late_factor · h; > 1
  Vector q_min;     ///< lowest plausible measured q, per joint [rad]; empty = no bound
  Vector q_max;     ///< highest plausible measured q, per joint [rad]; empty = no bound
  Vector qdot_max;  ///< highest plausible |q̇|, per joint [rad/s], > 0; empty = no bound

  /// Names the field, the index and the rule, e.g. "q_max[2] = -1 must be >= q_min[2] = 0".
  MaybeError validate(Eigen::Index dof) const;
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
    counts_ = {};
    has_last_t_ = false;
    blend_ = BlendState::off;
    if (configured()) do_reset(x0, t0);
  }

  /// Bumpless transfer: the next update()'s command is the last one, and the difference
  /// between the law's own command and it fades out linearly over `blend_time` [s] (<= 0 or
  /// NaN: no blend, the law's command at once). Call between two updates, after a change of
  /// gains (control/live_gains.hpp) or by take_over(). The blended command is not clipped
  /// again: a law's torque limit holds for its own command. Real-time safe.
  void blend_from_last_command(double blend_time) noexcept {
    if (!(blend_time > 0.0) || !std::isfinite(blend_time)) return;
    blend_time_ = blend_time;
    blend_ = BlendState::pending;
  }

  /// Takes over from a running controller (a PD used for homing, say): starts this one at the
  /// measured state x and time t (reset()), seeds the law's own command integrator so that its
  /// first command is `tau_running` where the law has one (seed_command()), and blends from
  /// `tau_running` over `blend_time` [s] (blend_from_last_command()). Returns whether the law
  /// was seeded: its own command then continues `tau_running`, and the blend has only one
  /// sample's change left to fade. A `tau_running` of another size than dof() is ignored
  /// (false, no blend). Real-time safe.
  bool take_over(const JointState& x, double t, Eigen::Ref<const Vector> tau_running,
                 double blend_time) noexcept {
    reset(x, t);
    if (!configured() || tau_running.size() != dof() || !tau_running.allFinite()) return false;
    last_tau_ = tau_running;
    blend_from_last_command(blend_time);
    return seed_command(x, t, last_tau_);
  }

  /// Sets the guards' expected sample period `h` [s] (0 = unknown: no lateness check) and the
  /// user's InputGuards (validated against dof()). After configure(); a later configure()
  /// clears them. Not real-time (it may size the bounds), but it allocates nothing when called
  /// again with bounds of the same sizes (the simulator calls it at the start of every run).
  MaybeError set_guards(double h, const InputGuards& guards);
  double expected_sample_period() const noexcept { return period_; }

  /// The last valid sample time update() took since reset() [s]; NaN before the first.
  double last_sample_time() const noexcept {
    return has_last_t_ ? last_t_ : std::numeric_limits<double>::quiet_NaN();
  }

  /// The counts per Status since reset() (see the file comment). Real-time safe.
  const StatusCounts& status_counts() const noexcept { return counts_; }

  /// One control sample: writes the joint torque command into `tau` (size dof()).
  /// Real-time safe. Wrong sizes return size_mismatch (see the file comment); non-finite inputs
  /// or outputs hold the last finite command.
  [[nodiscard]] Status update(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
    if (!configured()) {
      tau.setZero();
      return counted(Status::not_configured, in.t);
    }
    const Eigen::Index n = dof();
    if (tau.size() != n) return counted(Status::size_mismatch, in.t);
    if (in.measured.q.size() != n || in.measured.qdot.size() != n || in.reference.q.size() != n ||
        in.reference.qdot.size() != n || in.reference.qddot.size() != n ||
        in.reference.qdddot.size() != n)
      return held(Status::size_mismatch, in.t, tau);
    // the sample time: finite and after the previous one
    if (!std::isfinite(in.t)) return held(Status::sample_time_not_finite, in.t, tau);
    bool late = false;
    if (has_last_t_) {
      const double dt = in.t - last_t_;
      if (dt == 0.0) return held(Status::sample_time_repeated, in.t, tau);
      if (dt < 0.0) return held(Status::sample_time_backwards, in.t, tau);
      late = period_ > 0.0 && dt > late_factor_ * period_;
    }
    last_t_ = in.t;
    has_last_t_ = true;
    if (late) counted(Status::late_sample, in.t);
    // the inputs: finite and plausible
    if (!in.measured.q.allFinite() || !in.measured.qdot.allFinite() ||
        !in.reference.q.allFinite() || !in.reference.qdot.allFinite() ||
        !in.reference.qddot.allFinite() || !in.reference.qdddot.allFinite())
      return held(Status::input_not_finite, in.t, tau);
    if (!plausible(in.measured)) return held(Status::input_out_of_range, in.t, tau);
    const Status status = compute(in, tau);
    if (!tau.allFinite()) return held(Status::output_not_finite, in.t, tau);
    if (blend_ != BlendState::off) blend(in, tau);
    last_tau_ = tau;
    const Status reported = late ? worst(status, Status::late_sample) : status;
    if (status != Status::ok || !late) counted(status, in.t);
    return reported;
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
    blend_offset_ = Vector::Zero(n);
    signal_names_ = std::move(signal_names);
    (void)set_guards(0.0, InputGuards{});  // no guards beyond the always-on ones
  }

  /// Derived reset; called only when configured. Must not allocate.
  virtual void do_reset(const JointState& x0, double t0) noexcept = 0;

  /// Derived control law with finite inputs of size dof(). Must not allocate. May leave `tau`
  /// non-finite only if the law itself broke down (the base class then holds the last command).
  virtual Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept = 0;

  /// Called by take_over() right after reset(x, t): a law that integrates its command (Galicki's
  /// v = ∫v̇, Ferrara's u = ∫w) sets that integrator so that its next command is `tau` and
  /// returns true. The default (a law whose command is a function of the current sample, PD,
  /// or whose state cannot be solved for it) does nothing and returns false. Must not allocate.
  virtual bool seed_command(const JointState& x, double t, const Vector& tau) noexcept {
    (void)x, (void)t, (void)tau;
    return false;
  }

  /// Called when the base class changed this sample's command (a blend): a law whose observer
  /// takes its own command as the plant's input (Wang's SPO) is told what was applied instead,
  /// as after a clip. The default does nothing. Must not allocate.
  virtual void command_applied(const ControlInput& in, Eigen::Ref<const Vector> tau) noexcept {
    (void)in, (void)tau;
  }

 private:
  // counts `s` at sample time t and returns it
  Status counted(Status s, double t) noexcept {
    StatusCount& c = counts_[static_cast<std::size_t>(s)];
    if (c.count++ == 0) c.first_t = t;
    return s;
  }
  // holds the last finite command in `tau` and counts `s`
  Status held(Status s, double t, Eigen::Ref<Vector> tau) noexcept {
    tau = last_tau_;
    return counted(s, t);
  }
  // the bumpless blend: the first sample after blend_from_last_command() keeps the last
  // command; the offset to the law's own command then fades linearly
  void blend(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
    if (blend_ == BlendState::pending) {
      blend_offset_ = last_tau_ - tau;
      blend_t0_ = in.t;
      blend_ = BlendState::fading;
    }
    const double w = 1.0 - (in.t - blend_t0_) / blend_time_;
    if (w <= 0.0) {
      blend_ = BlendState::off;
      return;
    }
    tau += w * blend_offset_;
    command_applied(in, tau);
  }
  bool plausible(const JointState& y) const noexcept {
    return (y.q.array() >= q_min_.array()).all() && (y.q.array() <= q_max_.array()).all() &&
           (y.qdot.array().abs() <= qdot_max_.array()).all();
  }

  Eigen::Index dof_ = 0;
  Vector last_tau_;
  std::vector<std::string> signal_names_;
  // guards (set_guards) and their counts
  double period_ = 0.0;
  double late_factor_ = 1.5;
  Vector q_min_, q_max_, qdot_max_;  // ±inf where the user gave no bound
  double last_t_ = 0.0;
  bool has_last_t_ = false;
  StatusCounts counts_{};
  // the bumpless blend (blend_from_last_command())
  enum class BlendState { off, pending, fading };
  BlendState blend_ = BlendState::off;
  double blend_time_ = 0.0, blend_t0_ = 0.0;
  Vector blend_offset_;
};

}  // namespace robosmc
