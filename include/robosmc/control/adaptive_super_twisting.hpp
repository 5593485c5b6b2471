#pragma once
/// \file
/// The adaptive-gain super-twisting controller of Shtessel, Taleb & Plestan 2012 (*A novel
/// adaptive-gain supertwisting sliding mode controller*, Automatica 48(5)) on the same sliding
/// variable and inner loop as control/super_twisting.hpp: no bound on the perturbation is needed.
///
/// Per joint, s = ė + Λe, τ = M̂(q̈_d − Λė + w) + n̂ and the paper's adaptive law (cited without
/// an equation number: the paper's text was not at hand when this was written)
/// \f[ w = -\alpha |s|^{1/2}\mathrm{sign}(s) + v,\qquad \dot v = -\beta\,\mathrm{sign}(s),\qquad
///     \beta = 2\varepsilon\alpha + \lambda + 4\varepsilon^2, \f]
/// \f[ \dot\alpha = \begin{cases} \omega_1\sqrt{\gamma_1/2}\ \mathrm{sign}(|s| - \mu) &
///     \alpha > \alpha_m \\ \eta & \alpha \le \alpha_m \end{cases} \f]
/// α grows while |s| is outside the boundary μ and shrinks inside it, so it settles where the
/// loop just holds |s| <= μ (a "real" second-order sliding mode, not an ideal one): it does not
/// over-estimate the gain the perturbation needs, and it grows again when the perturbation grows.
/// α_m > 0 keeps the gain positive. Units as in super_twisting.hpp: α [rad^½/s^{3/2}],
/// β [rad/s³], μ [rad/s]; ε, λ, ω1, γ1, η carry the units that make β and α̇ consistent.
///
/// Discretization at the controller period h: α by explicit Euler, α_{k+1} = max(α_m, α_k + h α̇_k)
/// (the continuous law slides on α = α_m, where α̇ = η > 0), and
/// the STA step with the gains (α_k, β_k) frozen over the sample, either explicit or implicit
/// exactly as in super_twisting.hpp (super_twisting_step()).
///
/// Real-time contract: configure() validates and sizes; reset() and update() never allocate.

#include <memory>

#include "robosmc/control/super_twisting.hpp"

namespace robosmc {

struct AdaptiveSuperTwistingParams {
  double Lambda = 10.0;     ///< Λ > 0: slope of s = ė + Λe [1/s]
  double mu = 0.01;         ///< μ > 0: the boundary |s| <= μ the adaptation aims at [rad/s]
  double alpha0 = 1.0;      ///< α(t0) >= alpha_min, every joint
  double alpha_min = 0.01;  ///< α_m > 0: the smallest gain
  double omega1 = 200.0;    ///< ω1 > 0: adaptation rate of α
  double gamma1 = 2.0;      ///< γ1 > 0: α̇ = ±ω1 √(γ1/2) outside the floor
  double eta = 10.0;        ///< η > 0: α̇ at the floor α <= α_m
  double epsilon = 1.0;     ///< ε > 0 in β = 2εα + λ + 4ε²
  double lambda = 1.0;      ///< λ > 0 in β = 2εα + λ + 4ε²
  SwitchingDiscretization discretization = SwitchingDiscretization::implicit_euler;
  double sample_time = 1e-3;   ///< h [s], the controller period, > 0
  InnerLoopParams inner_loop;  ///< what n̂ holds (default: C q̇ + g + F_v q̇, no Coulomb)

  MaybeError validate() const;
};

class AdaptiveSuperTwistingController final : public InnerLoopController {
 public:
  /// `model` (required): the nominal model of the inner loop. Not real-time safe.
  MaybeError configure(const AdaptiveSuperTwistingParams& params,
                       std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "adaptive_super_twisting"; }
  const Vector& s() const noexcept { return s_; }
  const Vector& alpha() const noexcept { return alpha_; }  ///< α_i used at the last sample
  const Vector& beta() const noexcept { return beta_; }    ///< β_i used at the last sample
  /// s_i, α_i, β_i.
  void signals(Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept override;

 private:
  AdaptiveSuperTwistingParams params_;
  Vector s_, v_, alpha_, beta_, alpha_next_, s_prev_, w_prev_;
  bool first_ = true;
};

}  // namespace robosmc
