#pragma once
/// \file
/// The sum of exponentials behind the fast full-memory GL operator, and the operator's parameters
/// (the maths: soe_operator.hpp; one operator: SoeOperator; several channels at once: SoeBank).

#include <cstddef>
#include <vector>

#include "robosmc/core/error.hpp"

namespace robosmc {

/// ŵ_j = Σ_i c_i e^{−s_i j}, an approximation of the GL weights w_j^{(p)}, p ∈ (−1, 0), for
/// K0 ≤ j ≤ L with relative error max_relative_error (SoeOperator fits it to tolerance / 4).
struct ExponentialSum {
  double order = 0.0;                ///< p [-]
  std::size_t exact_terms = 0;       ///< K0 [samples]
  std::size_t max_history = 0;       ///< L [samples]
  std::vector<double> exponents;     ///< s_i [1/sample], ascending
  std::vector<double> coefficients;  ///< c_i [-], all > 0
  double step = 0.0;                 ///< the trapezoidal step Δu in ln s that met the tolerance
  double max_relative_error = 0.0;   ///< measured max |ŵ_j − w_j| / w_j over K0 ≤ j ≤ L
};

/// Builds the exponential sum for order p ∈ (−1, 0) with max relative error <= tolerance over
/// exact_terms <= j <= max_history (see the file comment). Not real-time safe (allocates; a few
/// ms). Errors name the argument and the rule; also if the tolerance cannot be met.
MaybeError fit_exponential_sum(double order, double tolerance, std::size_t exact_terms,
                               std::size_t max_history, ExponentialSum& out);

/// Parameters of a SoeOperator.
struct SoeParams {
  double order = 0.5;                   ///< q [-]; |q| <= 10
  double sample_time = 2e-3;            ///< h [s], > 0
  double tolerance = 1e-6;              ///< relative error target [-], in [1e-11, 0.1]: the tail
                                        ///< weights are fitted to tolerance / 4 (relative)
  std::size_t max_history = 1'000'000;  ///< L: the bound holds up to L samples since reset
  std::size_t exact_terms = 8;          ///< K0: weights applied exactly, in [1, 4096]
  bool caputo = false;                  ///< subtract the initial value (Property 2); q > 0

  MaybeError validate() const;
};

}  // namespace robosmc
