#pragma once
/// \file
/// `robosmc differentiate --order N --lipschitz L [--explicit] [--literal] [--gains g0,g1,…]
///  [--initial z1,…] [--step H] < in.csv > out.csv`: applies a Levant differentiator of the
/// library (include/robosmc/estimation/levant_differentiator.hpp) to a sampled signal, so a user
/// can compare it with another toolbox.
///
/// Input: CSV with a header row (two columns, e.g. `t,value`), then one `t,value` row per sample,
/// uniformly spaced (checked against --step, or against the step of the first two samples when
/// --step is absent). Blank lines are skipped. Output: `t,z0,…,zN` with the t column as written;
/// the first row is the initial state (z0 = the first value, z_i from --initial, else 0), each
/// later row one differentiator step with that row's sample (17 significant digits).
/// --gains are the non-recursive λ_0 … λ_N (λ_0 multiplies the sign term; default: the standard
/// table); --explicit selects explicit Euler (default implicit Euler); --literal the literal Euler
/// discretization instead of the exact-on-polynomials one.
/// Exit status 2 with one message on stderr for bad input (naming the line and what is wrong).

#include <iosfwd>
#include <optional>
#include <vector>

namespace robosmc::app {

struct DifferentiateOptions {
  int order = 2;                ///< n [-]
  double lipschitz = 1.0;       ///< L [unit of the value / s^(n+1)]
  bool explicit_euler = false;  ///< explicit instead of implicit Euler
  bool literal = false;         ///< the literal Euler discretization
  std::vector<double> gains;    ///< λ_0 … λ_n; empty = the standard table
  std::vector<double> initial;  ///< z_1 … z_k at the first sample; missing = 0
  std::optional<double> step;   ///< τ [s]; absent = from the input times
};


/// Runs the command on streams; returns the exit status (0, or 2 for bad input / options).
int run_differentiate(const DifferentiateOptions& options, std::istream& in, std::ostream& out,
                      std::ostream& err);

}  // namespace robosmc::app
