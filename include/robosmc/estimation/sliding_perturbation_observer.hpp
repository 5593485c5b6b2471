#pragma once
/// \file
/// The sliding perturbation observer (SPO) of Wang 2020, eq. (16) (Moura, Elmali & Olgac 1997), for
/// one joint, as corrected in ../shared/papers/NOTES.md §1.
///
/// Plant seen by the observer (eqs. (4), (13), (14)): ẍ = η ū + Ψ, with x = x1 the measured joint
/// position, ū the controller's equivalent input and Ψ the lumped perturbation. The observer:
/// \f[
///   \dot{\hat x}_1 = \hat x_2 - g_1\,\mathrm{sat}(\tilde x_1),\quad
///   \dot{\hat x}_2 = \eta\bar u - g_2\,\mathrm{sat}(\tilde x_1) + \hat\Psi,\quad
///   \dot{\hat x}_3 = \eta^2(\bar u + \eta\hat x_2 - \hat x_3),\quad
///   \hat\Psi = \eta(\eta\hat x_2 - \hat x_3),
/// \f]
/// with \f$\tilde x_1 = \hat x_1 - x_1\f$ and sat(x̃) = sign(x̃) for |x̃| ≥ ε0, x̃/ε0 inside the
/// boundary layer. Differentiating Ψ̂ gives \f$\dot{\hat\Psi} = -\eta^2 g_2\,\mathrm{sat}(\tilde
/// x_1)\f$ (ū cancels), so in the coordinates (x̂1, x̂2, Ψ̂) the observer is a chain of integrators
/// driven by sat(x̃1) — the form the exact discretization below uses (x̂3 = η x̂2 − Ψ̂/η).
///
/// Inside the layer the error dynamics are \f$p^3 + (g_1/\varepsilon_0)p^2 + (g_2/\varepsilon_0)p
/// + \eta^2 g_2/\varepsilon_0\f$: stable iff g1/ε0 > η² (Routh; configure() enforces it), and the
/// perturbation estimation error obeys eq. (17),
/// \f[ \frac{\tilde\Psi}{\Psi}(p) = -\frac{p(p + g_2/g_1)}{p^2 + (g_2/g_1)p + (g_2/g_1)\eta^2},
///     \qquad \tilde\Psi = \hat\Psi - \Psi, \f]
/// (in the limit ε0 → 0 of the layer), a high-pass of bandwidth about η² rad/s; g2/g1 = 4η² makes
/// it critically damped.
///
/// **Discretizations** (one sample h, ū held, the new measurement x1(t_k) known at t_k):
/// - `explicit_euler`: x̂ ← x̂ + h f(x̂, x1(t_{k−1}), ū) in the paper's coordinates — what a reader
///   of (16) writes. Inside the layer it is stable iff every pole p of the cubic above has
///   |1 + h p| < 1 (spo_euler_spectral_radius() < 1): at 2 ms that fails for every η ≥ 32
///   whatever g1, g2, ε0, because g1/ε0 > η² puts a pole beyond −η² and h η² > 2.
/// - `exact`: the observer's ODE solved exactly over the sample for the chosen feed of x1 between
///   samples: inside the layer by the matrix exponential of the linear system (augmented with the
///   input's constant and ramp), outside it by the closed-form cubic in time, switching at the
///   instant x̃1 enters the layer (located by bisection). Stable for any h. A (sub)step spent
///   wholly inside the layer is linear in the scaled state z and the inputs ū, v, q (the feed
///   x1(τ0 + σ) = x1(τ0) + v σ + q σ²):
///   \f[ z(r) = \Phi z + \gamma_u \bar u + \gamma_v v + \gamma_q q,\quad \Phi = e^{A r},\quad
///       \gamma_\bullet = \int_0^r e^{A(r-s)} b_\bullet\, p_\bullet(s)\, ds, \f]
///   (p = 1, s, s²), so configure() computes Φ and the γ's once, for r = h/m, from the augmented
///   exponential in quadruple precision (long double where the compiler has no __float128) and
///   rounds them to double; update() then costs one 3×6 product per step.
///   A step that enters the layer part way through (r < h/m) uses the augmented exponential of
///   that r.
/// - feed: `hold` keeps x1(t_{k−1}) over the sample (what a loop that propagates after computing the
///   command has); `linear` interpolates between x1(t_{k−1}) and x1(t_k); `quadratic` is the
///   parabola through x1(t_{k−1}) with the measured velocity ẋ1(t_{k−1}) and through x1(t_k) —
///   the plant's own motion over a sample with ū held and Ψ nearly constant (ẍ = η ū + Ψ), so the
///   observer is not shown the kinks of a piecewise-linear x1 (a train of acceleration impulses
///   at the sample rate that an observer whose bandwidth η² is past Nyquist would "estimate").
/// - `substeps` m splits every sample into m equal parts (x1 fed per `feed` at each part).
///
/// Usage:
/// \code
///   robosmc::SlidingPerturbationObserver spo;
///   robosmc::SpoParams p;  // η = 10, g1 = 1, g2 = 400, ε0 = 1e-3, h = 1 ms
///   if (auto err = spo.configure(p)) { /* err->message */ }
///   spo.reset(x1_0, x2_0);
///   double psi_hat = spo.psi_hat();           // at t0
///   // every sample k >= 1, ū held since t_{k−1}:
///   robosmc::Status st = spo.update(x1_k, ubar_prev);  // st: how the sample went
///   psi_hat = spo.psi_hat();                           // always finite
/// \endcode
///
/// Real-time contract: configure() validates; reset() and update() never allocate, are noexcept
/// and never return a non-finite estimate (a non-finite input or state holds the last finite one).

#include <array>
#include <complex>
#include <cstdint>
#include <string_view>

#include "robosmc/core/error.hpp"
#include "robosmc/core/scalar.hpp"
#include "robosmc/core/status.hpp"

namespace robosmc {

enum class SpoMethod : std::uint8_t { explicit_euler, exact };
enum class SpoFeed : std::uint8_t { hold, linear, quadratic };

std::string_view to_string(SpoMethod m) noexcept;
std::string_view to_string(SpoFeed f) noexcept;

/// Parameters of one joint's SPO (Wang 2020, eq. (16)).
struct SpoParams {
  double eta = 10.0;        ///< η [1/s], > 0 (the paper's η_j; Moura's α3)
  double g1 = 1.0;          ///< g1 [rad/s], > 0
  double g2 = 400.0;        ///< g2 [rad/s²], > 0
  double epsilon0 = 1e-3;   ///< ε0, boundary layer of x̃1 [rad], > 0
  double sample_time = 1e-3;  ///< h [s], > 0
  SpoMethod method = SpoMethod::exact;
  SpoFeed feed = SpoFeed::linear;
  int substeps = 1;         ///< integration steps per sample, in [1, 1000]

  /// Positive finite values, substeps in range, and the layer's stability rule g1/ε0 > η².
  MaybeError validate() const;
};

/// Roots of p³ + (g1/ε0)p² + (g2/ε0)p + η² g2/ε0, the observer's error poles inside the layer.
std::array<std::complex<double>, 3> spo_layer_poles(const SpoParams& p);
/// max |1 + (h/m) p| over those poles: explicit Euler is stable inside the layer iff < 1.
double spo_euler_spectral_radius(const SpoParams& p);
/// |Ψ̃/Ψ|(iω) of eq. (17) (the limit ε0 → 0 with g2/g1 fixed).
double spo_error_gain(const SpoParams& p, double omega);
/// |Ψ̃/Ψ|(iω) of the layer's linear error dynamics before that limit:
/// −p(p² + a p + b)/(p³ + a p² + b p + η² b), a = g1/ε0, b = g2/ε0 (tends to (17) as a → ∞).
double spo_layer_error_gain(const SpoParams& p, double omega);

class SlidingPerturbationObserver {
 public:
  /// Validates and stores the parameters. Not real-time safe (the error message allocates).
  MaybeError configure(const SpoParams& params);

  /// x̂1 = x1, x̂2 = x2, Ψ̂ = psi at t0. Real-time safe.
  void reset(Real x1, Real x2 = 0, Real psi = 0) noexcept;

  /// Advances one sample with ū held since the previous sample; x1 (and, for the quadratic feed,
  /// its velocity x1dot) is the measurement at the new sample. Returns the sample's status (also
  /// kept in status()): ok, outside_layer, input_not_finite (the state is not advanced),
  /// output_not_finite (the integration blew up: the last finite state is held) or
  /// not_configured. Ψ̂ at the new sample is psi_hat(). Real-time safe: noexcept, no allocation.
  /// (The update() shape shared by the estimators: levant_differentiator.hpp.)
  [[nodiscard]] Status update(Real x1, Real ubar, Real x1dot = 0) noexcept;

  Real psi_hat() const noexcept { return psi_; }
  Real x1_hat() const noexcept { return x1h_; }
  Real x2_hat() const noexcept { return x2h_; }
  Real x3_hat() const noexcept { return eta_ * x2h_ - psi_ / eta_; }
  /// x̃1 = x̂1 − x1 at the last sample.
  Real x1_error() const noexcept { return x1h_ - x1_last_; }
  Status status() const noexcept { return status_; }
  const SpoParams& params() const noexcept { return params_; }
  bool configured() const noexcept { return configured_; }
  std::uint64_t samples_outside_layer() const noexcept { return outside_; }
  std::uint64_t non_finite_events() const noexcept { return non_finite_; }

 private:
  Real sat(Real e) const noexcept;
  // x1 over the sample: x1a + slope τ + curvature τ², τ from the previous sample
  struct Feed {
    Real x1a, slope, curvature;
  };
  void euler_step(Real dt, Real x1, Real ubar) noexcept;
  // exact solution over [tau0, tau0 + r] of the sample
  void exact_step(Real tau0, Real r, const Feed& feed, Real ubar) noexcept;
  void layer_step(Real tau0, Real r, const Feed& feed, Real ubar) noexcept;

  // the layer step over a whole (sub)step r = h/m: z(r) = Φ z + γ_u ū + γ_v v + γ_q q
  MaybeError configure_layer_step();
  Real phi_[3][3] = {};  // computed in quadruple precision, rounded once
  Real gamma_u_[3] = {}, gamma_v_[3] = {}, gamma_q_[3] = {};
  Real step_ = 0;  // h/m [s]
  Real eta_ = 0, g1_ = 0, g2_ = 0, epsilon0_ = 0, h_ = 0;  // params_ in Real

  SpoParams params_{};
  bool configured_ = false;
  Real x1h_ = 0, x2h_ = 0, x3h_ = 0, psi_ = 0;  // x3h_ only for explicit Euler
  Real x1_last_ = 0, v_last_ = 0;
  Status status_ = Status::not_configured;
  std::uint64_t outside_ = 0;
  std::uint64_t non_finite_ = 0;
};

}  // namespace robosmc
