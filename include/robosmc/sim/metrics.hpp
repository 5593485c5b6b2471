#pragma once
/// \file
/// The run metrics of the command-line contract (DESIGN.md, `summary.json` → `metrics`),
/// accumulated sample by sample.
///
/// Definitions. A run has N samples at t_k = t0 + k h, k = 0..N−1, with the tracking error
/// e_k = q_d(t_k) − q(t_k) (or the opposite sign: only |e| enters), the command τ_k held over
/// [t_k, t_{k+1}) and, when the plant has an end effector, the task error
/// ε_k = p_ee(t_k) − p_ee,d(t_k). The run lasts D = N h. Per joint i:
/// \f[ \mathrm{mae}_i = \tfrac1N \textstyle\sum_k |e_{k,i}|,\quad
///     \mathrm{max\_abs}_i = \max_k |e_{k,i}|,\quad \mathrm{final\_abs}_i = |e_{N-1,i}|, \f]
/// \f[ \mathrm{chattering}_i = \tfrac1D \textstyle\sum_{k=1}^{N-1} |\tau_{k,i} - \tau_{k-1,i}|
///     \quad \text{(total variation of } \tau_i \text{ per second)}, \f]
/// \f[ \mathrm{settling\_time}_i = t_m,\ m = \min\{ m : |e_{k,i}| \le b \ \forall k \ge m \}, \f]
/// i.e. the first sample time after which |e_i| stays within the band b (t0 if it never leaves;
/// NaN if the final sample is outside the band), and for the whole run
/// \f[ \mathrm{rms\_norm} = \sqrt{\tfrac1N \textstyle\sum_k \|e_k\|^2}
///     \ \text{(Ferrara 2015, eq. (43))}, \f]
/// \f[ \mathrm{control\_energy} = \textstyle\sum_k \|\tau_k\|^2 h
///     = \int_{t_0}^{t_0+D}\|\tau\|^2 dt,\quad
///     \mathrm{mae\_task}_a = \tfrac1N \textstyle\sum_k |\varepsilon_{k,a}|,\ a \in \{x,y,z\}. \f]
///
/// Invalid samples. A sample with a non-finite value in e, τ or ε (or with wrongly sized vectors,
/// or no task error when the accumulator was configured with a task) is counted in `samples` and
/// `invalid_samples` and not accumulated; if a run has any invalid sample, every metric of the
/// result is NaN, so a diverged run can never produce plausible numbers. With no samples at all
/// every metric is NaN too.
///
/// Usage:
/// \code
///   robosmc::MetricsAccumulator acc;
///   if (auto err = acc.configure(dof, h, model.has_end_effector())) { /* report */ }
///   for (k = 0; k < N; ++k) acc.add(t0 + k * h, e, tau, has_task ? &task_err : nullptr);
///   robosmc::Metrics m = acc.result();
/// \endcode

#include <Eigen/Core>
#include <limits>
#include <optional>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

struct MetricsOptions {
  double settling_band = 1e-3;  ///< [rad] band b on |e_i| for the settling time, > 0

  MaybeError validate() const;
};

/// The metrics of one run (definitions in the file comment). Per-joint vectors have dof entries.
struct Metrics {
  Vector mae;  ///< mean |e_i| per joint [rad]
  /// sqrt(mean_k ‖e_k‖²) [rad], Ferrara 2015 eq. (43)
  double rms_norm = std::numeric_limits<double>::quiet_NaN();
  Vector max_abs;        ///< max_k |e_{k,i}| per joint [rad]
  Vector final_abs;      ///< |e_{N−1,i}| per joint [rad]
  Vector settling_time;  ///< [s] first sample time after which |e_i| <= band; NaN if never settled
  Vector chattering;     ///< total variation of τ_i divided by the duration N h [N·m/s]
  /// Σ_k ‖τ_k‖² h [N²·m²·s]
  double control_energy = std::numeric_limits<double>::quiet_NaN();
  std::optional<Eigen::Vector3d> mae_task;  ///< mean |p_ee − p_ee,d| per axis [m] (with a task)
  Eigen::Index samples = 0;                 ///< N, including invalid samples
  Eigen::Index invalid_samples = 0;         ///< samples with a non-finite or missing value
};

/// Streaming accumulation of Metrics. configure() allocates; reset() and add() are real-time safe.
class MetricsAccumulator {
 public:
  /// Sizes the buffers for `dof` joints (>= 1) and sample time h = `sample_time` [s] (> 0);
  /// `has_task` says whether add() receives a task-space error. Ends with reset().
  MaybeError configure(Eigen::Index dof, double sample_time, bool has_task,
                       const MetricsOptions& options = {});
  /// Forgets every sample. Real-time safe.
  void reset() noexcept;
  /// Adds sample k at time t (used only for the settling time): error e [rad], held command
  /// tau [N·m], and the task error [m] when configured with a task (ignored otherwise).
  /// Real-time safe: noexcept, no allocation.
  void add(double t, const Vector& e, const Vector& tau,
           const Eigen::Vector3d* task_error = nullptr) noexcept;
  /// The metrics of the samples so far (allocates the result's vectors).
  Metrics result() const;

  Eigen::Index dof() const noexcept { return dof_; }
  Eigen::Index samples() const noexcept { return samples_; }

 private:
  Eigen::Index dof_ = 0;
  double h_ = 0.0;
  bool has_task_ = false;
  MetricsOptions options_;

  Eigen::Index samples_ = 0, invalid_ = 0, valid_ = 0;
  Vector sum_abs_, max_abs_, last_abs_, settled_since_, variation_, last_tau_;
  double sum_sq_norm_ = 0.0, sum_sq_tau_ = 0.0;
  Eigen::Vector3d sum_abs_task_ = Eigen::Vector3d::Zero();
};

/// The same metrics from whole arrays, one row per sample (N rows): t (N), e and tau (N × dof),
/// task_error (N × 3, or nullptr without an end effector). Writes `out` on success; returns an
/// error for inconsistent shapes or a bad sample time. Not real-time safe.
MaybeError compute_metrics(const Vector& t, const Matrix& e, const Matrix& tau, double sample_time,
                           Metrics& out, const Matrix* task_error = nullptr,
                           const MetricsOptions& options = {});

}  // namespace robosmc
