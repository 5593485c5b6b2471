#pragma once
/// \file
/// The Suboptimal second-order sliding-mode family of Ferrara & Incremona 2015: the scalar
/// algorithm (SSOSM, Sec. II-B), the transient function of the integral variant (ISSOSM,
/// Sec. III, eqs. (18)–(20)) and the joint-space controllers on the inverse-dynamics inner loop
/// (Sec. IV-B).
///
/// **Algorithm** (Bartolini, Ferrara, Usai 1998) for the auxiliary system (11)
/// \f$\dot\xi_1 = \xi_2,\ \dot\xi_2 = F + g w\f$, \f$|F| \le F_0\f$, \f$0 < G_1 \le g \le G_2\f$:
/// \f[ w = -\alpha\,U_{max}\,\mathrm{sgn}\big(\xi_1 - \tfrac12\xi_{max}\big) \quad (12), \qquad
///     \alpha = \begin{cases}\alpha^* & (\xi_1 - \frac12\xi_{max})(\xi_{max}-\xi_1) > 0
///     \\ 1 & \text{otherwise}\end{cases} \f]
/// with \f$\xi_{max}\f$ the last extremal value of \f$\xi_1\f$ (initially \f$\xi_1(t_0)\f$), and
/// \f[ \alpha^* \in (0,1] \cap (0, 3G_1/G_2),\qquad
///     U_{max} > \max\Big(\frac{F_0}{\alpha^* G_1},\ \frac{4F_0}{3G_1 - \alpha^* G_2}\Big)
///     \quad (13). \f]
/// Extremal values are detected either by a sign change of an estimate of \f$\xi_2\f$ (Remark 1,
/// Fig. 1) or by a reversal of the sampled \f$\xi_1\f$ beyond a dead-band.
///
/// **Transient function** (18)–(20), T = t_f − t_0:
/// \f[ \varphi(t) = (t-t_f)^2\big(c_0 + c_1(t-t_0)\big)\ (t_0 \le t \le t_f),\ 0\ (t > t_f),\quad
///     c_0 = \frac{s(t_0)}{T^2},\ c_1 = \frac{\dot s(t_0)}{T^2} + \frac{2 s(t_0)}{T^3}. \f]
/// With \f$\xi_1 = \Sigma = s - \varphi\f$ the perturbation is \f$F - \ddot\varphi\f$, so for ISSOSM
/// condition (13) must hold with \f$F_0 + \max|\ddot\varphi|\f$ (NOTES.md §3), where
/// \f$\max|\ddot\varphi| = \max(|6s/T^2 + 4\dot s/T|,\ |6s/T^2 + 2\dot s/T|)\f$.
///
/// **Joint-space controllers** (Sec. IV-B): per joint, \f$s_i = m_i e_i + \dot e_i\f$ (36) with
/// e = q_d − q; the inner loop (33) gives \f$\ddot q = u - \eta\f$, so
/// \f$\ddot s_i = \dots - w_i\f$ (38): g = −1, and the applied law is the algorithm's output with
/// the opposite sign, \f$\dot u_i = +\alpha U_{max,i}\,\mathrm{sgn}(\xi_{1,i} - \frac12\xi_{max,i})\f$,
/// integrated as \f$u_i = \int w_i\,dt\f$ (39). SSOSM: ξ1 = s. ISSOSM: ξ1 = Σ = s − φ. Both hold
/// u = 0 before t_0 while Levant's first-order differentiator (21)–(22) on s converges; ṡ(t_0) for φ
/// is selectable (Remark 2).
///
/// \code
///   robosmc::SuboptimalParams p = robosmc::SuboptimalParams::table_one();   // Table I gains
///   robosmc::SuboptimalController issosm(robosmc::SuboptimalVariant::integral);
///   if (auto err = issosm.configure(p, model, 1e-3)) { /* report */ }
/// \endcode

#include <memory>

#include <Eigen/Cholesky>
#include <string_view>
#include <vector>

#include "robosmc/control/anti_windup.hpp"
#include "robosmc/control/inner_loop.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/control/truth_signals.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/estimation/levant_differentiator.hpp"

namespace robosmc {

/// The lower bound of (13) on U_max: max(F0/(α* G1), 4 F0/(3 G1 − α* G2)).
double suboptimal_u_max_bound(double alpha_star, double f0, double g1, double g2) noexcept;

/// Checks α* ∈ (0, 1] ∩ (0, 3 G1/G2), G2 >= G1 > 0, F0 >= 0 and U_max > the bound (13). `label`
/// (e.g. "[2]") goes after each name in the message.
MaybeError check_suboptimal_condition(double alpha_star, double u_max, double f0, double g1,
                                      double g2, std::string_view label = "");

/// How the extremal values ξ_max are detected.
enum class PeakDetection {
  derivative_sign,    ///< ξ2's estimate changes sign (Remark 1, Fig. 1); ξ_max = ξ1 then
  sample_difference,  ///< ξ1 retreats from its running extremum by more than the dead-band
};

struct SuboptimalAlgorithmParams {
  double alpha_star = 0.9;  ///< α* [-], in (0, 1]
  double u_max = 1.0;       ///< U_max [units of w], > 0
  PeakDetection peak_detection = PeakDetection::derivative_sign;
  double dead_band = 0.0;   ///< sample_difference: retreat that counts as a reversal [units of ξ1], >= 0

  MaybeError validate() const;
};

/// The scalar Suboptimal algorithm (steps 2–6 of the SSOSM statement). Real-time safe.
class SuboptimalAlgorithm {
 public:
  MaybeError configure(const SuboptimalAlgorithmParams& params);
  /// Step 3: ξ_max = ξ1(t0).
  void reset(Real xi1_t0) noexcept;
  /// One sample: steps 4 (α), 5 (latch ξ_max if ξ1 is extremal) and 6; returns w of (12).
  /// `xi2_estimate` is used only by derivative_sign detection.
  Real update(Real xi1, Real xi2_estimate) noexcept;

  Real xi_max() const noexcept { return xi_max_; }
  bool latched() const noexcept { return latched_; }  ///< this sample latched a new ξ_max
  Real alpha() const noexcept { return alpha_; }
  const SuboptimalAlgorithmParams& params() const noexcept { return p_; }

 private:
  SuboptimalAlgorithmParams p_;
  Real alpha_star_ = 0, u_max_ = 0, dead_band_ = 0;  // p_ in Real
  Real xi_max_ = 0, alpha_ = 1;
  bool latched_ = false;
  int direction_ = 0;     // sign of the last ξ2 estimate, or of the last ξ1 motion
  Real extremum_ = 0;     // sample_difference: running extremum since the last reversal
};

/// φ of (18)–(20). Real-time safe.
class TransientFunction {
 public:
  /// Designs φ so that φ(t0) = s0, φ̇(t0) = sdot0 and φ = φ̇ = 0 from tf on (tf > t0).
  void design(double s0, double sdot0, double t0, double tf) noexcept;
  double value(double t) const noexcept;              ///< φ(t)
  double derivative(double t) const noexcept;         ///< φ̇(t)
  double second_derivative(double t) const noexcept;  ///< φ̈(t) (0 after tf)
  /// max over [t0, tf] of |φ̈|: the larger of |φ̈(t0)| and |φ̈(tf)| (φ̈ is linear there).
  double max_abs_second_derivative() const noexcept;
  double c0() const noexcept { return c0_; }
  double c1() const noexcept { return c1_; }

 private:
  double t0_ = 0.0, tf_ = 0.0, c0_ = 0.0, c1_ = 0.0;
};

/// Condition (13) for ISSOSM: with F0 + max|φ̈| as the perturbation bound (NOTES.md §3).
MaybeError check_issosm_condition(double alpha_star, double u_max, double f0, double g1, double g2,
                                  const TransientFunction& phi, std::string_view label = "");

/// Where ṡ(t0), which sets c1 of (20), comes from (Remark 2).
enum class SlidingRateAtStart {
  differentiator,     ///< z1(t0) of the differentiator running on s from t = 0
  zero,               ///< z0(t0) = s(t0), z1(t0) = 0: the differentiator restarts at t0
  finite_difference,  ///< (s(t0) − s(t0 − h))/h; the differentiator restarts from it at t0
};

enum class SuboptimalVariant { plain, integral };  ///< SSOSM, ISSOSM

struct SuboptimalParams {
  Vector m;           ///< m_i of s = m e + ė (36) [1/s], > 0
  Vector alpha_star;  ///< α*_i [-], in (0, 1] ∩ (0, 3 G1/G2)
  Vector u_max;       ///< U_max,i [rad/s³], > 0
  /// F0,i [rad/s³] for checking (13) at configure (ISSOSM: F0 only; the φ̈ part is known at t0 and
  /// reported by condition13_margin()); empty = not checked.
  Vector perturbation_bound;
  double g1 = 1.0;    ///< G1 [-]: |∂s̈/∂w| lower bound (1 with an exact B)
  double g2 = 1.0;    ///< G2 [-]
  double t0 = 0.1;    ///< start of the algorithm [s]; u = 0 before (differentiator convergence)
  double tf = 2.0;    ///< ISSOSM: end of the transient φ [s], > t0
  PeakDetection peak_detection = PeakDetection::derivative_sign;
  Vector dead_band;   ///< sample_difference dead-band per joint [rad/s]; empty = 0
  /// Levant differentiator on s: Lipschitz constant L_i of ṡ [rad/s³]; empty = 2 U_max,i
  /// (L >= F0 + sup|s̈| with |s̈| <= F0 + U_max < 2 U_max).
  Vector lipschitz;
  DifferentiatorDiscretization discretization = DifferentiatorDiscretization::implicit_euler;
  SlidingRateAtStart sdot_start = SlidingRateAtStart::differentiator;
  InnerLoopParams inner_loop;
  /// NOT IN THE PAPER: |τ_i| bound of the inner loop's command [N·m], > 0 (+inf: none); empty =
  /// none. While τ is clipped, u = ∫w (39) is protected by `anti_windup` (control/anti_windup.hpp):
  /// clamp holds u_i while its increment pushes τ_i further out ((B Δu)_i has τ_u,i's sign);
  /// back_calculation adds h k_aw B⁻¹(τ − τ_u) to u (the excess torque mapped through (33)).
  Vector torque_limit;
  AntiWindup anti_windup = AntiWindup::clamp;
  double anti_windup_gain = 10.0;  ///< k_aw of back_calculation [1/s], in (0, 1/h]

  /// m = 10, α* = 0.9, U_max = (630, 2130, 10250): Table I (simulation) for 3 joints.
  static SuboptimalParams table_one();
  /// Table II (experiments): U_max = (630, 1820, 15230).
  static SuboptimalParams table_two();
  /// Table I's first-joint values for every one of n joints (a default for any arm).
  static SuboptimalParams uniform(Eigen::Index n, double m = 10.0, double alpha_star = 0.9,
                                  double u_max = 630.0);

  MaybeError validate(Eigen::Index dof) const;
};

class SuboptimalController final : public InnerLoopController, public TruthSignalSource {
 public:
  explicit SuboptimalController(SuboptimalVariant variant) : variant_(variant) {}
  /// `model` (required) gives B and n̂; `sample_time` is the control period h [s] (> 0) used for
  /// u = ∫w dt and the differentiator. Not real-time safe.
  MaybeError configure(const SuboptimalParams& params, std::unique_ptr<RobotModel> model,
                       double sample_time);
  std::string_view type() const noexcept override {
    return variant_ == SuboptimalVariant::integral ? "issosm" : "ssosm";
  }
  const SuboptimalParams& params() const noexcept { return params_; }
  SuboptimalVariant variant() const noexcept { return variant_; }

  /// φ_i as designed at t0 (ISSOSM).
  const TransientFunction& transient(Eigen::Index i) const noexcept { return phi_[size_t(i)]; }
  /// U_max,i − bound (13) at t0 with F0 (+ max|φ̈_i| for ISSOSM); NaN before t0 or without F0.
  const Vector& condition13_margin() const noexcept { return margin_; }
  /// s_i(t0) and ṡ_i(t0) as used at t0.
  const Vector& sliding_at_start() const noexcept { return s_t0_; }
  const Vector& sliding_rate_at_start() const noexcept { return sdot_t0_; }

  /// s_i, xi1_i (Σ for ISSOSM), xi_max_i, sdot_hat_i (z1), u_i for every joint.
  void signals(Eigen::Ref<Vector> out) const noexcept override;
  /// Simulation only: the true ṡ_i = m_i(q̇_d − q̇)_i + (q̈_d − q̈)_i, against the differentiator's
  /// sdot_hat_i.
  void truth_signals(const JointState& x, const Vector& qddot, const Vector& tau,
                     Eigen::Ref<Vector> out) const noexcept override;

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  /// u = ∫w of (39) starts from the running command's u (held until t0, as u = 0 otherwise)
  bool seed_acceleration(const Vector& u) noexcept override;
  Status acceleration(const ControlInput& in, Eigen::Ref<Vector> u) noexcept override;
  void on_saturation(const Matrix& B, const Vector& tau_u, const Vector& tau) noexcept override;

 private:
  void start(double t) noexcept;  // at t0: design φ, initialise ξ_max

  SuboptimalVariant variant_;
  SuboptimalParams params_;
  double h_ = 0.0;  // the sample time, double like t
  Real h_real_ = 0;  // h in Real
  std::vector<SuboptimalAlgorithm> algorithm_;
  std::vector<LevantDifferentiator> differentiator_;
  std::vector<TransientFunction> phi_;
  Vector lipschitz_, margin_, s_t0_, sdot_t0_;
  RealInput in_;  // the sample's inputs in Real
  RealVector m_real_, s_, s_prev_, xi1_, sdot_hat_, u_;
  Vector ref_qdot_, ref_qddot_;  // the last sample's reference, for truth_signals
  RealVector du_, u_prev_;       // this sample's increment of u, and u before it
  Vector du_model_, push_, excess_;  // Δu, B Δu, B⁻¹(τ − τ_u): the model's double interface
  Eigen::LLT<Matrix> llt_;
  bool first_sample_ = true, started_ = false;
};

}  // namespace robosmc
