#pragma once
/// \file
/// Wang 2020's fast fractional-order terminal sliding mode control with the sliding perturbation
/// observer (FFOTSMCSPO), and the four controllers of its comparison as presets of the same law.
///
/// Per joint j (the index is dropped), with e = x − x_d (eq. (5)) and sig(x)^r = sign(x)|x|^r:
/// \f[ s = {}_C D^{\alpha} e + \lambda_1\,\mathrm{sig}(e)^{r_1} \qquad (18) \f]
/// \f[ \bar u = \eta^{-1}\bigl[ D^{2-\beta-\alpha}(-k_1 s - k_2\,\mathrm{sig}(s)^{r_2})
///     - D^1 D^{-\alpha} D^1(\lambda_1\,\mathrm{sig}(e)^{r_1}) - \hat\Psi + \ddot x_d
///     - k_3\,\mathrm{sgn}(s) \bigr] \qquad (27) \f]
/// \f[ \tau = M_o\,\eta\,\bar u + C_o\,\dot x \qquad (14) \f]
/// with Ψ̂ from one SlidingPerturbationObserver per joint fed ū and the measured position
/// (and velocity, for its quadratic feed). M_o, C_o are the diagonal identified model (eq. (2)).
///
/// Fractional operators (Grünwald–Letnikov, eqs. (32)–(35), at the sample time): the Caputo
/// D^α e subtracts e(t0) (Property 2); D^{2−β−α} is Riemann–Liouville; D¹D^{−α}D¹ is one operator
/// of order 2 − α (fractional/composite.hpp) applied to f − f(t0), so a nonzero initial error does
/// not hit the law as a delta. Memory: the paper's 50-term window, full memory, or the fast
/// sum-of-exponentials operator. With β = α = 1 every operator is the identity or the backward
/// difference exactly, so the law is the classic SMC (r1 = r2 = 1) or TSMC with an SPO.
///
/// Torque limits (torque_limit; none by default): the command is clipped and the SPO is told
/// the ū the clipped torque gives, so its integrator x̂3 (Ψ̂) never winds up. The law's other
/// memory is the reaching operator D^{2−β−α} of (27), a Grünwald–Letnikov sum over past inputs:
/// it has no state to stop, so `anti_windup: clamp` stops what it is fed instead — while the last
/// command was clipped, its input may not move further in the direction of the limit (it is fed
/// the held input; moving back inward is always allowed). Default none: the law as published
/// (and as this tool ran it before). back_calculation is not offered (no state to correct).
///
/// Presets (Table 1): SMCSPO β=1, α=1, r1=r2=1; TSMCSPO 1, 1, 0.9, 0.9; FOSMCSPO 1, 0.7, 1, 1;
/// FOTSMCSPO 1, 0.7, 0.9, 0.9; FFOTSMCSPO 0.9, 0.7, 0.9, 0.9.
///
/// Usage:
/// \code
///   robosmc::FfotsmcSpoParams p;
///   if (auto err = robosmc::FfotsmcSpoParams::preset("FFOTSMCSPO", 1, p)) { /* err->message */ }
///   p.m_o = robosmc::Vector::Constant(1, 6.7); p.c_o = robosmc::Vector::Constant(1, 2400.0);
///   robosmc::FfotsmcSpoController c;
///   if (auto err = c.configure(p)) { /* err->message */ }
/// \endcode

#include <array>
#include <memory>
#include <cstdint>
#include <string_view>
#include <vector>

#include "robosmc/control/anti_windup.hpp"
#include "robosmc/control/controller.hpp"
#include "robosmc/control/real_input.hpp"
#include "robosmc/control/truth_signals.hpp"
#include "robosmc/core/error.hpp"
#include "robosmc/estimation/sliding_perturbation_observer.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_bank.hpp"
#include "robosmc/model/robot_model.hpp"

namespace robosmc {

/// How the fractional operators keep their history.
enum class FractionalMemory : std::uint8_t {
  window,  ///< the last `window_terms` samples (the paper's 50, eq. (35))
  full,    ///< every sample up to `memory_duration`
  fast,    ///< full memory by sums of exponentials (a SoeBank) to `fast_tolerance`
};
std::string_view to_string(FractionalMemory m) noexcept;

/// The five controllers of Wang 2020, Table 1.
inline constexpr std::array<std::string_view, 5> kWangPresets = {"SMCSPO", "TSMCSPO", "FOSMCSPO",
                                                                  "FOTSMCSPO", "FFOTSMCSPO"};

/// Parameters of FfotsmcSpoController; every gain per joint. An empty g1, g2 or epsilon0 means
/// the stand-in (NOTES.md §1: the paper gives none): ε0 = 1e-3 rad, g1 = 10 η² ε0 (so
/// g1/ε0 = 10 η² > η²), g2 = 4 η² g1 (critically damped eq. (17)).
struct FfotsmcSpoParams {
  Vector beta;     ///< β, order of the reaching law [-], in (0.5, 1]
  Vector alpha;    ///< α, order of the sliding surface [-], in (0, 1]
  Vector r1;       ///< terminal exponent of the surface [-], in (0, 1]
  Vector r2;       ///< exponent of the reaching law [-], in (0, 1]
  Vector lambda1;  ///< λ1, surface slope [1/s^α], > 0
  Vector eta;      ///< η of (14) and the SPO [1/s], > 0
  Vector k1;       ///< [1/s^β], > 0
  Vector k2;       ///< [rad^{1−r2}/s^{...}], > 0
  Vector k3;       ///< switching gain [rad/s²], > 0
  Vector m_o;      ///< M_o, identified inertia [kg·m²], > 0
  Vector c_o;      ///< C_o, identified damping [N·m·s/rad], >= 0
  Vector g1;        ///< SPO gain [rad/s], > 0 (empty: stand-in)
  Vector g2;        ///< SPO gain [rad/s²], > 0 (empty: stand-in)
  Vector epsilon0;  ///< SPO boundary layer [rad], > 0 (empty: stand-in)
  SpoMethod spo_method = SpoMethod::exact;
  SpoFeed spo_feed = SpoFeed::quadratic;
  int spo_substeps = 1;
  Vector torque_limit;  ///< |τ| bound the controller clips to and tells its SPO [N·m]; empty: none
  /// while clipped: none (default) or clamp (D^{2−β−α}'s input held, see the file comment)
  AntiWindup anti_windup = AntiWindup::none;
  double anti_windup_gain = 0.0;  ///< unused (back_calculation is not offered here)
  double sample_time = 1e-3;  ///< h [s], > 0: the fractional operators' and the SPO's step
  FractionalMemory memory = FractionalMemory::window;
  std::size_t window_terms = 50;  ///< N of the window [samples]
  double memory_duration = 40.0;  ///< history the full and fast memories are sized for [s]
  double fast_tolerance = 1e-6;   ///< relative error of the fast operator [-]
  /// NOT IN THE PAPER: the torque from the controller's nominal model, τ = M̂(q) η ū + ĥ(q, q̇)
  /// (inverse dynamics, ĥ = Ĉ q̇ + ĝ + friction) instead of (14)'s τ = M_o η ū + C_o ẋ, so the
  /// SPO, whose model ẍ = η ū + Ψ is unchanged, estimates only what the model leaves out
  /// (M_o and C_o are then unused). Needs the model in configure().
  bool model_feedforward = false;

  /// Writes into `out` Table 1's β, α, r1, r2 for `name` (one of kWangPresets) with the §4.1
  /// gains λ1 = η = 10, k1 = 20, k2 = 0.35, k3 = 0.01, M_o = 1, C_o = 0 on each of `dof` joints
  /// (the other fields their defaults). An unknown name or dof < 1 is an error naming the value
  /// and the rule (for a name, the known ones); `out` is then unchanged.
  static MaybeError preset(std::string_view name, Eigen::Index dof, FfotsmcSpoParams& out);
  /// Sets β, α, r1, r2 of preset `name` (one per joint of `eta`), leaving the gains. An unknown
  /// name is an error as in preset(); nothing changes then.
  MaybeError apply_preset(std::string_view name);

  /// The observer parameters of joint j (stand-ins filled in).
  SpoParams observer(Eigen::Index j) const;

  /// Sizes, ranges and the observer's rule g1/ε0 > η² per joint; the message names the field,
  /// the joint and the rule.
  MaybeError validate(Eigen::Index dof) const;
};

/// The gains the FFOTSMC-SPO family can change while it runs (control/live_gains.hpp): the
/// surface's slope λ1 of (18) and the reaching law's k1, k2, k3 of (27). Not η: it is the SPO's bandwidth too, and
/// its gains g1, g2 follow from it at configure(); not the orders, which size the operators.
struct FfotsmcSpoGains {
  Vector lambda1;      ///< > 0, per joint
  Vector k1, k2, k3;   ///< > 0, per joint
  /// The rules of FfotsmcSpoParams::validate for these four.
  MaybeError validate(Eigen::Index dof) const;
};

class FfotsmcSpoController final : public Controller, public TruthSignalSource {
 public:
  /// Validates, configures the operators and observers, sizes every buffer. `model`: the
  /// nominal model, required with model_feedforward (its dof must match), else unused. Not
  /// real-time safe.
  MaybeError configure(const FfotsmcSpoParams& params, std::unique_ptr<RobotModel> model = nullptr);
  std::string_view type() const noexcept override { return "ffotsmc_spo"; }
  const FfotsmcSpoParams& params() const noexcept { return params_; }

  // live gains (control/live_gains.hpp)
  using Gains = FfotsmcSpoGains;
  FfotsmcSpoGains gains() const { return {params_.lambda1, params_.k1, params_.k2, params_.k3}; }
  /// Real-time safe for gains of dof() entries (Gains::validate).
  void set_gains(const FfotsmcSpoGains& g) noexcept {
    params_.lambda1 = g.lambda1;
    params_.k1 = g.k1;
    params_.k2 = g.k2;
    params_.k3 = g.k3;
    lambda1_ = g.lambda1.cast<Real>();  // into the Real copies the law uses: no temporary
    k1_ = g.k1.cast<Real>();
    k2_ = g.k2.cast<Real>();
    k3_ = g.k3.cast<Real>();
  }

  /// Signals: s_j, psi_hat_j (j = 1..n).
  void signals(Eigen::Ref<Vector> out) const noexcept override;
  /// Simulation only: the true lumped perturbation of eq. (4), psi_j = q̈_j − (τ_j − C_o,j q̇_j) / M_o,j,
  /// what psi_hat_j estimates.
  void truth_signals(const JointState& x, const Vector& qddot, const Vector& tau,
                     Eigen::Ref<Vector> out) const noexcept override;
  const SlidingPerturbationObserver& observer(Eigen::Index j) const { return spo_[j]; }

 protected:
  void do_reset(const JointState& x0, double t0) noexcept override;
  Status compute(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept override;
  /// a blended command: the SPO is told the ū it gives, as after a clip
  void command_applied(const ControlInput& in, Eigen::Ref<const Vector> tau) noexcept override;

 private:
  // the torque of model_feedforward from ū (s_, reach_, composite_out_, psi_hat_ computed)
  Status feedforward_torque(const ControlInput& in, Eigen::Ref<Vector> tau) noexcept;

  /// One fractional operator per joint with the selected memory: a GrunwaldLetnikov each
  /// (window, full) or one SoeBank for all joints (fast).
  struct Operators {
    std::vector<GrunwaldLetnikov> gl;
    SoeBank soe;
    bool fast = false;
    MaybeError configure(const std::vector<GlParams>& joints, bool use_fast, double tolerance);
    void reset(const RealVector& initial) noexcept;
    void reset(Real initial) noexcept;
    void update(const RealVector& samples, RealVector& out) noexcept;
    Vector soe_in, soe_out;  // fast: the SoeBank computes in double (docs/float.md)
  };
  FfotsmcSpoParams params_;
  std::vector<SlidingPerturbationObserver> spo_;
  Operators surface_, reaching_, composite_;  // D^α, D^{2−β−α}, D¹D^{−α}D¹
  // the gains of params_ in Real
  RealVector lambda1_, r1_, r2_, k1_, k2_, k3_, eta_, m_o_, c_o_, torque_limit_;
  RealInput in_;  // the sample's inputs in Real
  RealVector s_, psi_hat_, ubar_;
  RealVector e_, f_, reach_in_, reach_, composite_out_;  // per-sample scratch, sized by configure()
  std::unique_ptr<RobotModel> model_;                    // model_feedforward's nominal model
  Vector accel_, tau_ff_;  // η ū and the feed-forward torque: the model's double interface
  RealVector reach_held_, sat_dir_;  // clamp: D^{2−β−α}'s last input, the last clip's sign (±1, 0)
  bool first_ = true;
};

}  // namespace robosmc
