#pragma once
/// \file
/// The super-twisting algorithm (Levant 1993) on the sliding variable s = ė + Λe, e = q − q_d,
/// with the nominal model's feed-forward through the inverse-dynamics inner loop
/// (control/inner_loop.hpp):
/// \f[ \tau = \hat M(q)\,(\ddot q_d - \Lambda\dot e + w) + \hat n(q,\dot q),\qquad
///     w = -k_1 |s|^{1/2}\mathrm{sign}(s) + v,\qquad \dot v = -k_2\,\mathrm{sign}(s) \f]
/// per joint. With M̂ = M the closed loop is, per joint, the STA's standard form
/// \f$\dot s = w + \rho\f$ with ρ = M⁻¹(d − ñ) (disturbance, unmodelled friction, model error):
/// s and ṡ reach 0 in finite time when |ρ̇_i| <= L_i and the gains satisfy the condition below.
/// Units: s [rad/s], w, v [rad/s²], L and k2 [rad/s³], k1 [rad^½/s^{3/2}].
///
/// **Gain condition** (validate()). Moreno & Osorio 2012 (strict Lyapunov functions for the STA)
/// write the loop in ζ = (|s|^½ sign s, v + ρ):
/// \f$\dot\zeta = |\zeta_1|^{-1}(A_\theta\zeta)\f$ with
/// \f$A_\theta = \begin{pmatrix}-k_1/2 & 1/2\\ -k_2+\theta L & 0\end{pmatrix}\f$,
/// θ = sign(s) ρ̇/L ∈ [−1, 1], and certify it with a quadratic V = ζᵀPζ. A strict one exists
/// for every |ρ̇| <= L iff A₊₁ and A₋₁ (Hurwitz iff k1 > 0, k2 > L) have a common quadratic
/// Lyapunov function (V̇ is linear in θ). For a pair of Hurwitz 2×2 matrices that holds iff
/// A₊₁A₋₁ and A₊₁A₋₁⁻¹ have no negative real eigenvalue (Shorten & Narendra; for a rank-one
/// difference, as here, the first suffices). A₊₁A₋₁⁻¹ = diag(1, (k2 − L)/(k2 + L)) has none;
/// A₊₁A₋₁ has trace k1²/4 − k2 and determinant (k2² − L²)/4, which gives, in closed form (the
/// least conservative test of Moreno & Osorio's quadratic family: any pair meeting their
/// explicit inequalities passes it; tests/control/super_twisting_test.cpp checks it against a
/// search for P),
/// \f[ k_2 > L \quad\text{and}\quad
///     \big(k_1^2 \ge 4L \ \text{ or }\ k_2 > k_1^2/8 + 2L^2/k_1^2\big). \f]
/// The default rule k1 = 2√L, k2 = 1.1 L is the smallest k1 at which every k2 > L passes.
/// **The often quoted k1 = 1.5√L, k2 = 1.1 L (Levant 1998's differentiator gains) does not pass:**
/// at k1 = 1.5√L the bound is k2 > 1.170 L. Seeber & Horn 2017 prove that pair stable with a
/// non-quadratic argument; robosmc checks only the quadratic certificate, so it rejects it.
///
/// **Discretizations** at the controller period h (the command is held over the sample):
///  - explicit Euler (Levant's sampled STA): w_k = −k1|s_k|^½ sign(s_k) + v_k,
///    v_{k+1} = v_k − h k2 sign(s_k). In sliding, s = O(h²) and w chatters at O(h) (its
///    integrator steps by h k2 every sample), which the torque inherits.
///  - implicit (Brogliato, Polyakov & Efimov 2020, the implicit Euler scheme of the STA:
///    x_{k+1} = x_k + h(−k1|x_{k+1}|^½ σ + z_{k+1}), z_{k+1} = z_k − h k2 σ, σ ∈ Sign(x_{k+1}),
///    solved exactly; the equation numbers of the paper were not available to us, so none are
///    cited). The controller cannot set s_{k+1}; it solves the step on the predicted
///    s_{k+1} = s_k + h(w_k + ρ̂_k), where ρ̂_k = (s_k − s_{k−1})/h − w_{k−1} is the mean of ρ
///    over the last sample (measured, 0 at the first sample), i.e. with x = s and
///    z = v + ρ̂ in the scheme above. Per joint, with p = s_k + h(v_k + ρ̂_k):
///    if |p| <= h² k2: s̃ = 0, σ = p/(h² k2) (the set-valued sign absorbs p); else
///    √|s̃| = r > 0 solves r² + h k1 r + h² k2 = |p| (closed form), s̃ = sign(p) r², σ = sign(p).
///    Then v_{k+1} = v_k − h k2 σ and w_k = −k1 √|s̃| σ + v_{k+1}, so that
///    s_k + h(w_k + ρ̂_k) = s̃ exactly. When ρ is constant over two samples ρ̂ = ρ and the
///    closed loop *is* the implicit scheme in (s, v + ρ): the unperturbed implicit STA reaches
///    (0, 0) in finitely many steps (Brogliato et al. 2020), so s reaches 0 to rounding and v
///    settles at −ρ. With a Lipschitz ρ the one-step prediction error is h(ρ_k − ρ_{k−1}) =
///    O(h²), which bounds s at O(h²). Why this form rather than the literal implicit step on
///    s_k alone (ρ̂ = 0): that one re-zeroes v inside the layer every sample and leaves a constant
///    perturbation's s at h ρ (O(h), not 0). The price of ρ̂: it differences the measured s, so
///    sensor noise on q̇ reaches w with a gain ~ 1/h.
///
/// Real-time contract: configure() validates and sizes; reset() and update() never allocate.

#include <memory>

#include "robosmc/control/implicit_switching.hpp"
#include "robosmc/control/inner_loop.hpp"
#include "robosmc/core/error.hpp"

namespace robosmc {

/// Checks k1 > 0 and the quadratic strict-Lyapunov condition above for one joint; the message
/// names k1[i] or k2[i], their values, L[i] and the rule.
MaybeError check_super_twisting_gains(double k1, double k2, double L, Eigen::Index i);

/// The smallest k2 the condition admits for k1 and L (exclusive): max(L, k1²/8 + 2L²/k1²) when
/// k1² < 4L, else L.
double super_twisting_k2_bound(double k1, double L) noexcept;

/// One STA sample of one joint: returns w_k [rad/s²] and advances `v` to v_{k+1}. `rho_hat` is
/// used only by the implicit step. Real-time safe.
double super_twisting_step(SwitchingDiscretization d, double s, double rho_hat, double k1,
                           double k2, double h, double& v) noexcept;

struct SuperTwistingParams {
  /// The tool's defaults: Λ = 10 1/s, L = 100 rad/s³ on every joint, gains from L.
  static SuperTwistingParams defaults(Eigen::Index dof) {
    SuperTwistingParams p;
    p.L = Vector::Constant(dof, 100.0);
    return p;
  }

  double Lambda = 10.0;  ///< Λ > 0: slope of s = ė + Λe [1/s]
  Vector L;              ///< bound on |ρ̇_i| per joint [rad/s³], > 0
  Vector k1;             ///< [rad^½/s^{3/2}] per joint; empty = 2√L
  Vector k2;             ///< [rad/s³] per joint; empty = 1.1 L
  SwitchingDiscretization discretization = SwitchingDiscretization::implicit_euler;
  double sample_time = 1e-3;   ///< h [s], the controller period, > 0
  InnerLoopParams inner_loop;  ///< what n̂ holds (default: C q̇ + g + F_v q̇, no Coulomb)

  /// Sizes, signs and the gain condition for every joint.
  MaybeError validate(Eigen::Index dof) const;
  /// k1 and k2 as used: the given ones or the default rule.
  Vector gain_k1() const;
  Vector gain_k2() const;
};

class SuperTwistingController final : public InnerLoopController {
 public:
  /// `model` (required): the nominal model of the inner loop. Not real-time safe.
  MaybeError configure(const SuperTwistingParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "super_twisting"; }
  const Vector& s() const noexcept { return s_; }
  const Vector& v() const noexcept { return v_; }  ///< the integral state v_k [rad/s²]
  const Vector& k1() const noexcept { return k1_; }
  const Vector& k2() const noexcept { return k2_; }
  /// s_i, then v_i.
  void signals(Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept override;

 private:
  SuperTwistingParams params_;
  Vector k1_, k2_;
  Vector s_, v_, s_prev_, w_prev_;
  bool first_ = true;
};

}  // namespace robosmc
