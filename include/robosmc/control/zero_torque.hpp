#pragma once
/// \file
/// The zero-torque controller τ = 0, for validating a plant model (free fall, energy, friction).

#include "robosmc/control/controller.hpp"
#include "robosmc/core/error.hpp"

namespace robosmc {

class ZeroTorqueController final : public Controller {
 public:
  /// Not real-time safe (allocates).
  MaybeError configure(Eigen::Index dof);
  std::string_view type() const noexcept override { return "zero_torque"; }

 protected:
  void do_reset(const JointState&, double) noexcept override {}
  Status compute(const ControlInput&, Eigen::Ref<Vector> tau) noexcept override {
    tau.setZero();
    return Status::ok;
  }
};

}  // namespace robosmc
