#pragma once
/// \file
/// The textbook discontinuous first-order sliding-mode controller (Slotine & Li 1991, §7.1;
/// Utkin 1992), the baseline against which Galicki 2015 argues for continuous torques.
///
/// With e = q − q_d:
/// \f[ s = \dot e + \Lambda e,\qquad
///     \tau = \hat M(q)(\ddot q_d - \Lambda\dot e) + \hat C(q,\dot q)\dot q + \hat g(q)
///            - K\,\mathrm{sign}(s) \f]
/// (per-joint sign, sign(0) = 0; M̂, Ĉ, ĝ the nominal model, its friction left out). With an exact
/// model the closed loop is M ṡ = −K sign(s) − d for a torque perturbation d, so each s_i reaches
/// 0 in finite time whenever K exceeds the perturbation's effect, and e then decays as e^{−Λt}.
/// Sampled at h the sign switches every sample once s is near 0: the torque chatters with
/// amplitude 2K — the effect Galicki 2015's continuous law is designed to remove.
///
/// Real-time contract: configure() validates and sizes; reset() and update() never allocate.

#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct FirstOrderSmcParams {
  double Lambda = 10.0;  ///< Λ > 0: slope of the sliding surface [1/s]
  double K = 20.0;       ///< K > 0: switching gain on every joint [N·m]

  MaybeError validate() const;
};

class FirstOrderSmcController final : public Controller {
 public:
  /// `model` (required): the nominal model. Not real-time safe.
  MaybeError configure(const FirstOrderSmcParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "first_order_smc"; }
  const RealVector& s() const noexcept { return s_; }
  /// s_i.
  void signals(Eigen::Ref<Vector> out) const noexcept override { out = s_.cast<double>(); }

 protected:
  void do_reset(const JointState&, double) noexcept override { s_.setZero(); }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  FirstOrderSmcParams params_;
  std::unique_ptr<RobotModel> model_;
  RealVector s_, a_real_;  // s and the equivalent control's acceleration in Real
  RealInput in_;
  Real lambda_ = 0, k_ = 0;  // Λ, K
  Vector a_, h_;  // the model's interface (double)
  Matrix M_;
};

}  // namespace robosmc
