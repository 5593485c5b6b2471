#pragma once
/// \file
/// The composite operator D¹ D^{−α} D¹ of Wang 2020's control law (eq. (27), the term
/// −D¹ D^{−α} D¹ (λ1 sig(e)^{r1})), as one operator of order 2 − α, and the chain of three
/// operators for comparison.
///
/// With zero history before t0 the GL weights compose exactly: (1 − z)(1 − z)^{−α}(1 − z) =
/// (1 − z)^{2−α}, so one GL operator of order 2 − α equals the full-memory chain D¹ ∘ D^{−α} ∘ D¹
/// (to rounding), and with α = 1 both are D¹ = (f_k − f_{k−1})/h. The chain of three *truncated*
/// operators is not: the 50-term D^{−1} is a moving sum h Σ_{j<50}, so at α = 1 the 50-term chain
/// gives (f_k − f_{k−1} − f_{k−50} + f_{k−51})/h — D¹ minus D¹ delayed by 0.1 s at h = 2 ms
/// (tests/fractional/composite_test.cpp). Use the single operator.
///
/// Cost: one operator (composite_gl_params / composite_soe_params) versus three (GlChain).

#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_operator.hpp"

namespace robosmc {

/// Parameters of one GL operator of order 2 − α computing D¹ D^{−α} D¹.
GlParams composite_gl_params(double alpha, double sample_time, GlMemory memory);

/// Parameters of one fast operator of order 2 − α computing D¹ D^{−α} D¹.
SoeParams composite_soe_params(double alpha, double sample_time, double tolerance,
                               std::size_t max_history);

/// The chain D¹ ∘ D^{−α} ∘ D¹ of three GL operators with the same memory (for comparison with the
/// single order-(2 − α) operator). Real-time contract as GrunwaldLetnikov.
class GlChain {
 public:
  /// Configures D¹, D^{−α} and D¹, each with `memory`. Not real-time safe.
  MaybeError configure(double alpha, double sample_time, GlMemory memory);
  void reset(Real initial_value = 0) noexcept;  ///< real-time safe
  /// D¹(D^{−α}(D¹ f))_k. Real-time safe. The status is the worst of the three operators'.
  Real update(Real sample) noexcept;
  Real value() const noexcept { return value_; }
  Status status() const noexcept { return status_; }

 private:
  GrunwaldLetnikov first_, middle_, last_;
  Real value_ = 0;
  Status status_ = Status::not_configured;
};

}  // namespace robosmc
