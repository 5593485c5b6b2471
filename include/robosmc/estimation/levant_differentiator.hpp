#pragma once
/// \file
/// Levant's arbitrary-order robust exact differentiator in the non-recursive form (Levant 2003,
/// 2005; with a time-varying gain L(t), Levant & Livne 2012; Galicki 2015, eq. (25)), discretized
/// by explicit or implicit Euler.
///
/// Continuous form, order n, input f with |f^{(n+1)}| <= L, σ = z_0 − f,
/// ⌊σ⌉^γ = |σ|^γ sign(σ) (⌊σ⌉^0 is the set-valued sign):
/// \f[
///   \dot z_i = -\lambda_{n-i} L^{\frac{i+1}{n+1}} \lfloor z_0 - f\rceil^{\frac{n-i}{n+1}}
///              + z_{i+1}\quad (i = 0,\dots,n-1),\qquad
///   \dot z_n = -\lambda_0 L \lfloor z_0 - f\rceil^0 .
/// \f]
/// **Indexing of the coefficient tables** (as in Levant 2005 and Levant & Livne 2012, and as
/// Galicki prints (25) for n = 2): the set (λ_0, …, λ_n) is listed from the sign term upwards, so
/// λ_0 multiplies the discontinuous last equation and λ_n the first one. For n = 2 the standard
/// non-recursive set (1.1, 2.12, 2) means ż_0 = −2 L^{1/3}⌊σ⌉^{2/3} + z_1,
/// ż_1 = −2.12 L^{2/3}⌊σ⌉^{1/3} + z_2, ż_2 = −1.1 L sign σ. The non-recursive set follows from the
/// recursive gains (1.1, 1.5, 2, 3, 5, 7, 10, 12) by λ̃_n = λ_n, λ̃_j = λ_j λ̃_{j+1}^{j/(j+1)}
/// (1 <= j < n), λ̃_0 = λ_0 (levant_nonrecursive_from_recursive()); Galicki's printed
/// (1.1, 1.5, 2) is the *recursive* set used in the non-recursive form.
///
/// Discretization with sample step τ, L frozen within a step; A is the shift ((Az)_i = z_{i+1}),
/// c(σ) the vector of correction terms above.
///  - explicit Euler: z_{k+1} = Φ z_k + τ c(σ_k), σ_k = z_{0,k} − f_k. With
///    `proper_discretization` (default) Φ is the exact polynomial map
///    (Φz)_i = Σ_{j>=i} τ^{j−i}/(j−i)! z_j (Livne & Levant 2014's "proper discretization": exact on
///    polynomials of degree <= n); otherwise Φ = I + τA, the literal Euler step. Chatters with
///    amplitude ~ L τ^{n+1−i} in z_i.
///  - implicit Euler (Brogliato, Polyakov & Efimov 2019; Carvajal-Rubio et al. 2021) of the state
///    x: x_{k+1} = x_k + τ (A x_{k+1} + c(σ_{k+1})), σ_{k+1} = x_{0,k+1} − f_{k+1}, i.e.
///    x_{k+1} = (I − τA)^{-1}(x_k + τ c(σ_{k+1})). With p = Σ_j τ^j x_{j,k} − f_{k+1},
///    P = |p|/(L τ^{n+1}) and σ_{k+1} = sign(p) L τ^{n+1} v^{n+1} this is one scalar equation in
///    v >= 0,
///    \f[ v^{n+1} + \lambda_n v^n + \dots + \lambda_1 v + \lambda_0 = P \f]
///    (for n = 2 a cubic in v ∝ |σ|^{1/3}), increasing and convex: closed form for n = 1, monotone
///    Newton from an upper bound otherwise (at most 64 iterations). If P <= λ_0 the set-valued
///    sign absorbs p: σ_{k+1} = 0 exactly and z_0 = f_{k+1} (sliding: no discretization
///    chattering). In sliding the state becomes, after n steps, exactly the backward differences
///    x_i = ∇^i f_k / τ^i of the samples, which are biased (x_1 = f' − τ f''/2 + …). So with
///    `proper_discretization` (default) the outputs are the linear combination
///    z_i = τ^{-i} Σ_{j>=i} t_{ij} τ^j x_j, t_{ij} the coefficient of ∇^j in (−ln(1 − ∇))^i
///    (the backward-differentiation formula, exact on polynomials of degree <= n; the idea of
///    Seeber's "proper implicit discretization", arXiv:2404.02770); otherwise z = x. The
///    alternative of predicting with the Taylor map Φ inside the implicit step is not used: its
///    sliding dynamics are unstable for n >= 3 (spectral radius 1.19 at n = 3), i.e. it chatters.
///
/// Accuracy (Levant 2003): without noise |z_i − f^{(i)}| = O(L τ^{n+1−i}); with noise bounded by
/// ε, O(L^{i/(n+1)} ε^{(n+1−i)/(n+1)}).
///
/// Timing: reset(f0, z) sets the state at t0; each update(f) then advances one step τ and takes
/// the sample at the new instant, so after update(f_k) z(i) estimates f^{(i)}(t_k). (The explicit
/// form's new state does not yet use f_k, only f_{k−1}: that is explicit Euler.)
///
/// Real-time contract: configure() validates and allocates; reset() and update() never allocate,
/// throw or log; update() is noexcept, bounded, and never leaves a non-finite state (a non-finite
/// sample or result holds the state and is counted).
///
/// The shape of every estimator's update() (this one, JointDifferentiators,
/// SlidingPerturbationObserver): `[[nodiscard]] Status update(new measurement(s), held inputs or
/// per-step parameters) noexcept` — it advances one sample, returns what happened (the same value
/// status() returns until the next update()), and the estimates are read from accessors
/// (z(i) here, psi_hat() there).
///
/// Usage:
/// \code
///   robosmc::LevantDifferentiator d;
///   robosmc::LevantParams p;          // n = 2, implicit Euler, standard table (1.1, 2.12, 2)
///   p.lipschitz = 1.1; p.sample_time = 1e-3;
///   if (auto err = d.configure(p)) { /* err->message */ }
///   d.reset(f(0.0));
///   for (int k = 1; k <= N; ++k)
///     if (d.update(f(k * 1e-3)) == robosmc::Status::ok) use(d.z(1), d.z(2));
/// \endcode

#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/scalar.hpp"
#include "robosmc/core/status.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc {

enum class DifferentiatorDiscretization : std::uint8_t { implicit_euler, explicit_euler };

/// Highest order with a coefficient table (recursive gains up to λ_7 = 12).
inline constexpr int kMaxLevantOrder = 7;

/// Parameters of a LevantDifferentiator.
struct LevantParams {
  int order = 2;           ///< n >= 1 (<= 7): estimates f, f', …, f^(n) [-]
  double lipschitz = 1.0;  ///< L > 0: bound on |f^(n+1)| (constant-gain form) [unit of f / s^(n+1)]
  std::vector<double> lambda;  ///< non-recursive coefficients λ_0 … λ_n (λ_0: sign term) [-];
                               ///< empty = levant_nonrecursive_coefficients(order)
  DifferentiatorDiscretization discretization = DifferentiatorDiscretization::implicit_euler;
  double sample_time = 1e-3;          ///< τ [s]
  bool proper_discretization = true;  ///< exact on polynomials of degree <= n (see above);
                                      ///< false = the literal Euler discretization

  /// Checks every field; the message names the field, its value (and index) and the rule.
  MaybeError validate() const;
};

/// The standard non-recursive coefficients λ_0 … λ_n for order n in [1, 7] (NOTES.md's table for
/// n <= 5: (1.1, 1.5), (1.1, 2.12, 2), (1.1, 3.06, 4.16, 3), (1.1, 4.57, 9.30, 10.03, 5),
/// (1.1, 6.75, 20.26, 32.24, 23.72, 7); n = 6, 7 from levant_nonrecursive_from_recursive()
/// rounded to 2 decimals). Empty for an order outside [1, 7].
std::vector<double> levant_nonrecursive_coefficients(int order);

/// The recursive gains λ_0 … λ_n: the first n + 1 of (1.1, 1.5, 2, 3, 5, 7, 10, 12) (Levant 2005).
/// Galicki 2015's printed λ̂ = (1.1, 1.5, 2) is this set for n = 2. Empty outside [1, 7].
std::vector<double> levant_recursive_coefficients(int order);

/// The non-recursive coefficients equivalent to recursive gains λ_0 … λ_n:
/// λ̃_n = λ_n, λ̃_j = λ_j λ̃_{j+1}^{j/(j+1)} for 1 <= j < n, λ̃_0 = λ_0.
std::vector<double> levant_nonrecursive_from_recursive(std::span<const double> recursive);

/// Levant's non-recursive differentiator of order n for one scalar signal.
class LevantDifferentiator {
 public:
  /// Validates and sizes the differentiator. Not real-time safe. On error it is left unconfigured.
  MaybeError configure(const LevantParams& params);

  /// Sets the state at t0: z_0 = f0, z_i = z_initial[i − 1] for i = 1 … min(n, size), others 0
  /// (non-finite entries become 0). Clears the counters. Real-time safe.
  void reset(Real f0, std::span<const Real> z_initial = {}) noexcept;

  /// One step τ with the sample f at the new instant. `lipschitz` = L(t) for this step (frozen
  /// within it); NaN means the configured L. Returns the step's status (also kept in status()):
  /// ok, lipschitz_invalid, input_not_finite, output_not_finite or not_configured; the estimates
  /// are read with z(). Real-time safe: noexcept, no allocation.
  [[nodiscard]] Status update(Real f,
                              Real lipschitz = std::numeric_limits<Real>::quiet_NaN()) noexcept;

  /// Estimate of f^(i), 0 <= i <= order() (0 outside that range or before configure()).
  Real z(int i) const noexcept;
  /// z_0 … z_n.
  std::span<const Real> state() const noexcept { return {z_.data(), z_.size()}; }
  int order() const noexcept { return configured_ ? params_.order : 0; }
  bool configured() const noexcept { return configured_; }
  const LevantParams& params() const noexcept { return params_; }
  /// The coefficients in use, λ_0 … λ_n.
  std::span<const Real> lambda() const noexcept { return {lambda_.data(), lambda_.size()}; }

  Status status() const noexcept { return status_; }
  /// Implicit form: the last step ended in the sliding set (σ = 0, z_0 = f exactly).
  bool sliding() const noexcept { return sliding_; }
  /// z_0 − f of the last accepted sample (implicit: σ_{k+1}; explicit: z_{0,k+1} − f_{k+1}).
  Real sigma() const noexcept { return sigma_; }
  std::uint64_t steps() const noexcept { return steps_; }  ///< accepted updates since reset
  std::uint64_t non_finite_inputs() const noexcept { return non_finite_inputs_; }
  std::uint64_t non_finite_outputs() const noexcept { return non_finite_outputs_; }
  std::uint64_t invalid_lipschitz() const noexcept { return invalid_lipschitz_; }
  /// Most Newton iterations one implicit step needed since reset (0 for n = 1: closed form).
  int max_iterations() const noexcept { return max_iterations_; }

 private:
  Real solve(Real big_p) noexcept;  // v >= 0 with v^{n+1} + Σ λ_m v^m = P (P > λ_0)
  void output(std::span<const Real> x, std::span<Real> z) const noexcept;  // z = T x

  LevantParams params_{};
  bool configured_ = false;
  // the coefficients are computed in double by configure() and rounded once
  std::vector<Real> lambda_;   // λ_0 … λ_n
  std::vector<Real> predict_;  // coefficients of the prediction: predict_[m] multiplies x_{i+m}
  std::vector<Real> tau_pow_;  // τ^0 … τ^{n+1}
  std::vector<Real> bdf_;      // t_{ij} at i (n+1) + j (implicit, proper): z from x
  std::vector<Real> x_;        // the integrated state
  std::vector<Real> z_;        // the outputs
  std::vector<Real> work_;     // the candidate state
  std::vector<Real> out_;      // the candidate outputs
  Real lipschitz_ = 0, tau_ = 0;  // params_'s L and τ
  Real last_f_ = 0;
  Real sigma_ = 0;
  bool sliding_ = false;
  Status status_ = Status::not_configured;
  std::uint64_t steps_ = 0;
  std::uint64_t non_finite_inputs_ = 0;
  std::uint64_t non_finite_outputs_ = 0;
  std::uint64_t invalid_lipschitz_ = 0;
  int max_iterations_ = 0;
};

/// One LevantDifferentiator per joint with the same parameters: vectors in, vectors out.
/// Real-time contract as for LevantDifferentiator.
class JointDifferentiators {
 public:
  /// Validates and sizes `dof` differentiators. Not real-time safe.
  MaybeError configure(const LevantParams& params, Eigen::Index dof);

  /// z_0 = q0; z_i = derivatives[i − 1] (each of size dof(); missing or wrongly sized: 0).
  void reset(const RealVector& q0, std::span<const RealVector> derivatives = {}) noexcept;

  /// One step with the sample q (size dof()); `lipschitz` as in LevantDifferentiator::update.
  /// A non-finite q[j] holds joint j only. Returns the most severe joint status (also kept in
  /// status()); a q whose size is not dof() returns size_mismatch and holds every joint, reading
  /// nothing from q. Real-time safe.
  [[nodiscard]] Status update(const RealVector& q,
                              Real lipschitz = std::numeric_limits<Real>::quiet_NaN()) noexcept;

  /// Estimates of the i-th derivative of every joint, 0 <= i <= order() (zero vector otherwise).
  const RealVector& z(int i) const noexcept;
  int order() const noexcept { return joints_.empty() ? 0 : joints_.front().order(); }
  Eigen::Index dof() const noexcept { return static_cast<Eigen::Index>(joints_.size()); }
  const LevantDifferentiator& joint(Eigen::Index j) const { return joints_[std::size_t(j)]; }
  /// The most severe status over the joints at the last update().
  Status status() const noexcept { return status_; }

 private:
  void gather() noexcept;

  std::vector<LevantDifferentiator> joints_;
  std::vector<RealVector> estimates_;  // estimates_[i][j] = z_i of joint j
  RealVector zero_;
  Status status_ = Status::not_configured;
};

}  // namespace robosmc
