#include "robosmc/sim/faults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace robosmc {
namespace {

constexpr double kGridTolerance = 1e-9;  // [samples] a time this close to t_k is t_k

bool acts_on_every_joint(FaultKind kind) noexcept {
  return kind == FaultKind::sensor_missing || kind == FaultKind::late_sample;
}

}  // namespace

std::string_view to_string(FaultKind kind) noexcept {
  switch (kind) {
    case FaultKind::sensor_value:
      return "sensor_value";
    case FaultKind::sensor_hold:
      return "sensor_hold";
    case FaultKind::sensor_missing:
      return "sensor_missing";
    case FaultKind::sensor_stuck:
      return "sensor_stuck";
    case FaultKind::actuator_loss:
      return "actuator_loss";
    case FaultKind::late_sample:
      return "late_sample";
  }
  return "unknown";
}

std::optional<FaultKind> fault_kind(std::string_view name) noexcept {
  for (FaultKind k : kFaultKinds)
    if (to_string(k) == name) return k;
  return std::nullopt;
}

MaybeError FaultParams::validate(Eigen::Index dof) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string name = "joints[" + std::to_string(i) + "]";
    if (joints[i] < 1 || joints[i] > dof)
      return Error{name + " = " + std::to_string(joints[i]) + " must be in [1, " +
                   std::to_string(dof) + "] (joint numbers are 1-based)"};
    for (std::size_t j = 0; j < i; ++j)
      if (joints[j] == joints[i])
        return Error{name + " = " + std::to_string(joints[i]) + " repeats joints[" +
                     std::to_string(j) + "]"};
  }
  if (!joints.empty() && acts_on_every_joint(kind))
    return Error{"joints must be empty for " + std::string(to_string(kind)) +
                 " (it acts on every joint)"};
  if (!(start >= 0.0) || !std::isfinite(start))
    return Error{"start = " + format_number(start) + " must be >= 0 and finite"};
  if (!(duration >= 0.0))
    return Error{"duration = " + format_number(duration) + " must be >= 0 (inf = to the end)"};
  if (auto err = first_error(require_in("probability", probability, 0.0, 1.0, true, false),
                             require_in("fraction", fraction, 0.0, 1.0, false, false)))
    return err;
  if (kind == FaultKind::sensor_stuck && probability != 1.0)
    return Error{"probability = " + format_number(probability) +
                 " must be 1 for sensor_stuck (the reading freezes over the whole window)"};
  return std::nullopt;
}

MaybeError Fault::configure(const FaultParams& params, Eigen::Index dof, double h) {
  if (auto err = params.validate(dof)) return err;
  if (auto err = require_positive("sample_time", h)) return err;
  p_ = params;
  joints_.clear();
  if (p_.joints.empty())
    for (Eigen::Index i = 0; i < dof; ++i) joints_.push_back(i);
  else
    for (int j : p_.joints) joints_.push_back(j - 1);
  // the window in samples: start <= t_k < start + duration, or the one sample at start
  constexpr double kNever = static_cast<double>(1LL << 53);  // samples beyond any run
  constexpr Eigen::Index kEnd = std::numeric_limits<Eigen::Index>::max();
  const double first = std::ceil(p_.start / h - kGridTolerance);
  first_ = first >= kNever ? kEnd : static_cast<Eigen::Index>(first);
  if (first_ == kEnd) {
    end_ = kEnd;
  } else if (p_.duration == 0.0) {
    end_ = first_ + 1;
  } else if ((p_.start + p_.duration) / h >= kNever) {  // inf: to the end
    end_ = kEnd;
  } else {
    end_ = std::max(first_, static_cast<Eigen::Index>(
                                std::ceil((p_.start + p_.duration) / h - kGridTolerance)));
  }
  stuck_ = JointState(dof);
  reset();
  return std::nullopt;
}

void Fault::reset() noexcept {
  active_ = false;
  frozen_ = false;
}

void Fault::on_sample(Eigen::Index k, std::mt19937_64& rng) noexcept {
  if (k < first_ || k >= end_)
    active_ = false;
  else if (p_.probability >= 1.0)
    active_ = true;
  else
    active_ = std::generate_canonical<double, 53>(rng) < p_.probability;
}

long Fault::corrupt(JointState& y, const JointState& previous) noexcept {
  switch (p_.kind) {
    case FaultKind::sensor_value:
      for (Eigen::Index i : joints_) y.q[i] = y.qdot[i] = p_.value;
      break;
    case FaultKind::sensor_hold:
      for (Eigen::Index i : joints_) {
        y.q[i] = previous.q[i];
        y.qdot[i] = previous.qdot[i];
      }
      break;
    case FaultKind::sensor_stuck:
      if (!frozen_) {  // the window's first sample: capture the reading as it is
        for (Eigen::Index i : joints_) {
          stuck_.q[i] = y.q[i];
          stuck_.qdot[i] = y.qdot[i];
        }
        frozen_ = true;
      }
      for (Eigen::Index i : joints_) {
        y.q[i] = stuck_.q[i];
        y.qdot[i] = stuck_.qdot[i];
      }
      break;
    case FaultKind::sensor_missing:
    case FaultKind::actuator_loss:
    case FaultKind::late_sample:
      return 0;  // not a corruption of the reading
  }
  return static_cast<long>(joints_.size());
}

long Fault::reduce(Eigen::Ref<Vector> tau) const noexcept {
  if (p_.kind != FaultKind::actuator_loss) return 0;
  for (Eigen::Index i : joints_) tau[i] *= 1.0 - p_.fraction;
  return static_cast<long>(joints_.size());
}

}  // namespace robosmc
