#pragma once
/// \file
/// First-order sliding-mode control with a boundary layer (Slotine & Li 1991, §7.2): today's
/// first_order_smc (control/first_order_smc.hpp) with the relay sign(s) replaced by its
/// saturation sat(s/φ), so the torque is continuous:
/// \f[ s = \dot e + \Lambda e,\qquad
///     \tau = \hat M(q)(\ddot q_d - \Lambda\dot e) + \hat C(q,\dot q)\dot q + \hat g(q)
///            - K\,\mathrm{sat}(s/\varphi),\qquad \mathrm{sat}(x) = \max(-1, \min(1, x)) \f]
/// per joint, M̂, Ĉ, ĝ the nominal model, friction left out (as first_order_smc). Outside the
/// layer |s_i| > φ it is first_order_smc's law, so s reaches the layer in finite time whenever K
/// exceeds the perturbation's effect; inside it is the linear feedback −(K/φ) s: s stays within
/// the layer, with |s| ~ φ |d|/K for a torque perturbation d, and e ends at O(φ/Λ) instead of 0.
/// The trade: no switching (no chattering from the law itself) for an accuracy set by φ.
///
/// Discretizations at the controller period h:
///  - explicit (literal): the law sampled as written (it is continuous). Inside the layer the
///    sampled loop is s_{k+1} ≈ (I − h K M⁻¹/φ) s_k, stable only while h K λmax(M⁻¹)/φ < 2: a
///    φ below that oscillates inside the layer (not checked: it depends on M(q)).
///  - implicit: sat evaluated at the predicted s_{k+1}, coupled through M̂⁻¹ and solved exactly
///    (control/implicit_switching.hpp), stable for every φ > 0; with φ → 0 it becomes the
///    implicit relay.
///
/// Real-time contract: configure() validates and sizes; reset() and update() never allocate.

#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/control/implicit_switching.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct BoundaryLayerSmcParams {
  double Lambda = 10.0;  ///< Λ > 0: slope of the sliding surface [1/s]
  double K = 20.0;       ///< K > 0: switching gain on every joint [N·m]
  double phi = 0.05;     ///< φ > 0: boundary-layer half width on s [rad/s]
  SwitchingDiscretization discretization = SwitchingDiscretization::explicit_euler;
  double sample_time = 1e-3;  ///< h [s], the controller period (implicit step), > 0

  MaybeError validate() const;
};

class BoundaryLayerSmcController final : public Controller {
 public:
  /// `model` (required): the nominal model. Not real-time safe.
  MaybeError configure(const BoundaryLayerSmcParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "boundary_layer_smc"; }
  const Vector& s() const noexcept { return s_; }
  /// s_i.
  void signals(Eigen::Ref<Vector> out) const noexcept override { out = s_; }

 protected:
  void do_reset(const JointState&, double) noexcept override {
    s_.setZero();
    implicit_.reset();
  }
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  BoundaryLayerSmcParams params_;
  std::unique_ptr<RobotModel> model_;
  ImplicitSwitching implicit_;
  Vector s_, a_, h_, bound_;
  Matrix M_;
};

}  // namespace robosmc
