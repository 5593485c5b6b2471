#pragma once
/// \file
/// A fast full-memory Grünwald–Letnikov operator: the tail of the GL weights replaced by a sum of
/// exponentials (SOE), so each sample costs O(number of exponentials) whatever the history length.
///
/// **What it computes.** The same value as GrunwaldLetnikov with full memory (Wang 2020,
/// eq. (32)), y_k = h^{−q} Σ_{j=0}^{k} w_j^{(q)} f_{k−j}, to a stated tolerance, for any real order
/// q in [−10, 10] and histories up to a stated maximum of L samples.
///
/// **Integer part first (exact).** The GL weights multiply as generating functions,
/// Σ_j w_j^{(q)} z^j = (1 − z)^q, so with m = ⌈q⌉ and p = q − m ∈ (−1, 0]
/// \f[
///   y_k = h^{-p} \sum_{j=0}^{k} w^{(p)}_j\, g_{k-j},
/// \f]
/// with g = ∇^m f / h^m for m > 0 (backward differences) and g = h^{|m|} Σ^{|m|} f for m < 0
/// (running sums), and g = f for m = 0,
/// exactly (∇f_k = f_k − f_{k−1}, Σf_k = Σ_{i≤k} f_i, f = 0 before t0). E.g. D^{0.3} = D^{−0.7}∇/h,
/// D^{1.3} = D^{−0.7}∇²/h², D^{−1.3} = D^{−0.3} h Σ. Integer orders are therefore exact (p = 0: no
/// exponentials; q = 1 gives (f_k − f_{k−1})/h bit for bit, q = 0 the identity). For p ∈ (−1, 0)
/// every weight w_j^{(p)} is positive, so the approximated tail never cancels against the exact
/// part (which it does, by orders of magnitude, if D^{1.3} of t² is approximated directly).
///
/// **The exponentials.** For p ∈ (−1, 0) and j ≥ 1 the weights have the integral form
/// \f[
///   w^{(p)}_j = -\frac{\sin \pi p}{\pi} \int_0^\infty e^{-s j}\, e^{p s}(1 - e^{-s})^p\, ds
///   = -\frac{\sin \pi p}{\pi} \int_{-\infty}^{\infty} e^{-j e^u}\, e^{(1+p)u}\,
///     e^{p e^u} \Bigl(\frac{1 - e^{-e^u}}{e^u}\Bigr)^{p} du ,
/// \f]
/// (from B(j−p, p+1) with x = e^{−s}). The integrand in u = ln s is analytic in a strip, so the
/// trapezoidal rule with step Δu converges geometrically, uniformly in j (relative error about
/// e^{−π²/Δu}); each node s_i = e^{u_i} is one exponential e^{−s_i j}. The nodes with
/// s_i < 1/L (where e^{−s_i j} is nearly constant for j ≤ L) are lumped into a few Gauss nodes of
/// their discrete measure (Lanczos), and the far-left geometric tail is summed in closed form.
/// Δu is then refined until the measured maximum of |ŵ_j − w_j| / w_j over K0 ≤ j ≤ L is at most
/// ε_w = tolerance / 4 (all j ≤ 4096, then a geometric grid of ratio 1.002; the exact w_j from the
/// recursion in long double, and for j > 4096 from the asymptotic expansion of Γ(j−p)/Γ(j+1)).
/// The first K0 weights are applied exactly to the last K0 samples (a short exact window).
///
/// **Error (the guarantee).** With ε_w = tolerance / 4, for every step k ≤ L
/// \f[
///   |y_k - y^{GL}_k| \le \varepsilon_w\, h^{-p} \sum_{j=K_0}^{k} w^{(p)}_j |g_{k-j}|
///   \le \varepsilon_w\, h^{-p} \max_{i \le k} |g_i| \sum_{j=K_0}^{k} w^{(p)}_j ,
/// \f]
/// plus rounding; error_bound() returns the right-hand bound for the last step. The share 1/4 is
/// there so that the relative error the issue measures, max_k |y_k − y^GL_k| / max_k |y^GL_k|,
/// stays below the tolerance on smooth signals (sin 2πt, t², 1 − e^{−t} at 2 ms over 10⁶ steps:
/// measured 0.1–0.35 × tolerance; with ε_w = tolerance it reached 1.3 × on sin 2πt, q = 0.3).
/// Past L samples the tail weights decay faster than w_j (the slowest exponential is about
/// e^{−j/L}): the operator keeps running, status() reports beyond_memory, error_bound() is +∞.
///
/// **Cost.** Per update: K0 + 2n multiply-adds (n = num_exponentials(), padded to a multiple of 4)
/// plus |m| differences or sums; memory 2K0 + 3n doubles. Typical n at K0 = 8: about 30 for
/// ε = 1e−6 and 40 for ε = 1e−9 at L = 10⁶ (docs/fractional.md). configure() costs a few ms.
///
/// Usage:
/// \code
///   robosmc::SoeOperator d;
///   robosmc::SoeParams p;
///   p.order = 0.7; p.sample_time = 2e-3; p.tolerance = 1e-6; p.max_history = 1'000'000;
///   if (auto err = d.configure(p)) { /* err->message */ }
///   d.reset(e0);
///   double y = d.update(e);  // every sample
/// \endcode

#include <cstddef>
#include <cstdint>

#include "robosmc/core/error.hpp"
#include "robosmc/core/status.hpp"
#include "robosmc/fractional/exponential_sum.hpp"
#include "robosmc/fractional/soe_bank.hpp"

namespace robosmc {

/// The fast long-memory GL operator (see the file comment for the maths, cost and error): one
/// channel of a SoeBank, the same bits.
///
/// Real-time contract as GrunwaldLetnikov: configure() allocates and fits the exponentials;
/// reset() and update() never allocate; update() is noexcept, costs a fixed K0 + 2n
/// multiply-adds and never returns a non-finite value. A non-finite sample is replaced by the last
/// finite one (status input_not_finite, counted in non_finite_inputs()).
class SoeOperator {
 public:
  /// Validates, fits the exponential sum, sizes the buffers. Not real-time safe.
  MaybeError configure(const SoeParams& params);

  /// Clears the history; `initial_value` is f(t0) (subtracted when caputo). Real-time safe.
  void reset(double initial_value = 0.0) noexcept { bank_.reset(initial_value); }

  /// Pushes f_k, returns y_k. Real-time safe: noexcept, no allocation, fixed cost.
  double update(double sample) noexcept;

  /// The value update(sample) would return, without changing the state (for implicit schemes:
  /// the value is affine in the sample). Real-time safe.
  double peek(double sample) const noexcept { return bank_.peek(0, sample); }

  double value() const noexcept { return configured() ? bank_.value(0) : 0.0; }
  Status status() const noexcept { return configured() ? bank_.status(0) : Status::not_configured; }
  bool configured() const noexcept { return bank_.configured(); }
  const SoeParams& params() const noexcept { return configured() ? bank_.params(0) : unset_; }

  /// n, the number of exponentials (0 for integer orders or L <= K0).
  std::size_t num_exponentials() const noexcept {
    return configured() ? bank_.num_exponentials(0) : 0;
  }
  /// The fitted sum (order p = q − ⌈q⌉, measured error, ...).
  const ExponentialSum& exponential_sum() const noexcept {
    return configured() ? bank_.exponential_sum(0) : no_sum_;
  }
  /// m = ⌈q⌉: backward differences (m > 0) or running sums (m < 0) applied before the sum.
  int integer_steps() const noexcept { return configured() ? bank_.integer_steps(0) : 0; }

  /// The bound ε_w h^{−p} max|g| Σ_{j=K0}^{k} w_j^{(p)} on |value() − full-memory GL| for the last
  /// step (rounding not included); +∞ past max_history. Real-time safe.
  double error_bound() const noexcept { return bank_.error_bound(0); }

  std::uint64_t steps() const noexcept { return bank_.steps(); }
  std::uint64_t steps_beyond_memory() const noexcept {
    return configured() ? bank_.steps_beyond_memory(0) : 0;
  }
  std::uint64_t non_finite_inputs() const noexcept {
    return configured() ? bank_.non_finite_inputs(0) : 0;
  }

 private:
  SoeBank bank_;
  inline static const SoeParams unset_{};
  inline static const ExponentialSum no_sum_{};
};

}  // namespace robosmc
