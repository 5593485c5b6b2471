#pragma once
/// \file
/// The statistics of an ensemble of runs: one scenario run many times (seeds, perturbations)
/// gives one value per run of a metric; these functions state them as a distribution with a
/// confidence interval, compare two controllers draw by draw, and print only the digits the
/// ensemble supports. Pure functions of their arguments: no files, no threads, no global state.
///
/// Definitions. Of the n values given, the statistics use the finite ones x_1..x_m (NaN and
/// ±inf are counted, never averaged: a diverged run is visible as `count − finite`). With
/// x_(1) <= .. <= x_(m) sorted:
/// \f[ \bar x = \tfrac1m \textstyle\sum_i x_i,\quad
///     s = \sqrt{\tfrac{1}{m-1}\textstyle\sum_i (x_i - \bar x)^2}, \f]
/// the percentile P(p) is Hyndman–Fan type 7 (numpy.percentile's default, R's quantile type 7):
/// \f[ h = (m-1)\,p/100,\quad P(p) = x_{(\lfloor h\rfloor+1)}
///     + (h - \lfloor h\rfloor)\,(x_{(\lfloor h\rfloor+2)} - x_{(\lfloor h\rfloor+1)}), \f]
/// and the bootstrap CI of the mean at level L is the percentile bootstrap: B resamples of m
/// values drawn with replacement, their means sorted, the CI [P((1−L)/2·100), P((1+L)/2·100)]
/// of those B means by the same type-7 rule.
///
/// Determinism. Every number is a function of the multiset of finite values and the options:
/// the values are sorted first (−0 before +0), every sum runs in that sorted order, and the
/// bootstrap draws its indices from std::mt19937_64 (whose output the C++ standard fixes)
/// seeded with `seed`, by Lemire's multiply-shift with rejection written out here (never
/// std::uniform_int_distribution, which differs between standard libraries). So the same values
/// in any order give the same bits on every standard library and at any thread count.
///
/// Cost: bootstrap_mean_ci is O(B m) draws plus an O(m log m + B log B) sort (m = 10^4 values,
/// B = 2000: 2·10^7 draws, a fraction of a second). Not real-time safe: every function here
/// allocates.
///
/// Usage (a campaign's metric over its seeds, and controller A against B on the same draws):
/// \code
///   namespace st = robosmc::stats;
///   st::BootstrapOptions opt{.resamples = 2000, .level = 0.95, .seed = 1};
///   if (auto err = opt.validate()) { /* report err->message */ }
///   st::Summary s = st::summarize(mae_per_seed, opt);
///   std::string line = st::format_estimate(s.mean, s.mean_ci);    // "5.83e-05
///   [5.64e-05, 6.02e-05]" st::PairedComparison c = st::compare_paired(mae_a, mae_b,
///   /*lower_is_better=*/true, opt); std::string wins = st::format_share(c.a_wins); // "83 % [75,
///   89]"
/// \endcode

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "robosmc/core/error.hpp"

namespace robosmc::stats {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A closed interval [low, high] in the units of the values it bounds; both NaN when there is
/// none (no finite values, invalid options).
struct Interval {
  double low = kNaN;   ///< lower end, in the units of the values
  double high = kNaN;  ///< upper end, in the units of the values
};

/// The Hyndman–Fan type-7 percentile (linear interpolation between order statistics, what
/// numpy.percentile does by default) of `sorted`, which must be finite and sorted ascending;
/// p [%] in [0, 100]. P(0) is the minimum, P(100) the maximum, P(50) the median. Returns NaN for
/// an empty span or p outside [0, 100] (or NaN). With h = (n − 1)·(p/100), t = h − ⌊h⌋ and
/// a, b the order statistics at ⌊h⌋ and ⌊h⌋ + 1 (0-based), it interpolates from the nearer end
/// as numpy's _lerp does: a + (b − a) t for t < 0.5, b − (b − a)(1 − t) otherwise.
double percentile_sorted(std::span<const double> sorted, double p);

/// The bootstrap's settings, shared by summarize, bootstrap_mean_ci and compare_paired.
struct BootstrapOptions {
  int resamples = 2000;    ///< B, resamples drawn with replacement, in [100, 10^6]
  double level = 0.95;     ///< L, confidence level of every interval, in (0, 1)
  std::uint64_t seed = 1;  ///< seed of the std::mt19937_64 drawing the resample indices

  /// Checks the ranges above; the message names the value and the rule, e.g.
  /// "resamples = 50 must be in [100, 1000000]". The functions taking options assume valid ones:
  /// given invalid options they return NaN intervals (the other statistics are still computed),
  /// and never clamp a value silently.
  MaybeError validate() const;
};

/// The distribution of one metric over an ensemble of runs. Every statistic is over the finite
/// values only, in the units of the values; NaN when finite == 0 (sd: when finite < 2).
struct Summary {
  std::size_t count = 0;   ///< values given
  std::size_t finite = 0;  ///< of which finite (the statistics are over these)
  double mean = kNaN;      ///< arithmetic mean x̄
  double sd = kNaN;        ///< sample standard deviation s (divisor finite − 1)
  double median = kNaN;    ///< P(50), type 7
  double p05 = kNaN;       ///< P(5), type 7
  double p95 = kNaN;       ///< P(95), type 7
  double min = kNaN;       ///< smallest finite value
  double max = kNaN;       ///< largest finite value
  /// percentile-bootstrap CI of the mean at options.level ([x̄, x̄] when finite == 1: one value
  /// has no spread to resample; NaN for invalid options)
  Interval mean_ci;
};

/// The Summary of `values` (any of them may be non-finite: those are counted, not used).
Summary summarize(std::span<const double> values, const BootstrapOptions& options = {});

/// summarize() of each column, the same numbers bit for bit, in less time: columns with the
/// same number of finite values share their bootstrap's draws (which depend only on the seed and
/// that number), so k such columns cost one set of draws instead of k.
std::vector<Summary> summarize_each(std::span<const std::span<const double>> columns,
                                    const BootstrapOptions& options = {});

/// The percentile-bootstrap CI of the mean of `finite_values` (definition in the file comment).
/// NaN interval when there are no values, when any value is not finite, or for invalid options.
Interval bootstrap_mean_ci(std::span<const double> finite_values,
                           const BootstrapOptions& options = {});

/// A share of trials with its CI: share = successes / trials (dimensionless, in [0, 1]).
struct Proportion {
  std::size_t successes = 0;  ///< trials that succeeded (whole ones: see PairedComparison)
  std::size_t trials = 0;     ///< trials counted
  double share = kNaN;        ///< in [0, 1]; NaN when trials == 0
  Interval ci;                ///< Wilson score interval, within [0, 1]; NaN when trials == 0
};

/// The Wilson score interval of `successes` out of `trials` at confidence `level` in (0, 1):
/// with p̂ = successes/trials, n = trials and z = Φ⁻¹((1 + level)/2),
/// \f[ \frac{\hat p + \frac{z^2}{2n} \pm z\sqrt{\frac{\hat p(1-\hat p)}{n}
///     + \frac{z^2}{4n^2}}}{1 + \frac{z^2}{n}} \f]
/// (Wilson 1927; e.g. 0/10 → [0, 0.2775], 5/10 → [0.2366, 0.7634] at 95 %). The ends are
/// exactly 0 when successes == 0 and exactly 1 when successes == trials. trials == 0 or
/// successes > trials gives a NaN share and interval; a level outside (0, 1) a NaN interval.
Proportion wilson(std::size_t successes, std::size_t trials, double level = 0.95);

/// The same interval for a count that may be fractional (x successes of n trials, 0 <= x <= n,
/// n > 0; e.g. ties counted as half a win); NaN otherwise.
Interval wilson_interval(double successes, double trials, double level = 0.95);

/// Two controllers (or settings) A and B on the same draws, compared by index: a[i] and b[i] come
/// from the same draw. A pair where either value is not finite is not compared but counted in
/// `unpaired`, as is every index past the end of the shorter span.
struct PairedComparison {
  std::size_t pairs = 0;     ///< indices where both a[i] and b[i] are finite
  std::size_t a_better = 0;  ///< pairs where a[i] is better than b[i] (strictly)
  std::size_t ties = 0;      ///< pairs where a[i] == b[i]
  std::size_t b_better = 0;  ///< pairs where b[i] is better than a[i] (strictly)
  std::size_t unpaired = 0;  ///< indices not compared (a non-finite value, or a length mismatch)
  /// The share of pairs where A is better, a tie counting as half a win:
  /// share = (a_better + ties/2) / pairs, its CI the Wilson interval of that (possibly
  /// half-integer) count over `pairs` at options.level. successes = a_better and trials = pairs,
  /// so with ties share ≠ successes/trials.
  Proportion a_wins;
  /// percentile-bootstrap CI of mean(a[i] − b[i]) over the pairs, in the units of the values
  /// (whichever is better: the sign is a − b)
  Interval mean_difference_ci;
};

/// Compares `a` with `b` pair by pair; `lower_is_better` says which direction wins (true for
/// errors and energies, false for margins).
PairedComparison compare_paired(std::span<const double> a, std::span<const double> b,
                                bool lower_is_better = true, const BootstrapOptions& options = {});

/// "m [lo, hi]" printed with only the digits the interval supports. The rules, in order:
///  1. any of mean, ci.low, ci.high not finite → "nan";
///  2. w = |ci.high − ci.low| / 2; w == 0 → the mean alone, printf "%.6g" (e.g. "3.5");
///  3. the last printed digit is the one of w's second significant digit: with e the decimal
///     exponent of w rounded to two significant digits (as printf "%.1e" writes it), every
///     number is rounded to the place q = 10^(e−1);
///  4. with M = max(|mean|, |ci.low|, |ci.high|): when 1e-3 <= M < 1e5, fixed notation with
///     max(0, 1 − e) decimals for all three (printf "%.*f" rounding), or, when q > 1, each
///     rounded to a multiple of q (half away from zero) and printed as an integer
///     ("0.500 [0.490, 0.510]", "83.2 [76.9, 89.5]", "12350 [12120, 12580]");
///  5. otherwise scientific notation with one exponent E shared by the three: E is the decimal
///     exponent of M rounded to the place q, each number is printed as its mantissa x / 10^E with
///     max(0, E − e + 1) decimals followed by "e" and E with a sign and at least two digits
///     ("1.234e-04 [1.190e-04, 1.270e-04]", "1.23457e+07 [1.23437e+07, 1.23477e+07]",
///     "1.00e-04 [0.90e-04, 1.10e-04]");
///  6. a number that rounds to zero prints without a minus sign ("0.00", not "-0.00").
std::string format_estimate(double mean, Interval ci);

/// "83 % [75, 89]": the share and its CI in percent. Rules:
///  1. share, ci.low or ci.high not finite → "nan";
///  2. the decimals are those of the first significant digit of the CI's half-width
///     w = |ci.high − ci.low| / 2 · 100 (%), with e the exponent of w rounded to one significant
///     digit (printf "%.0e"): max(0, −e) decimals, so never fewer digits than whole percents
///     (w = 7 → "83 % [75, 89]", w = 0.3 → "50.0 % [49.7, 50.3]"); w == 0 → whole percents;
///  3. the share is followed by " %", the CI's ends are printed without it.
std::string format_share(const Proportion& proportion);

}  // namespace robosmc::stats
