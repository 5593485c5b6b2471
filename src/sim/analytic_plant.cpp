#include "robosmc/sim/plant.hpp"

#include <stdexcept>

namespace robosmc {

AnalyticPlant::AnalyticPlant(std::unique_ptr<RobotModel> model) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("AnalyticPlant needs a model");
  const Eigen::Index n = model_->dof();
  x_ = JointState(n);
  stage_ = JointState(n);
  for (Vector* v : {&k1q_, &k2q_, &k3q_, &k4q_, &k1v_, &k2v_, &k3v_, &k4v_, &torque_, &accel_})
    *v = Vector::Zero(n);
}

MaybeError AnalyticPlant::set_timing(double sample_time, int substeps) {
  if (auto err = require_positive("sample_time", sample_time)) return err;
  if (substeps < 1) return Error{"substeps = " + std::to_string(substeps) + " must be >= 1"};
  substeps_ = substeps;
  dt_ = sample_time / substeps;
  return std::nullopt;
}

void AnalyticPlant::reset(const JointState& x0) { x_ = x0; }

void AnalyticPlant::derivative(double t, const JointState& x, const Vector& tau,
                               const ExternalInput& external, Eigen::Ref<Vector> qddot) noexcept {
  torque_.setZero();
  accel_.setZero();
  external.evaluate(t, x, torque_, accel_);
  torque_ += tau;
  model_->forward_dynamics(x.q, x.qdot, torque_, qddot);
  qddot += accel_;
}

void AnalyticPlant::advance(double t, const Vector& tau, const ExternalInput& external) noexcept {
  const double h = dt_;
  for (int s = 0; s < substeps_; ++s) {
    const double ts = t + s * h;
    // classic RK4 on (q, q̇)
    k1q_ = x_.qdot;
    derivative(ts, x_, tau, external, k1v_);
    stage_.q = x_.q + 0.5 * h * k1q_;
    stage_.qdot = x_.qdot + 0.5 * h * k1v_;
    k2q_ = stage_.qdot;
    derivative(ts + 0.5 * h, stage_, tau, external, k2v_);
    stage_.q = x_.q + 0.5 * h * k2q_;
    stage_.qdot = x_.qdot + 0.5 * h * k2v_;
    k3q_ = stage_.qdot;
    derivative(ts + 0.5 * h, stage_, tau, external, k3v_);
    stage_.q = x_.q + h * k3q_;
    stage_.qdot = x_.qdot + h * k3v_;
    k4q_ = stage_.qdot;
    derivative(ts + h, stage_, tau, external, k4v_);
    x_.q += (h / 6.0) * (k1q_ + 2.0 * k2q_ + 2.0 * k3q_ + k4q_);
    x_.qdot += (h / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
  }
}

}  // namespace robosmc
