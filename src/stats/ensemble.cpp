#include "robosmc/stats/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace robosmc::stats {
namespace {

// a total order on finite doubles (−0 before +0), so a sorted copy is the same bits whatever
// the input order and whatever the standard library's sort; a function object, so std::sort
// inlines it (through a function pointer, sorting the bootstrap's means took most of its time)
constexpr auto total_less = [](double a, double b) {
  if (a < b) return true;
  if (b < a) return false;
  return std::signbit(a) && !std::signbit(b);
};

std::vector<double> sorted_copy(std::span<const double> values) {
  std::vector<double> out(values.begin(), values.end());
  std::sort(out.begin(), out.end(), total_less);
  return out;
}

// the high and low 64-bit words of a·b (GCC's and Clang's 128-bit integer: one multiply, where
// four 32-bit ones cost the bootstrap half its time)
void multiply_64x64(std::uint64_t a, std::uint64_t b, std::uint64_t& high, std::uint64_t& low) {
  __extension__ using u128 = unsigned __int128;
  const u128 product = static_cast<u128>(a) * b;
  high = static_cast<std::uint64_t>(product >> 64);
  low = static_cast<std::uint64_t>(product);
}

// an index uniform in [0, n), n >= 1: Lemire's multiply-shift with rejection (Lemire 2019,
// "Fast random integer generation in an interval", algorithm 5)
std::uint64_t draw_index(std::mt19937_64& rng, std::uint64_t n) {
  std::uint64_t high = 0, low = 0;
  multiply_64x64(rng(), n, high, low);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (low < threshold) multiply_64x64(rng(), n, high, low);
  }
  return high;
}

double sum_in_order(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum;
}

bool options_valid(const BootstrapOptions& options) {
  return !options.validate();
}

// The bootstrap of several columns at once, each already sorted by total_less and all of the
// same length m (every caller sorts first). The resample indices depend only on the seed and m,
// so one draw serves every column: each column's interval has the bits a bootstrap of it alone
// would give, at a fraction of the cost (the draws, not the sums, dominate).
std::vector<Interval> bootstrap_sorted(std::span<const std::span<const double>> sorted,
                                       const BootstrapOptions& options) {
  std::vector<Interval> out(sorted.size());
  if (sorted.empty() || sorted[0].empty() || !options_valid(options)) return out;
  const std::size_t m = sorted[0].size(), k = sorted.size();
  if (m == 1) {
    for (std::size_t c = 0; c < k; ++c) out[c] = {sorted[c][0], sorted[c][0]};
    return out;
  }

  // B resample means per column, each a sum in draw order
  const std::size_t resamples = static_cast<std::size_t>(options.resamples);
  std::mt19937_64 rng(options.seed);
  std::vector<double> means(k * resamples), sums(k);
  for (std::size_t b = 0; b < resamples; ++b) {
    std::fill(sums.begin(), sums.end(), 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t index = draw_index(rng, m);
      for (std::size_t c = 0; c < k; ++c) sums[c] += sorted[c][index];
    }
    for (std::size_t c = 0; c < k; ++c) means[c * resamples + b] = sums[c] / static_cast<double>(m);
  }

  // the percentile interval of each column's means
  const double tail = (1.0 - options.level) / 2.0 * 100.0;
  for (std::size_t c = 0; c < k; ++c) {
    const std::span<double> mine(means.data() + c * resamples, resamples);
    std::sort(mine.begin(), mine.end(), total_less);
    out[c] = {percentile_sorted(mine, tail), percentile_sorted(mine, 100.0 - tail)};
  }
  return out;
}

Interval bootstrap_sorted(std::span<const double> sorted, const BootstrapOptions& options) {
  const std::span<const double> one[] = {sorted};
  return bootstrap_sorted(one, options)[0];
}

// Everything of a Summary but its interval, from the finite values sorted by total_less.
Summary summary_of_sorted(std::span<const double> x, std::size_t count) {
  Summary s;
  s.count = count;
  s.finite = x.size();
  if (x.empty()) return s;

  // moments, summed in sorted order
  const double m = static_cast<double>(x.size());
  s.mean = sum_in_order(x) / m;
  if (x.size() >= 2) {
    double squares = 0.0;
    for (double v : x) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / (m - 1.0));
  }

  // order statistics
  s.min = x.front();
  s.max = x.back();
  s.median = percentile_sorted(x, 50.0);
  s.p05 = percentile_sorted(x, 5.0);
  s.p95 = percentile_sorted(x, 95.0);
  return s;
}

std::vector<double> sorted_finite(std::span<const double> values) {
  std::vector<double> x;
  x.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) x.push_back(v);
  std::sort(x.begin(), x.end(), total_less);
  return x;
}

// Φ⁻¹(p) for p in (0, 1): Acklam's rational approximation (relative error 1.15e-9) refined by
// one Halley step on Φ(x) − p with Φ from std::erfc, which brings it to double precision
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double p_low = 0.02425;
  double x = 0.0;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - p_low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // one Halley step
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * 3.14159265358979323846) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

// ---- formatting --------------------------------------------------------------------------------

// the decimal exponent printf gives v > 0 with `digits` significant digits ("%.{digits-1}e")
int printed_exponent(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*e", digits - 1, v);
  const char* e = text;
  while (*e != '\0' && *e != 'e') ++e;
  return *e == 'e' ? std::atoi(e + 1) : 0;
}

// v with `decimals` digits after the point; "-0.00" written as "0.00"
std::string fixed(double v, int decimals) {
  // sized by a first call: a huge mean with a tiny interval can need hundreds of decimals
  std::string s(static_cast<std::size_t>(std::snprintf(nullptr, 0, "%.*f", decimals, v)), '\0');
  std::snprintf(s.data(), s.size() + 1, "%.*f", decimals, v);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

// 10^k, exact for |k| <= 22
double power_of_ten(int k) {
  return std::pow(10.0, static_cast<double>(k));
}

// x / 10^k with one rounding for |k| <= 22
double scale_down(double x, int k) {
  return k >= 0 ? x / power_of_ten(k) : x * power_of_ten(-k);
}

std::string estimate_text(const std::string& m, const std::string& lo, const std::string& hi) {
  return m + " [" + lo + ", " + hi + "]";
}

}  // namespace

Interval wilson_interval(double x, double n, double level) {
  if (!(n > 0.0) || !(x >= 0.0) || x > n) return {};
  if (!(level > 0.0 && level < 1.0)) return {};
  const double z = normal_quantile((1.0 + level) / 2.0), z2 = z * z;
  const double p = x / n, denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // the ends are exact at 0 and n successes; round-off elsewhere kept inside [0, 1]
  const double low = x == 0.0 ? 0.0 : std::clamp(center - half, 0.0, 1.0);
  const double high = x == n ? 1.0 : std::clamp(center + half, 0.0, 1.0);
  return {low, high};
}


double percentile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty() || !(p >= 0.0 && p <= 100.0)) return kNaN;
  // type 7: h = (n − 1) p / 100, between the order statistics floor(h) and floor(h) + 1
  const double h = static_cast<double>(sorted.size() - 1) * (p / 100.0);
  const double below = std::floor(h);
  const std::size_t i = static_cast<std::size_t>(below);
  if (i + 1 >= sorted.size()) return sorted.back();
  const double t = h - below, a = sorted[i], b = sorted[i + 1];
  // numpy's lerp: from the nearer end
  return t < 0.5 ? a + (b - a) * t : b - (b - a) * (1.0 - t);
}

MaybeError BootstrapOptions::validate() const {
  return first_error(
      require_in("resamples", static_cast<double>(resamples), 100.0, 1e6, false, false),
      require_in("level", level, 0.0, 1.0, true, true));
}

Summary summarize(std::span<const double> values, const BootstrapOptions& options) {
  const std::vector<double> x = sorted_finite(values);
  Summary s = summary_of_sorted(x, values.size());
  if (!x.empty()) s.mean_ci = bootstrap_sorted(x, options);
  return s;
}

std::vector<Summary> summarize_each(std::span<const std::span<const double>> columns,
                                    const BootstrapOptions& options) {
  std::vector<std::vector<double>> sorted;
  std::vector<Summary> out;
  sorted.reserve(columns.size());
  out.reserve(columns.size());
  for (std::span<const double> column : columns) {
    sorted.push_back(sorted_finite(column));
    out.push_back(summary_of_sorted(sorted.back(), column.size()));
  }
  // one bootstrap per number of finite values, shared by the columns that have it
  std::vector<bool> done(columns.size(), false);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (done[c] || sorted[c].empty()) continue;
    std::vector<std::size_t> same;
    std::vector<std::span<const double>> group;
    for (std::size_t d = c; d < columns.size(); ++d)
      if (!done[d] && sorted[d].size() == sorted[c].size()) {
        done[d] = true;
        same.push_back(d);
        group.emplace_back(sorted[d]);
      }
    const std::vector<Interval> cis = bootstrap_sorted(group, options);
    for (std::size_t g = 0; g < same.size(); ++g) out[same[g]].mean_ci = cis[g];
  }
  return out;
}

Interval bootstrap_mean_ci(std::span<const double> finite_values, const BootstrapOptions& options) {
  for (double v : finite_values)
    if (!std::isfinite(v)) return {};
  return bootstrap_sorted(sorted_copy(finite_values), options);
}

Proportion wilson(std::size_t successes, std::size_t trials, double level) {
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0 || successes > trials) return p;
  const double n = static_cast<double>(trials), x = static_cast<double>(successes);
  p.share = x / n;
  p.ci = wilson_interval(x, n, level);
  return p;
}

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b,
                                bool lower_is_better, const BootstrapOptions& options) {
  PairedComparison c;
  const std::size_t common = std::min(a.size(), b.size());
  c.unpaired = std::max(a.size(), b.size()) - common;

  // count the pairs, collect their differences
  std::vector<double> differences;
  differences.reserve(common);
  for (std::size_t i = 0; i < common; ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) {
      ++c.unpaired;
      continue;
    }
    ++c.pairs;
    if (a[i] == b[i])
      ++c.ties;
    else if ((a[i] < b[i]) == lower_is_better)
      ++c.a_better;
    else
      ++c.b_better;
    differences.push_back(a[i] - b[i]);
  }

  // A's share of wins, a tie half a win
  c.a_wins.successes = c.a_better;
  c.a_wins.trials = c.pairs;
  if (c.pairs > 0) {
    const double n = static_cast<double>(c.pairs);
    const double wins = static_cast<double>(c.a_better) + 0.5 * static_cast<double>(c.ties);
    c.a_wins.share = wins / n;
    c.a_wins.ci = options_valid(options) ? wilson_interval(wins, n, options.level) : Interval{};
  }

  // a − b may overflow for huge values: bootstrap_mean_ci then gives NaN, never a false CI
  c.mean_difference_ci = bootstrap_mean_ci(differences, options);
  return c;
}

std::string format_estimate(double mean, Interval ci) {
  if (!std::isfinite(mean) || !std::isfinite(ci.low) || !std::isfinite(ci.high)) return "nan";
  const double w = std::abs(ci.high - ci.low) / 2.0;
  if (w == 0.0) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g", mean);
    return text;
  }

  // the last digit printed is at q = 10^(e−1), e the exponent of w to two significant digits
  const int e = printed_exponent(w, 2);
  const double big = std::max({std::abs(mean), std::abs(ci.low), std::abs(ci.high)});

  if (big >= 1e-3 && big < 1e5) {
    if (e <= 1) {
      const int decimals = 1 - e;
      return estimate_text(fixed(mean, decimals), fixed(ci.low, decimals),
                           fixed(ci.high, decimals));
    }
    // q > 1: rounded to q, printed as integers
    const double q = power_of_ten(e - 1);
    auto rounded = [q](double v) { return fixed(std::round(v / q) * q, 0); };
    return estimate_text(rounded(mean), rounded(ci.low), rounded(ci.high));
  }

  // scientific with a shared exponent: E of `big` once rounded at q (9.996e-04 may
  // become 1.000e-03)
  int exponent = printed_exponent(big, 17);
  int decimals = std::max(0, exponent - e + 1);
  const std::string big_mantissa = fixed(scale_down(big, exponent), decimals);
  if (big_mantissa.find('.') == 2 || (decimals == 0 && big_mantissa.size() == 2)) {
    ++exponent;
    decimals = std::max(0, exponent - e + 1);
  }
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "e%+03d", exponent);
  auto mantissa = [&](double v) { return fixed(scale_down(v, exponent), decimals) + suffix; };
  return estimate_text(mantissa(mean), mantissa(ci.low), mantissa(ci.high));
}

std::string format_share(const Proportion& proportion) {
  const double share = proportion.share * 100.0;
  const double low = proportion.ci.low * 100.0, high = proportion.ci.high * 100.0;
  if (!std::isfinite(share) || !std::isfinite(low) || !std::isfinite(high)) return "nan";
  const double w = std::abs(high - low) / 2.0;
  const int decimals = w > 0.0 ? std::max(0, -printed_exponent(w, 1)) : 0;
  return fixed(share, decimals) + " % [" + fixed(low, decimals) + ", " + fixed(high, decimals) +
         "]";
}

}  // namespace robosmc::stats
