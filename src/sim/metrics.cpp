#include "robosmc/sim/metrics.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace robosmc {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

MaybeError MetricsOptions::validate() const {
  return require_positive("settling_band", settling_band);
}

MaybeError MetricsAccumulator::configure(Eigen::Index dof, double sample_time, bool has_task,
                                         const MetricsOptions& options) {
  if (dof < 1) return Error{"dof = " + std::to_string(dof) + " must be >= 1"};
  if (auto err = first_error(require_positive("sample_time", sample_time), options.validate()))
    return err;
  dof_ = dof;
  h_ = sample_time;
  has_task_ = has_task;
  options_ = options;
  sum_abs_.resize(dof);
  max_abs_.resize(dof);
  last_abs_.resize(dof);
  settled_since_.resize(dof);
  variation_.resize(dof);
  last_tau_.resize(dof);
  reset();
  return std::nullopt;
}

void MetricsAccumulator::reset() noexcept {
  samples_ = invalid_ = valid_ = 0;
  sum_abs_.setZero();
  max_abs_.setZero();
  last_abs_.setZero();
  settled_since_.setConstant(kNan);
  variation_.setZero();
  last_tau_.setZero();
  sum_sq_norm_ = 0.0;
  sum_sq_tau_ = 0.0;
  sum_abs_task_.setZero();
}

void MetricsAccumulator::add(double t, const Vector& e, const Vector& tau,
                             const Eigen::Vector3d* task_error) noexcept {
  ++samples_;
  // gate: a sample with a wrong size, a missing task error or a non-finite value poisons the run
  const bool task_ok = !has_task_ || (task_error != nullptr && task_error->allFinite());
  if (dof_ == 0 || e.size() != dof_ || tau.size() != dof_ || !task_ok || !e.allFinite() ||
      !tau.allFinite() || !std::isfinite(t)) {
    ++invalid_;
    return;
  }

  // error: sums, maxima, last value, settling
  sum_abs_ += e.cwiseAbs();
  max_abs_ = max_abs_.cwiseMax(e.cwiseAbs());
  last_abs_ = e.cwiseAbs();
  sum_sq_norm_ += e.squaredNorm();
  for (Eigen::Index i = 0; i < dof_; ++i) {
    if (std::abs(e[i]) > options_.settling_band)
      settled_since_[i] = kNan;
    else if (std::isnan(settled_since_[i]))
      settled_since_[i] = t;
  }

  // command: total variation from the previous sample, energy of the held value
  if (valid_ > 0) variation_ += (tau - last_tau_).cwiseAbs();
  last_tau_ = tau;
  sum_sq_tau_ += tau.squaredNorm();

  if (has_task_) sum_abs_task_ += task_error->cwiseAbs();
  ++valid_;
}

Metrics MetricsAccumulator::result() const {
  Metrics m;
  m.samples = samples_;
  m.invalid_samples = invalid_;
  const bool usable = samples_ > 0 && invalid_ == 0;
  const double n = static_cast<double>(samples_);
  const double duration = n * h_;
  if (!usable) {
    const Vector nan = Vector::Constant(dof_, kNan);
    m.mae = m.max_abs = m.final_abs = m.settling_time = m.chattering = nan;
    m.rms_norm = m.control_energy = kNan;
    if (has_task_) m.mae_task = Eigen::Vector3d::Constant(kNan);
    return m;
  }
  m.mae = sum_abs_ / n;
  m.rms_norm = std::sqrt(sum_sq_norm_ / n);
  m.max_abs = max_abs_;
  m.final_abs = last_abs_;
  m.settling_time = settled_since_;
  m.chattering = variation_ / duration;
  m.control_energy = sum_sq_tau_ * h_;
  if (has_task_) m.mae_task = Eigen::Vector3d(sum_abs_task_ / n);
  return m;
}

MaybeError compute_metrics(const Vector& t, const Matrix& e, const Matrix& tau, double sample_time,
                           Metrics& out, const Matrix* task_error, const MetricsOptions& options) {
  const Eigen::Index n = t.size();
  auto shape = [](const Matrix& a) {
    return std::to_string(a.rows()) + "x" + std::to_string(a.cols());
  };
  if (e.rows() != n)
    return Error{"e has " + std::to_string(e.rows()) + " rows, expected " + std::to_string(n) +
                 " (one per sample time)"};
  if (tau.rows() != e.rows() || tau.cols() != e.cols())
    return Error{"tau is " + shape(tau) + ", expected " + shape(e) + " (like e)"};
  if (task_error && (task_error->rows() != n || task_error->cols() != 3))
    return Error{"task_error is " + shape(*task_error) + ", expected " + std::to_string(n) + "x3"};

  MetricsAccumulator acc;
  if (auto err = acc.configure(e.cols(), sample_time, task_error != nullptr, options)) return err;
  Vector ek(e.cols()), tauk(e.cols());
  Eigen::Vector3d task;
  for (Eigen::Index k = 0; k < n; ++k) {
    ek = e.row(k).transpose();
    tauk = tau.row(k).transpose();
    if (task_error) task = task_error->row(k).transpose();
    acc.add(t[k], ek, tauk, task_error ? &task : nullptr);
  }
  out = acc.result();
  return std::nullopt;
}

}  // namespace robosmc
