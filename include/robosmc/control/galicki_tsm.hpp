#pragma once
/// \file
/// Galicki 2015's absolutely continuous finite-time terminal sliding-mode controller
/// (*Finite-time control of robotic manipulators*, Automatica 2015), with exact derivatives
/// (Theorem 1) or the second-order uniform robust exact differentiator (Theorem 2, eq. (25)–(26)).
///
/// With e = q − q_d and real-branch powers x^{a/b} = sign(x)|x|^{a/b} taken per component:
/// \f[ w = \lambda_2\ddot e^{3/5} + \lambda_2\lambda_1^{3/5}(\dot e^{9/7}+\lambda_0^{9/7}e)^{1/3},
///     \qquad s = \ddot e + \int_{T'}^t w\,d\tau \quad\text{(12)} \f]
/// \f[ u_n = \dddot q_d - w - \Lambda s^\beta \quad\text{(15)},\qquad
///     u_r = -K\frac{s}{\lVert s\rVert},\quad K = \frac{\kappa}{1-\rho}(\rho\lVert u_n\rVert +
///     \mathcal W) \quad\text{(16)} \f]
/// \f[ \dot v = \hat M (u_n + u_r) + \hat F \quad\text{(17)},\qquad \tau = v \f]
/// with \f$\hat M = 2/(\lambda_{\min}(M^{-1})+\lambda_{\max}(M^{-1}))\,I\f$,
/// \f$\rho = (\lambda_{\max}-\lambda_{\min})/(\lambda_{\max}+\lambda_{\min})\f$ (9),
/// \f$\mathcal W = \lambda_{\max}(M^{-1})(\lVert\hat F\rVert + \mathcal E)\f$ (10),
/// \f$\mathcal E = c_3\lVert\dot q\rVert\lVert\ddot q\rVert + c_4\lVert\dot q\rVert^3 +
/// c_5\lVert\dot q\rVert + \alpha_1\f$ (5), and \f$\hat F = \tfrac{d}{dt}(\hat M(q))\ddot q +
/// \tfrac{d}{dt}\hat h(q,\dot q)\f$, the time derivative of the nominal model's inertia and bias
/// forces along the motion (central differences; friction and D are left to the robust term).
/// The disturbance bounds are affine in the norms, as in the paper's experiments:
/// \f$\alpha_0 = a_{00} + a_{0q}\lVert q - q(0)\rVert + a_{0v}\lVert\dot q\rVert\f$,
/// \f$\alpha_1 = a_{10} + a_{1v}\lVert\dot q\rVert + a_{1a}\lVert\ddot q\rVert\f$ (Section 4:
/// 2, 2 and 2, 2).
///
/// Discretization at the sample step h (the paper gives none): w and v̇ by explicit Euler,
/// I_{k+1} = I_k + h w_k, v_{k+1} = v_k + h v̇_k, the command v_{k+1} held over the next sample.
/// The robust term either literally (the unit vector s/‖s‖, discontinuous) or implicitly
/// (backward Euler of the unit vector, Acary & Brogliato 2010):
/// \f$u_r = -K s / \max(\lVert s\rVert, \gamma h K)\f$, the paper's law when ‖s‖ >= γhK and a
/// bounded linear feedback inside that layer.
///
/// Derivative sources:
///  - `exact` (Theorem 1): q̇ as measured; q̈ = nominal forward dynamics with the command held over
///    the last sample, plus the part the model does not know (D, friction, model error) as the
///    mean over that sample, (q̇_k − q̇_{k−1})/h minus the model's mean acceleration — exact as
///    h → 0, O(h) in the unknown part.
///  - `differentiator` (Theorem 2): a second-order Levant differentiator per joint on the measured
///    q (LevantDifferentiator), y1 → q̇, y2 → q̈, started at y1(0) = q̇(0) and y2(0) = the nominal
///    model's q̈ at the initial state and torque (the paper's (−22.1, 5.7) on EDDA), with the
///    paper's time-varying gain L(t) = L′ + L″ (frozen within a step, taken from the previous
///    sample) or a constant L; the concatenated control (26) holds v = v′ for t <= T′.
///
/// Torque limits (control/anti_windup.hpp; none by default): τ = sat(v), and the two integrators
/// of the law are protected by `anti_windup` (default clamp): v of (17), whose increment h v̇
/// moves the command directly (G = 1), and the manifold's integral I of (12), whose increment
/// h w lowers the command (s = ë + I enters u_n with −Λ s^β, so G ≈ −m̂ per unit of I·(1/s)).
/// clamp stops v_i at the limit (resp. holds I_i) while v_i + h v̇_i is beyond it and v̇_i (resp.
/// −w_i) pushes outward; back_calculation adds h k_aw (τ − τ_u) to v and −h k_aw (τ − τ_u)/m̂ to I.
/// With the exact derivatives, the model's q̈ then uses the applied (clipped) command.
///
/// Real-time contract: configure() validates (messages name the value and the rule) and sizes
/// everything; reset() and update() never allocate, throw or log.

#include <memory>
#include <string>
#include <string_view>

#include <Eigen/Cholesky>

#include "robosmc/control/anti_windup.hpp"
#include "robosmc/control/controller.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/control/truth_signals.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/estimation/levant_differentiator.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

enum class RobustTermDiscretization : std::uint8_t {
  literal,   ///< u_r = −K s/‖s‖ (the paper's (16), explicit)
  implicit,  ///< u_r = −K s / max(‖s‖, γ h K)
};

enum class DerivativeSource : std::uint8_t {
  exact,           ///< measured q̇, model-based q̈ (Theorem 1)
  differentiator,  ///< Levant differentiator on q (Theorem 2)
};

enum class DifferentiatorGains : std::uint8_t {
  printed,   ///< Galicki's λ̂ = (1.1, 1.5, 2) (the recursive set) in the non-recursive form (25)
  standard,  ///< the standard non-recursive set (1.1, 2.12, 2)
};

struct GalickiTsmParams {
  // manifold and law, Galicki 2015 Section 4 (equal on every joint)
  double lambda0 = 1.0;      ///< λ0 [1/s^(2/7)… in the homogeneous weights] > 0, eq. (12)
  double lambda1 = 21.0;     ///< λ1 > 0, eq. (12)
  double lambda2 = 16.0;     ///< λ2 > 0, eq. (12)
  double Lambda = 13.0;      ///< Λ > 0, eq. (15)
  double kappa = 6.0;        ///< κ > 1, eq. (16) (Theorem 1)
  double beta = 5.0 / 7.0;   ///< β in (0, 1), eq. (15)
  // model bounds, eq. (3), (5): the paper's "rough conservative" EDDA values
  double c1 = 10.0;   ///< ‖B + C‖ <= c1 [kg·m²]
  double c2 = 150.0;  ///< ‖G‖ <= c2 [N·m]
  double c3 = 25.0;   ///< ‖∂M/∂q‖ + ‖B‖ + ‖C‖ <= c3 [kg·m²]
  double c4 = 5.0;    ///< ‖∂C/∂q‖ <= c4 [kg·m²]
  double c5 = 10.0;   ///< ‖∂G/∂q‖ <= c5 (printed "∂C/∂q", NOTES.md §2) [N·m]
  /// λmin(M⁻¹), λmax(M⁻¹) over the workspace [1/(kg·m²)]; NaN = from the nominal model at
  /// configure(), the extremes over 512 seeded random configurations within the joint limits
  /// (±π where unlimited). They give M̂ and ρ, eq. (9).
  double m_inv_min = std::numeric_limits<double>::quiet_NaN();
  double m_inv_max = std::numeric_limits<double>::quiet_NaN();
  // disturbance bounds α0, α1 of eq. (2), affine in the norms (Section 4: 2, 2 and 2, 2)
  double alpha0_const = 0.0;     ///< [N·m]
  double alpha0_position = 2.0;  ///< × ‖q − q(0)‖ [N·m/rad]
  double alpha0_velocity = 2.0;  ///< × ‖q̇‖ [N·m·s/rad]
  double alpha1_const = 0.0;     ///< [N·m/s]
  double alpha1_velocity = 2.0;  ///< × ‖q̇‖ [N·m/rad]
  double alpha1_acceleration = 2.0;  ///< × ‖q̈‖ [N·m·s/rad]
  // discretization
  double sample_time = 1e-3;  ///< h [s], the controller period
  RobustTermDiscretization robust_term = RobustTermDiscretization::implicit;
  double gamma = 2.0;  ///< γ > 0 of the implicit u_r's layer ‖s‖ < γ h K [-]
  // derivatives
  DerivativeSource source = DerivativeSource::exact;
  DifferentiatorGains differentiator_gains = DifferentiatorGains::printed;
  DifferentiatorDiscretization differentiator_discretization =
      DifferentiatorDiscretization::implicit_euler;
  /// Differentiator gain: NaN = the paper's L(t) = L′ + L″; a positive number = constant L
  /// [rad/s³].
  double lipschitz = std::numeric_limits<double>::quiet_NaN();
  /// y2(0) [rad/s²] per joint; empty = the nominal model's q̈ at the initial state and v′.
  Vector initial_acceleration = Vector();
  double switch_time = 0.0;  ///< T′ of (26) [s]: v = v′ for t - t0 <= T′ (differentiator only)
  Vector initial_torque = Vector();  ///< v′ = v(0) [N·m] per joint; empty = 0 (the paper)
  // saturation (NOT IN THE PAPER, control/anti_windup.hpp)
  Vector torque_limit = Vector();  ///< |τ_i| bound [N·m], > 0 (+inf: none); empty = none
  AntiWindup anti_windup = AntiWindup::clamp;  ///< how v and I behave while τ is clipped
  double anti_windup_gain = 10.0;   ///< k_aw of back_calculation [1/s], in (0, 1/h]; 10: the excess bleeds off in 0.1 s

  /// Checks the theorem's conditions and every field; messages name the field, value and rule.
  MaybeError validate(Eigen::Index dof) const;
};

/// The gains Galicki's law can change while it runs (control/live_gains.hpp): the manifold's
/// (12) and the law's (15), (16). β, the model and disturbance bounds are facts of the plant.
struct GalickiTsmGains {
  double lambda0, lambda1, lambda2;  ///< > 0, eq. (12)
  double Lambda;                     ///< > 0, eq. (15)
  double kappa;                      ///< > 1, eq. (16)
  /// The rules of GalickiTsmParams::validate for these five (Theorem 1).
  MaybeError validate(Eigen::Index dof) const;
};

class GalickiTsmController final : public Controller, public TruthSignalSource {
 public:
  /// `model` (required): the nominal model for M̂'s bounds, F̂ and the exact q̈. Not RT safe.
  MaybeError configure(const GalickiTsmParams& params, std::unique_ptr<RobotModel> model);
  std::string_view type() const noexcept override { return "galicki_tsm"; }
  const GalickiTsmParams& params() const noexcept { return params_; }

  // live gains (control/live_gains.hpp)
  using Gains = GalickiTsmGains;
  GalickiTsmGains gains() const noexcept {
    return {params_.lambda0, params_.lambda1, params_.lambda2, params_.Lambda, params_.kappa};
  }
  /// Real-time safe (two std::pow).
  void set_gains(const GalickiTsmGains& g) noexcept;

  double m_hat() const noexcept { return m_hat_; }  ///< the scalar of M̂ = m̂ I [kg·m²]
  double rho() const noexcept { return rho_; }      ///< ρ of eq. (9)
  double m_inv_min() const noexcept { return m_inv_min_; }
  double m_inv_max() const noexcept { return m_inv_max_; }
  const RealVector& s() const noexcept { return s_; }  ///< the last sliding vector (12)
  const RealVector& v() const noexcept { return v_; }  ///< v = ∫v̇ of (17) for the next sample
  const RealVector& integral() const noexcept { return integral_; }  ///< I = ∫w of (12)
  Real robust_gain() const noexcept { return gain_; }  ///< the last K of (16)
  const RealVector& qdot_estimate() const noexcept { return qd_; }
  const RealVector& qddot_estimate() const noexcept { return qdd_; }
  Real lipschitz() const noexcept { return L_; }  ///< the last L(t) [rad/s³]

  /// s_i, the robust gain K, ‖u_r‖, the estimates q̇_i, q̈_i and L.
  void signals(Eigen::Ref<Vector> out) const noexcept override;
  /// Simulation only: the true q̇_i and q̈_i, against qdot_hat_i and qddot_hat_i.
  void truth_signals(const JointState& x, const Vector& qddot, const Vector& tau,
                     Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  /// v = ∫v̇ of (17) is the command: v(t) = τ, the rest as at a start from (x, t)
  bool seed_command(const JointState& x, double t, const Vector& tau) noexcept override;
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;

 private:
  // a start from (x0, t0) with v already set: by do_reset (v = v′) or seed_command (v = τ)
  void start(const JointState& x0, double t0) noexcept;
  void model_acceleration(const Vector& q, const Vector& qdot, const Vector& tau,
                          Vector& qddot) noexcept;
  void model_rate(const Vector& q, const Vector& qdot, const Vector& qddot) noexcept;  // F̂
  // v += h v̇, I += h w with the torque limits and the anti-windup mode
  void protected_step(Real h) noexcept;

  // params_ and the bounds in Real (the law's arithmetic)
  struct RealParams {
    Real lambda2, Lambda, beta, kappa, c1, c2, c3, c4, c5, l1, l0;
    Real alpha0_const, alpha0_position, alpha0_velocity;
    Real alpha1_const, alpha1_velocity, alpha1_acceleration;
    Real h, gamma, anti_windup_gain, m_inv_min, m_inv_max, m_hat, rho;
  };

  GalickiTsmParams params_;
  RealParams g_{};
  std::unique_ptr<RobotModel> model_;
  JointDifferentiators diff_;
  double m_inv_min_ = 0.0, m_inv_max_ = 0.0, m_hat_ = 0.0, rho_ = 0.0;
  RealInput in_;  // the sample's inputs in Real
  RealVector torque_limit_;
  // state
  RealVector v_, integral_, q0_;
  Vector q_prev_, qdot_prev_;
  Vector applied_;        // sat(v), the command the plant got (v without torque limits)
  bool limited_ = false;  // this sample's τ_u = v + h v̇ was beyond a limit
  double t0_ = 0.0;
  bool first_ = true;
  Real L_ = 0, gain_ = 0, ur_norm_ = 0;
  // workspace: the law's in Real, the nominal model's (double interface) in Vector
  RealVector qd_, qdd_, e_, ed_, edd_, w_, s_, un_, ur_, vdot_, F_real_, tu_, dq_;
  Vector qd_model_, qdd_model_, F_, a_now_, a_prev_, tmp_;
  Vector qp_, qm_, vp_, vm_, hp_, hm_;
  Matrix M_, Mp_, Mm_;
  Eigen::LLT<Matrix> llt_;
  std::array<RealVector, 2> diff_init_;
};

}  // namespace robosmc
