#include "robosmc/control/switching.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace robosmc {

MaybeError SwitchingParams::validate() const {
  if (std::isnan(at)) return Error{"at must not be NaN (+inf: only on request)"};
  if (!(blend_time >= 0.0) || !std::isfinite(blend_time))
    return Error{"blend_time = " + format_number(blend_time) + " must be >= 0 and finite"};
  if (!(sample_time > 0.0) || !std::isfinite(sample_time))
    return Error{"sample_time = " + format_number(sample_time) + " must be > 0 and finite"};
  return std::nullopt;
}

MaybeError SwitchingController::configure(std::unique_ptr<Controller> first,
                                          std::unique_ptr<Controller> then,
                                          const SwitchingParams& params) {
  if (!first || !first->configured()) return Error{"first: a configured controller is needed"};
  if (!then || !then->configured()) return Error{"then: a configured controller is needed"};
  if (first->dof() != then->dof())
    return Error{"first has " + std::to_string(first->dof()) + " joints, then has " +
                 std::to_string(then->dof())};
  if (auto err = params.validate()) return err;
  std::vector<std::string> names{"switched"};
  for (const auto& s : first->signal_names()) names.push_back("first." + s);
  for (const auto& s : then->signal_names()) names.push_back("then." + s);
  first_signals_ = Vector::Zero(static_cast<Eigen::Index>(first->signal_names().size()));
  then_signals_ = Vector::Zero(static_cast<Eigen::Index>(then->signal_names().size()));
  last_tau_ = Vector::Zero(first->dof());
  first_ = std::move(first);
  then_ = std::move(then);
  params_ = params;
  set_dof(first_->dof(), std::move(names));
  return std::nullopt;
}

void SwitchingController::do_reset(const JointState& x0, double t0) noexcept {
  first_->reset(x0, t0);
  requested_.store(false, std::memory_order_relaxed);
  switched_ = seeded_ = false;
  switch_t_ = std::numeric_limits<double>::quiet_NaN();
  last_tau_.setZero();
}

Status SwitchingController::compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept {
  if (!switched_ && (in.t >= params_.at - 0.5 * params_.sample_time ||
                     requested_.exchange(false, std::memory_order_relaxed))) {
    seeded_ = then_->take_over(in.measured, in.t, last_tau_, params_.blend_time);
    switched_ = true;
    switch_t_ = in.t;
  }
  const Status status = (switched_ ? *then_ : *first_).update(in, tau);
  last_tau_ = tau;
  return status;
}

void SwitchingController::signals(Eigen::Ref<Vector> out) const noexcept {
  const Eigen::Index a = first_signals_.size(), b = then_signals_.size();
  out[0] = switched_ ? 1.0 : 0.0;
  first_->signals(first_signals_);
  then_->signals(then_signals_);
  out.segment(1, a) = first_signals_;
  out.segment(1 + a, b) = then_signals_;
}

}  // namespace robosmc
