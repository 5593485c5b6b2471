#pragma once
/// \file
/// Adaptive-gain first-order sliding-mode control (Plestan, Shtessel, Brégeault & Poznyak 2010,
/// *New methodologies for adaptive sliding mode control*, Int. J. Control 83(9); cited without an
/// equation number, the paper's text was not at hand): today's first_order_smc (control/first_order_smc.hpp) with its fixed K replaced
/// by a gain adapted per joint, so no bound on the perturbation is needed:
/// \f[ s = \dot e + \Lambda e,\qquad
///     \tau = \hat M(q)(\ddot q_d - \Lambda\dot e) + \hat C(q,\dot q)\dot q + \hat g(q)
///            - K(t)\,\mathrm{sign}(s), \f]
/// \f[ \dot K_i = \begin{cases} \bar K\,|s_i|\,\mathrm{sign}(|s_i| - \varepsilon) & K_i > \mu
///     \\ \mu & K_i \le \mu \end{cases} \f]
/// (per joint, sign(0) = 0, friction left out as in first_order_smc). K grows while |s_i| > ε and
/// shrinks inside ε, so it settles near the smallest gain that holds |s| <= ε (a real sliding
/// mode in the band ε) instead of the worst-case bound; μ > 0 keeps it positive. As the paper
/// notes, the band must be wider than what sampling (∝ h K ‖M⁻¹‖) and noise put on s, else K
/// keeps growing.
///
/// Discretization: K by explicit Euler, K_{k+1} = max(μ, K_k + h K̇_k), K_k applied at sample k
/// (the floor is where the continuous law slides: K̇ = μ > 0 below it); the relay either
/// explicit (literal: sign(s_k)) or implicit: K_k Sign(s_{k+1}) at the predicted s_{k+1},
/// coupled through M̂⁻¹ and solved exactly (control/implicit_switching.hpp), which holds s at 0
/// without switching while K_k suffices. The adaptation reads the measured |s_k| in both.
///
/// Real-time contract: configure() validates and sizes; reset() and update() never allocate.

#include <memory>

#include "robosmc/control/controller.hpp"
#include "robosmc/control/implicit_switching.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

struct AdaptiveSmcParams {
  double Lambda = 10.0;   ///< Λ > 0: slope of the sliding surface [1/s]
  double K0 = 1.0;        ///< K(t0) >= mu on every joint [N·m]
  double Kbar = 2000.0;   ///< K̄ > 0: adaptation rate [N·m/rad] (K̇ = K̄|s|)
  double epsilon = 0.05;  ///< ε > 0: the band |s| <= ε the adaptation aims at [rad/s]
  double mu = 0.1;        ///< μ > 0: K's floor [N·m] and its rate there [N·m/s]
  SwitchingDiscretization discretization = SwitchingDiscretization::explicit_euler;
  double sample_time = 1e-3;  ///< h [s], the controller period, > 0

  MaybeError validate() const;
};

class AdaptiveSmcController final : public Controller {
 public:
  /// `model` (required): the nominal model. Not real-time safe.
  MaybeError configure(const AdaptiveSmcParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "adaptive_smc"; }
  const Vector& s() const noexcept { return s_; }
  const Vector& gain() const noexcept { return K_; }  ///< K_i used at the last sample [N·m]
  /// s_i, K_i.
  void signals(Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  AdaptiveSmcParams params_;
  std::unique_ptr<RobotModel> model_;
  ImplicitSwitching implicit_;
  Vector s_, K_, K_next_, a_, h_;
  Matrix M_;
};

}  // namespace robosmc
