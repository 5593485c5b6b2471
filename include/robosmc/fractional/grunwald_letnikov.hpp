#pragma once
/// \file
/// Grünwald–Letnikov (GL) weights and the streaming GL operator, as in Wang 2020, eqs. (32)–(35).
///
/// For a signal sampled every h seconds, f_k = f(t0 + k h), the GL operator of real order q is
/// \f[
///   y_k = h^{-q} \sum_{j=0}^{\min(k,\,N-1)} w_j\, f_{k-j},\qquad
///   w_0 = 1,\quad w_j = w_{j-1}\Bigl(1 - \frac{q+1}{j}\Bigr)
///   \quad\Bigl(= \frac{\Gamma(j-q)}{\Gamma(-q)\,\Gamma(j+1)},\ \text{eqs. (32)–(34)}\Bigr),
/// \f]
/// with f = 0 before t0 (the Riemann–Liouville derivative from t0, to which GL is equivalent).
/// q > 0 is a derivative, q < 0 a fractional integral, q = 0 the identity and q = 1 exactly the
/// backward difference (f_k − f_{k−1})/h (w_1 = −1, w_j = 0 for j ≥ 2).
///
/// Memory: the paper truncates the sum at 50 terms (eq. (35): "Γ(k−a)/Γ(k+1) ≈ 0 for k ≥ 50",
/// i.e. N = 50 weights w_0 … w_49; the upper limit printed in (35) would be 51). At h = 2 ms that is
/// 0.1 s of memory — docs/fractional.md measures what that costs. `GlMemory::full(T)` keeps the
/// whole history up to T seconds instead: the exact GL sum.
///
/// Caputo: with `caputo = true` the operator differentiates f − f(t0) (Wang 2020, Property 2,
/// eq. (10) with m = 1), which is the Caputo derivative for 0 < q ≤ 1. For 1 < q < 2, eq. (10)
/// also subtracts t f'(t0); the operator does not (it does not know f'(t0)): subtract it from the
/// samples if you need it. Fractional integrals (q ≤ 0) have no Caputo form and are rejected.
///
/// Cost per update: min(k+1, N) multiply-adds (full memory: grows with the history, up to the
/// capacity); memory 2 N doubles of samples plus N weights. Error against the continuous
/// operator: O(h) for smooth f (first-order method); see tests/fractional/.
///
/// Usage:
/// \code
///   robosmc::GrunwaldLetnikov d;
///   robosmc::GlParams p;
///   p.order = 0.7; p.sample_time = 2e-3; p.memory = robosmc::GlMemory::full(40.0);
///   if (auto err = d.configure(p)) { /* err->message */ }
///   d.reset(e0);                       // before the run
///   double y = d.update(e);            // every sample, starting with the one at t0
/// \endcode

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/scalar.hpp"
#include "robosmc/core/status.hpp"

namespace robosmc {

/// Writes the GL weights w_0 … w_{n−1} of order q into `out` (n = out.size()), by the recursion
/// w_0 = 1, w_j = w_{j−1}(1 − (q+1)/j) (Wang 2020, eq. (34)). Any real q. Real-time safe.
void gl_weights(double order, std::span<double> out) noexcept;

/// The first n GL weights of order q. Allocates.
std::vector<double> gl_weights(double order, std::size_t n);

/// How much history a GrunwaldLetnikov operator keeps.
struct GlMemory {
  enum class Kind : std::uint8_t {
    terms,  ///< the last N samples (the paper's truncated operator, eq. (35))
    full,   ///< every sample since reset, up to max_duration
  };
  Kind kind = Kind::terms;
  std::size_t terms = 50;     ///< N, weights w_0 … w_{N−1} (Kind::terms) [samples]
  double max_duration = 0.0;  ///< the history the full memory is sized for (Kind::full) [s]

  static GlMemory window(std::size_t n) { return {Kind::terms, n, 0.0}; }
  static GlMemory full(double max_duration) { return {Kind::full, 0, max_duration}; }
};

/// Parameters of a GrunwaldLetnikov operator.
struct GlParams {
  double order = 0.5;                      ///< q [-]; |q| <= 10
  double sample_time = 2e-3;               ///< h [s], > 0
  GlMemory memory = GlMemory::window(50);  ///< truncated (N terms) or full (T seconds)
  bool caputo = false;                     ///< subtract the initial value (Property 2); q > 0

  /// Checks every field; the message names the field, its value and the rule.
  MaybeError validate() const;
};

/// Largest number of samples an operator may be sized for (2 × 8 bytes each: 1.6 GB).
inline constexpr std::size_t kMaxGlSamples = 100'000'000;

/// The streaming Grünwald–Letnikov operator (Wang 2020, eqs. (32)–(35)).
///
/// Real-time contract: configure() validates, allocates and sizes the ring buffer; reset() and
/// update() never allocate; update() is noexcept, bounded (at most capacity() multiply-adds) and
/// never returns a non-finite value.
///
/// Past the full memory's maximum duration (more than capacity() samples since reset) the
/// operator keeps working as a window of the last capacity() samples — the oldest sample is
/// dropped at each step, nothing is allocated — and status() reports
/// Status::beyond_memory; steps_beyond_memory() counts those steps.
/// A non-finite sample is replaced by the last finite one (by the reset value before any),
/// status() reports input_not_finite and non_finite_inputs() counts it.
class GrunwaldLetnikov {
 public:
  /// Validates and sizes the operator. Not real-time safe (allocates). On error the operator is
  /// left unconfigured.
  MaybeError configure(const GlParams& params);

  /// Clears the history. `initial_value` is f(t0): subtracted from every sample when caputo,
  /// and the fallback for a non-finite first sample. Real-time safe.
  void reset(Real initial_value = 0) noexcept;

  /// Pushes the sample f_k and returns y_k. Real-time safe: noexcept, no allocation.
  Real update(Real sample) noexcept;

  /// The value update(sample) would return, without changing the state: for implicit schemes,
  /// which solve for the new sample (the operator is affine in it, with slope h^{−q} w_0 = h^{−q}).
  /// Real-time safe.
  Real peek(Real sample) const noexcept;

  /// y_k of the last update() (0 after reset).
  Real value() const noexcept { return value_; }
  Status status() const noexcept { return status_; }
  bool configured() const noexcept { return configured_; }
  const GlParams& params() const noexcept { return params_; }

  /// Samples the operator holds: N (terms), or round(T/h) + 1 (full memory for T seconds).
  std::size_t capacity() const noexcept { return capacity_; }
  /// The weights w_0 … w_{capacity−1}, unscaled (without h^{−q}).
  std::span<const Real> weights() const noexcept { return {weights_.data(), capacity_}; }

  std::uint64_t steps() const noexcept { return steps_; }  ///< updates since reset
  std::uint64_t steps_beyond_memory() const noexcept { return beyond_; }
  std::uint64_t non_finite_inputs() const noexcept { return non_finite_; }

 private:
  GlParams params_{};
  bool configured_ = false;
  std::size_t capacity_ = 0;
  std::vector<Real> weights_;  // w_j, j < capacity (computed in double by gl_weights)
  std::vector<Real> buffer_;     // 2 × capacity: the ring and its mirror, newest first from pos_
  std::size_t pos_ = 0;
  Real scale_ = 1;               // h^q (q > 0: divide) or h^{−q} (q ≤ 0: multiply)
  bool divide_ = false;
  Real initial_ = 0;
  Real last_input_ = 0;
  Real value_ = 0;
  Status status_ = Status::not_configured;
  std::uint64_t steps_ = 0;
  std::uint64_t beyond_ = 0;
  std::uint64_t non_finite_ = 0;
};

}  // namespace robosmc
