#include "robosmc/stats/ensemble.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "support/tolerance.hpp"

namespace robosmc::stats {
namespace {

using test::near;
using test::Tolerance;

constexpr double kInf = std::numeric_limits<double>::infinity();

// N(mu, sigma²) samples that are the same on every standard library: Box–Muller on uniforms made
// from mt19937_64's bits (std::normal_distribution is implementation-defined)
std::vector<double> normal_sample(std::mt19937_64& rng, std::size_t n, double mu = 0.0,
                                  double sigma = 1.0) {
  const double two_pi = 6.283185307179586;
  auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  std::vector<double> x;
  x.reserve(n);
  while (x.size() < n) {
    const double r = std::sqrt(-2.0 * std::log(uniform())), angle = two_pi * uniform();
    x.push_back(mu + sigma * r * std::cos(angle));
    if (x.size() < n) x.push_back(mu + sigma * r * std::sin(angle));
  }
  return x;
}

bool same_bits(const Interval& a, const Interval& b) {
  return std::memcmp(&a.low, &b.low, sizeof(double)) == 0 &&
         std::memcmp(&a.high, &b.high, sizeof(double)) == 0;
}

// ---- percentiles -------------------------------------------------------------------------------

TEST(Percentile, Type7ByHand) {
  // type 7: h = (n − 1) p/100, P = x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]) (0-based), what
  // numpy.percentile(x, p) returns. x = {1, 2, 3, 4}, n − 1 = 3:
  //   p = 50: h = 1.5  → 2 + 0.5·1  = 2.5      p = 25: h = 0.75 → 1 + 0.75·1 = 1.75
  //   p = 5:  h = 0.15 → 1 + 0.15·1 = 1.15     p = 95: h = 2.85 → 3 + 0.85·1 = 3.85
  //   p = 0 → 1 (min), p = 100 → 4 (max)
  const std::vector<double> x{1, 2, 3, 4};
  const Tolerance tol{1e-14, 1e-14};
  EXPECT_EQ(percentile_sorted(x, 50), 2.5);
  EXPECT_EQ(percentile_sorted(x, 25), 1.75);
  EXPECT_TRUE(near(percentile_sorted(x, 5), 1.15, tol));
  EXPECT_TRUE(near(percentile_sorted(x, 95), 3.85, tol));
  EXPECT_EQ(percentile_sorted(x, 0), 1.0);
  EXPECT_EQ(percentile_sorted(x, 100), 4.0);

  // unequal gaps, y = {10, 20, 40, 80, 160}, n − 1 = 4:
  //   p = 10:   h = 0.4 → 10 + 0.4·10 = 14     p = 90: h = 3.6 → 80 + 0.6·80 = 128
  //   p = 62.5: h = 2.5 → 40 + 0.5·40 = 60     p = 50: h = 2 → 40 (an order statistic)
  const std::vector<double> y{10, 20, 40, 80, 160};
  EXPECT_TRUE(near(percentile_sorted(y, 10), 14.0, tol));
  EXPECT_TRUE(near(percentile_sorted(y, 90), 128.0, tol));
  EXPECT_EQ(percentile_sorted(y, 62.5), 60.0);
  EXPECT_EQ(percentile_sorted(y, 50), 40.0);

  // negative values and a repeated one, z = {−3, −1, −1, 2}, n − 1 = 3:
  //   p = 20: h = 0.6 → −3 + 0.6·2 = −1.8      p = 50: h = 1.5 → −1 + 0.5·0 = −1
  //   p = 80: h = 2.4 → −1 + 0.4·3 = 0.2
  const std::vector<double> z{-3, -1, -1, 2};
  EXPECT_TRUE(near(percentile_sorted(z, 20), -1.8, tol));
  EXPECT_EQ(percentile_sorted(z, 50), -1.0);
  EXPECT_TRUE(near(percentile_sorted(z, 80), 0.2, tol));
}

TEST(Percentile, EdgesAndBadArguments) {
  const std::vector<double> one{7.0};
  for (double p : {0.0, 5.0, 50.0, 100.0}) EXPECT_EQ(percentile_sorted(one, p), 7.0);
  EXPECT_TRUE(std::isnan(percentile_sorted({}, 50)));
  const std::vector<double> x{1, 2};
  EXPECT_TRUE(std::isnan(percentile_sorted(x, -1)));
  EXPECT_TRUE(std::isnan(percentile_sorted(x, 100.5)));
  EXPECT_TRUE(std::isnan(percentile_sorted(x, std::nan(""))));
  // monotone in p and within [min, max] on a dense grid
  const std::vector<double> w{-1e-3, 0.0, 0.25, 3.0, 3.0, 1e4};
  double last = -kInf;
  for (int k = 0; k <= 1000; ++k) {
    const double v = percentile_sorted(w, k / 10.0);
    EXPECT_GE(v, last);
    EXPECT_GE(v, w.front());
    EXPECT_LE(v, w.back());
    last = v;
  }
}

// ---- summaries ---------------------------------------------------------------------------------

TEST(Summarize, MomentsOfAKnownSet) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, Σ(x − 5)² = 9+1+1+1+0+0+4+16 = 32, s = √(32/7)
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = summarize(x);
  EXPECT_EQ(s.count, 8u);
  EXPECT_EQ(s.finite, 8u);
  EXPECT_EQ(s.mean, 5.0);
  EXPECT_TRUE(near(s.sd, std::sqrt(32.0 / 7.0), {1e-15, 1e-15}));
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  EXPECT_EQ(s.median, 4.5);                   // h = 3.5: 4 + 0.5·1
  EXPECT_TRUE(near(s.p05, 2.7, {1e-14, 0}));  // h = 0.35: 2 + 0.35·2
  EXPECT_TRUE(near(s.p95, 8.3, {1e-14, 0}));  // h = 6.65: 7 + 0.65·2
  EXPECT_LE(s.mean_ci.low, s.mean);
  EXPECT_GE(s.mean_ci.high, s.mean);
}

TEST(Summarize, NonFiniteValuesAreCountedNotUsed) {
  const double nan = std::nan("");
  const std::vector<double> x{1, nan, 2, kInf, 3, -kInf};
  const Summary s = summarize(x);
  EXPECT_EQ(s.count, 6u);
  EXPECT_EQ(s.finite, 3u);
  EXPECT_EQ(s.mean, 2.0);
  EXPECT_EQ(s.sd, 1.0);
  EXPECT_EQ(s.median, 2.0);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 3.0);
  // the same statistics as the finite values alone, bit for bit
  const std::vector<double> finite{1, 2, 3};
  EXPECT_TRUE(same_bits(s.mean_ci, summarize(finite).mean_ci));

  const std::vector<double> none{nan, kInf};
  const Summary empty = summarize(none);
  EXPECT_EQ(empty.count, 2u);
  EXPECT_EQ(empty.finite, 0u);
  for (double v : {empty.mean, empty.sd, empty.median, empty.p05, empty.p95, empty.min, empty.max,
                   empty.mean_ci.low, empty.mean_ci.high})
    EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(summarize({}).count, 0u);
}

TEST(Summarize, OneValue) {
  const std::vector<double> x{4.25, std::nan("")};
  const Summary s = summarize(x);
  EXPECT_EQ(s.finite, 1u);
  EXPECT_EQ(s.mean, 4.25);
  EXPECT_TRUE(std::isnan(s.sd));  // n − 1 = 0
  EXPECT_EQ(s.median, 4.25);
  EXPECT_EQ(s.mean_ci.low, 4.25);
  EXPECT_EQ(s.mean_ci.high, 4.25);
}

TEST(Summarize, InputOrderChangesNoBit) {
  std::mt19937_64 rng(7);
  std::vector<double> x = normal_sample(rng, 301, 3.0, 2.0);
  x.push_back(0.0);
  x.push_back(-0.0);
  const Summary s = summarize(x);
  std::reverse(x.begin(), x.end());
  std::rotate(x.begin(), x.begin() + 100, x.end());
  const Summary r = summarize(x);
  EXPECT_EQ(std::memcmp(&s.mean, &r.mean, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&s.sd, &r.sd, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&s.median, &r.median, sizeof(double)), 0);
  EXPECT_TRUE(same_bits(s.mean_ci, r.mean_ci));
}

// ---- the bootstrap -----------------------------------------------------------------------------

TEST(Bootstrap, NormalSampleWidthAndCoverageOfTheTrueMean) {
  // n = 400 from N(10, 1): the CI of the mean is about x̄ ± 1.96/√400, width 2·1.96/20 = 0.196
  std::mt19937_64 rng(2024);
  const std::vector<double> x = normal_sample(rng, 400, 10.0, 1.0);
  const Interval ci = bootstrap_mean_ci(x, {.resamples = 2000, .level = 0.95, .seed = 1});
  EXPECT_LT(ci.low, 10.0);
  EXPECT_GT(ci.high, 10.0);
  EXPECT_TRUE(near(ci.high - ci.low, 2.0 * 1.96 / 20.0, {0.0, 0.15}));
}

TEST(Bootstrap, CoversZeroInAbout95PercentOfSamples) {
  // 200 independent samples of n = 50 from N(0, 1): the 95 % CI holds 0 in 90–99 % of them
  // (binomial sd of the count ≈ 3; the percentile bootstrap undercovers a little at n = 50)
  std::mt19937_64 rng(99);
  int covered = 0;
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> x = normal_sample(rng, 50);
    const Interval ci =
        bootstrap_mean_ci(x, {.resamples = 2000, .level = 0.95, .seed = std::uint64_t(k) + 1});
    if (ci.low <= 0.0 && 0.0 <= ci.high) ++covered;
  }
  RecordProperty("covered_of_200", covered);
  EXPECT_GE(covered, 180);
  EXPECT_LE(covered, 198);
}

TEST(Bootstrap, SameSeedSameBitsOtherSeedOtherInterval) {
  std::mt19937_64 rng(5);
  const std::vector<double> x = normal_sample(rng, 120);
  const Interval a = bootstrap_mean_ci(x, {.seed = 11});
  const Interval b = bootstrap_mean_ci(x, {.seed = 11});
  const Interval c = bootstrap_mean_ci(x, {.seed = 12});
  EXPECT_TRUE(same_bits(a, b));
  EXPECT_NE(a.low, c.low);
  EXPECT_NE(a.high, c.high);
  // a higher level, a wider interval
  const Interval wide = bootstrap_mean_ci(x, {.level = 0.99, .seed = 11});
  EXPECT_LT(wide.low, a.low);
  EXPECT_GT(wide.high, a.high);
}

// The documented algorithm written out again independently (a 128-bit product, the type-7
// formula of its own): the library's interval must be the same bits.
TEST(Bootstrap, IsTheDocumentedAlgorithm) {
  __extension__ typedef unsigned __int128 u128;
  std::mt19937_64 data_rng(3);
  std::vector<double> x = normal_sample(data_rng, 37, 1.0, 0.5);
  const BootstrapOptions options{.resamples = 500, .level = 0.9, .seed = 42};

  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const std::uint64_t n = sorted.size();
  std::mt19937_64 rng(options.seed);
  auto draw = [&] {
    u128 m = u128(rng()) * n;
    if (std::uint64_t(m) < n) {
      const std::uint64_t t = (0 - n) % n;
      while (std::uint64_t(m) < t) m = u128(rng()) * n;
    }
    return std::size_t(m >> 64);
  };
  std::vector<double> means;
  for (int b = 0; b < options.resamples; ++b) {
    double sum = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) sum += sorted[draw()];
    means.push_back(sum / double(n));
  }
  std::sort(means.begin(), means.end());
  auto type7 = [&](double p) {
    const double h = double(means.size() - 1) * (p / 100.0);
    const std::size_t i = std::size_t(std::floor(h));
    const double t = h - std::floor(h), a = means[i], c = means[i + 1];
    return t < 0.5 ? a + (c - a) * t : c - (c - a) * (1.0 - t);
  };
  const double tail = (1.0 - options.level) / 2.0 * 100.0;
  const Interval expected{type7(tail), type7(100.0 - tail)};
  EXPECT_TRUE(same_bits(bootstrap_mean_ci(x, options), expected));
}

// Pins the numbers themselves (recorded from this implementation, not computed independently):
// a change here means every campaign's intervals changed, on this or another standard library.
TEST(Bootstrap, RecordedValues) {
  std::vector<double> x;
  for (int i = 1; i <= 10; ++i) x.push_back(std::sqrt(double(i)));  // off the 1/10 lattice
  const Interval ci = bootstrap_mean_ci(x, {.resamples = 2000, .level = 0.95, .seed = 1});
  EXPECT_EQ(ci.low, 0x1.d344169f7b8d5p+0);   // 1.82526…
  EXPECT_EQ(ci.high, 0x1.522cd53ce5c6cp+1);  // 2.64199…
}

// the interval of a large sample is the normal one, half-width 1.96 sd/√m (its cost is in
// bench/stats_bench.cpp)
TEST(Bootstrap, TenThousandValuesGiveTheNormalWidth) {
  std::mt19937_64 rng(8);
  const std::vector<double> x = normal_sample(rng, 10000);
  const Summary s = summarize(x);
  EXPECT_TRUE(near(s.mean_ci.high - s.mean_ci.low, 2.0 * 1.96 / 100.0, {0.0, 0.15}));
}

// summarize_each is summarize on each column, bit for bit: columns of equal and of different
// finite counts (sharing draws or not), non-finite values, one value, none
TEST(SummarizeEach, EqualsSummarizeOfEachColumnBitForBit) {
  std::mt19937_64 rng(21);
  std::vector<std::vector<double>> columns;
  for (std::size_t m : std::initializer_list<std::size_t>{50, 50, 37, 50, 1, 0, 37, 200})
    columns.push_back(normal_sample(rng, m, 1.0, 0.5));
  columns[1][3] = kInf;  // 49 finite: its own draws
  columns[3][7] = std::nan("");
  columns[3].push_back(2.0);  // 50 finite again, shares column 0's draws
  const std::vector<std::span<const double>> spans(columns.begin(), columns.end());
  const BootstrapOptions options{.resamples = 500, .level = 0.9, .seed = 5};
  const std::vector<Summary> each = summarize_each(spans, options);
  ASSERT_EQ(each.size(), columns.size());
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (std::size_t c = 0; c < columns.size(); ++c) {
    SCOPED_TRACE("column " + std::to_string(c));
    const Summary one = summarize(columns[c], options);
    EXPECT_EQ(each[c].count, one.count);
    EXPECT_EQ(each[c].finite, one.finite);
    for (auto field : {&Summary::mean, &Summary::sd, &Summary::median, &Summary::p05,
                       &Summary::p95, &Summary::min, &Summary::max})
      EXPECT_TRUE(same(each[c].*field, one.*field));
    EXPECT_TRUE(same_bits(each[c].mean_ci, one.mean_ci));
  }
  EXPECT_TRUE(std::isnan(each[5].mean_ci.low));  // no values
  EXPECT_EQ(each[4].mean_ci.low, each[4].mean);  // one value
  EXPECT_TRUE(summarize_each({}, options).empty());
}

TEST(Bootstrap, BadInputGivesNaNNeverACrash) {
  const std::vector<double> x{1, 2, std::nan("")};
  const Interval ci = bootstrap_mean_ci(x);
  EXPECT_TRUE(std::isnan(ci.low) && std::isnan(ci.high));
  const Interval none = bootstrap_mean_ci({});
  EXPECT_TRUE(std::isnan(none.low) && std::isnan(none.high));
}

TEST(BootstrapOptions, ValidateNamesValueAndRule) {
  EXPECT_FALSE(BootstrapOptions{}.validate());
  EXPECT_FALSE((BootstrapOptions{.resamples = 100}).validate());
  EXPECT_FALSE((BootstrapOptions{.resamples = 1000000}).validate());
  auto err = BootstrapOptions{.resamples = 99}.validate();
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "resamples = 99 must be in [100, 1000000]");
  EXPECT_TRUE((BootstrapOptions{.resamples = 1000001}).validate());
  err = BootstrapOptions{.level = 1.0}.validate();
  ASSERT_TRUE(err);
  EXPECT_EQ(err->message, "level = 1 must be in (0, 1)");
  EXPECT_TRUE((BootstrapOptions{.level = 0.0}).validate());
  EXPECT_TRUE((BootstrapOptions{.level = std::nan("")}).validate());
}

TEST(BootstrapOptions, InvalidOptionsGiveNaNIntervalsAndTheRestStill) {
  const std::vector<double> x{1, 2, 3, 4};
  const Summary s = summarize(x, {.resamples = 10});
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_TRUE(std::isnan(s.mean_ci.low) && std::isnan(s.mean_ci.high));
  const PairedComparison c = compare_paired(x, x, true, {.level = 2.0});
  EXPECT_EQ(c.ties, 4u);
  EXPECT_EQ(c.a_wins.share, 0.5);
  EXPECT_TRUE(std::isnan(c.a_wins.ci.low) && std::isnan(c.a_wins.ci.high));
  EXPECT_TRUE(std::isnan(c.mean_difference_ci.low));
}

// ---- Wilson ------------------------------------------------------------------------------------

TEST(Wilson, TextbookValues) {
  // z = 1.959964 at 95 %; 0/10 → [0, 0.2775], 5/10 → [0.2366, 0.7634], 10/10 → [0.7225, 1]
  // (the values usually quoted; here to 1e-10 against the closed form evaluated apart, with
  // Python's statistics.NormalDist for z)
  const Tolerance tol{1e-10, 0};
  Proportion p = wilson(0, 10);
  EXPECT_EQ(p.share, 0.0);
  EXPECT_EQ(p.ci.low, 0.0);
  EXPECT_TRUE(near(p.ci.high, 0.27753279986288915, tol));
  p = wilson(5, 10);
  EXPECT_EQ(p.share, 0.5);
  EXPECT_TRUE(near(p.ci.low, 0.23659309051256405, tol));
  EXPECT_TRUE(near(p.ci.high, 0.763406909487436, tol));
  p = wilson(10, 10);
  EXPECT_TRUE(near(p.ci.low, 0.7224672001371109, tol));
  EXPECT_EQ(p.ci.high, 1.0);
  // other levels: z = 2.5758293 (99 %), 1.6448536 (90 %)
  p = wilson(5, 10, 0.99);
  EXPECT_TRUE(near(p.ci.low, 0.1842255182472355, tol));
  EXPECT_TRUE(near(p.ci.high, 0.8157744817527646, tol));
  p = wilson(5, 10, 0.90);
  EXPECT_TRUE(near(p.ci.low, 0.26927182113826736, tol));
  EXPECT_TRUE(near(p.ci.high, 0.7307281788617326, tol));
  p = wilson(83, 100);
  EXPECT_TRUE(near(p.ci.low, 0.7445199523239887, tol));
  EXPECT_TRUE(near(p.ci.high, 0.8910643388594006, tol));
}

TEST(Wilson, DegenerateCounts) {
  Proportion p = wilson(0, 0);
  EXPECT_EQ(p.trials, 0u);
  EXPECT_TRUE(std::isnan(p.share) && std::isnan(p.ci.low) && std::isnan(p.ci.high));
  p = wilson(3, 2);
  EXPECT_TRUE(std::isnan(p.share) && std::isnan(p.ci.low));
  p = wilson(3, 4, 1.0);
  EXPECT_EQ(p.share, 0.75);
  EXPECT_TRUE(std::isnan(p.ci.low) && std::isnan(p.ci.high));
  // large counts stay inside [0, 1] and hold the share
  p = wilson(1, 1000000);
  EXPECT_GT(p.ci.low, 0.0);
  EXPECT_LT(p.ci.low, p.share);
  EXPECT_GT(p.ci.high, p.share);
}

// ---- paired comparisons ------------------------------------------------------------------------

TEST(ComparePaired, CountsTiesAndUnpaired) {
  const double nan = std::nan("");
  //                            0  1  2  3  4    5  6
  const std::vector<double> a{1, 2, 3, 4, nan, 5, 6};
  const std::vector<double> b{2, 2, 1, 5, 1, kInf, 7, 9};  // one longer: index 7 unpaired
  // lower is better: a wins at 0, 3, 6; tie at 1; b wins at 2; 4, 5, 7 unpaired
  PairedComparison c = compare_paired(a, b);
  EXPECT_EQ(c.pairs, 5u);
  EXPECT_EQ(c.a_better, 3u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_EQ(c.b_better, 1u);
  EXPECT_EQ(c.unpaired, 3u);
  EXPECT_EQ(c.a_wins.successes, 3u);
  EXPECT_EQ(c.a_wins.trials, 5u);
  EXPECT_EQ(c.a_wins.share, 0.7);  // (3 + 1/2) / 5
  // Wilson of 3.5 of 5 at 95 % (closed form, as in Wilson.TextbookValues)
  EXPECT_TRUE(near(c.a_wins.ci.low, 0.2987910540723935, {1e-10, 0}));
  EXPECT_TRUE(near(c.a_wins.ci.high, 0.9274159600143366, {1e-10, 0}));
  // the differences a − b of the pairs: −1, 0, 2, −1, −1 (mean −0.2)
  const std::vector<double> d{-1, 0, 2, -1, -1};
  EXPECT_TRUE(same_bits(c.mean_difference_ci, bootstrap_mean_ci(d)));
  EXPECT_LE(c.mean_difference_ci.low, -0.2);
  EXPECT_GE(c.mean_difference_ci.high, -0.2);

  // higher is better: the wins swap, the difference does not
  c = compare_paired(a, b, false);
  EXPECT_EQ(c.a_better, 1u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_EQ(c.b_better, 3u);
  EXPECT_EQ(c.a_wins.share, 0.3);
  EXPECT_TRUE(near(c.a_wins.ci.low, 0.07258403998566343, {1e-10, 0}));
  EXPECT_TRUE(same_bits(c.mean_difference_ci, bootstrap_mean_ci(d)));
}

TEST(ComparePaired, ConstantDifferenceAndNoPairs) {
  const std::vector<double> a{1.5, 2.5, 3.5, 10.5};
  const std::vector<double> b{0.5, 1.5, 2.5, 9.5};
  const PairedComparison c = compare_paired(a, b);
  EXPECT_EQ(c.b_better, 4u);
  EXPECT_EQ(c.a_wins.share, 0.0);
  EXPECT_EQ(c.a_wins.ci.low, 0.0);
  EXPECT_EQ(c.mean_difference_ci.low, 1.0);
  EXPECT_EQ(c.mean_difference_ci.high, 1.0);

  const std::vector<double> nans{std::nan(""), std::nan("")};
  const PairedComparison none = compare_paired(nans, b);
  EXPECT_EQ(none.pairs, 0u);
  EXPECT_EQ(none.unpaired, 4u);
  EXPECT_TRUE(std::isnan(none.a_wins.share) && std::isnan(none.a_wins.ci.low));
  EXPECT_TRUE(std::isnan(none.mean_difference_ci.low));
}

// ---- formatting --------------------------------------------------------------------------------

TEST(FormatEstimate, FixedNotation) {
  // w = 0.01 → second significant digit at 0.001
  EXPECT_EQ(format_estimate(0.5, {0.49, 0.51}), "0.500 [0.490, 0.510]");
  // w = 6.3 → at 0.1
  EXPECT_EQ(format_estimate(83.21, {76.9, 89.5}), "83.2 [76.9, 89.5]");
  // w = 0.0999 rounds to 0.10 → at 0.01 (not 0.001)
  EXPECT_EQ(format_estimate(5.0, {4.9001, 5.0999}), "5.00 [4.90, 5.10]");
  // w = 230 → at 10: rounded to tens, printed as integers
  EXPECT_EQ(format_estimate(12345.6, {12115.6, 12575.6}), "12350 [12120, 12580]");
  // w = 2.5 → at 0.1
  EXPECT_EQ(format_estimate(-40.04, {-42.5, -37.5}), "-40.0 [-42.5, -37.5]");
  // a mean that rounds to zero has no minus sign
  EXPECT_EQ(format_estimate(-0.0001, {-0.02, 0.02}), "0.000 [-0.020, 0.020]");
  // M = 1e-3 exactly is still fixed
  EXPECT_EQ(format_estimate(0.0009, {0.0008, 0.001}), "0.00090 [0.00080, 0.00100]");
}

TEST(FormatEstimate, ScientificWithASharedExponent) {
  // |m| < 1e-3: w = 4e-6 → at 1e-7; E = −4 → 3 decimals of the mantissa
  EXPECT_EQ(format_estimate(1.234e-4, {1.19e-4, 1.27e-4}), "1.234e-04 [1.190e-04, 1.270e-04]");
  // |m| >= 1e5: w = 2000 → at 100; E = 7 → 5 decimals
  EXPECT_EQ(format_estimate(12345678, {12343678, 12347678}),
            "1.23457e+07 [1.23437e+07, 1.23477e+07]");
  // the ends of different exponents share the largest one's
  EXPECT_EQ(format_estimate(1.0e-4, {9.0e-5, 1.1e-4}), "1.00e-04 [0.90e-04, 1.10e-04]");
  // M = 9.9996e-4 rounds at q = 1e-6 to 1.000e-3: the exponent moves up with it
  EXPECT_EQ(format_estimate(9.9e-4, {9.8e-4, 9.9996e-4}), "0.990e-03 [0.980e-03, 1.000e-03]");
  // a zero mean with a tiny interval
  EXPECT_EQ(format_estimate(0.0, {-1e-5, 1e-5}), "0.0e-05 [-1.0e-05, 1.0e-05]");
  // a huge mean beside a tiny interval: every digit down to q, however many (w = 5e-301, so
  // e = −301 and E = 300: 602 decimals, each number "d." + 602 digits + "e+300")
  const std::string long_text = format_estimate(1e300, {0.0, 1e-300});
  EXPECT_EQ(long_text.size(), 3 * (2 + 602 + 5) + 5u);
  EXPECT_EQ(long_text.substr(0, 4), "1.00");
  EXPECT_EQ(long_text.substr(long_text.size() - 6), "e+300]");
  // negative and huge
  EXPECT_EQ(format_estimate(-2.5e8, {-2.6e8, -2.4e8}), "-2.50e+08 [-2.60e+08, -2.40e+08]");
}

TEST(FormatEstimate, ZeroWidthAndNonFinite) {
  EXPECT_EQ(format_estimate(3.5, {3.5, 3.5}), "3.5");
  EXPECT_EQ(format_estimate(1.0 / 3.0, {1.0 / 3.0, 1.0 / 3.0}), "0.333333");
  EXPECT_EQ(format_estimate(1.234e-9, {1.234e-9, 1.234e-9}), "1.234e-09");
  EXPECT_EQ(format_estimate(std::nan(""), {0, 1}), "nan");
  EXPECT_EQ(format_estimate(1.0, {}), "nan");
  EXPECT_EQ(format_estimate(1.0, {0, kInf}), "nan");
  EXPECT_EQ(format_estimate(kInf, {0, 1}), "nan");
}

TEST(FormatEstimate, OfASummary) {
  // the way a campaign prints one: the digits follow the interval's width
  std::mt19937_64 rng(1);
  const Summary s = summarize(normal_sample(rng, 400, 6.0e-5, 2.0e-5));
  const std::string text = format_estimate(s.mean, s.mean_ci);
  RecordProperty("text", text);
  // w ≈ 1.96·2e-5/20 ≈ 2e-6 → at 1e-7 → E = −5: two decimals, "6.00e-05 [5.80e-05, 6.20e-05]"
  EXPECT_EQ(text.size(), std::string("6.00e-05 [5.80e-05, 6.20e-05]").size()) << text;
  EXPECT_EQ(text.substr(4, 4), "e-05") << text;
}

TEST(FormatShare, DigitsOfTheHalfWidthsFirstSignificantDigit) {
  // the header's example: w = 7 → whole percents
  EXPECT_EQ(format_share({.share = 0.83, .ci = {0.75, 0.89}}), "83 % [75, 89]");
  // 83/100: [74.45, 89.11] %, w = 7.3 → whole percents
  EXPECT_EQ(format_share(wilson(83, 100)), "83 % [74, 89]");
  // 5000/10000: [49.02, 50.98] %, w = 0.98 → rounds to 1 → whole percents
  EXPECT_EQ(format_share(wilson(5000, 10000)), "50 % [49, 51]");
  // w = 0.3 → one decimal
  EXPECT_EQ(format_share({.share = 0.5, .ci = {0.497, 0.503}}), "50.0 % [49.7, 50.3]");
  // w = 0.04 → two decimals
  EXPECT_EQ(format_share({.share = 0.123456, .ci = {0.12306, 0.12386}}), "12.35 % [12.31, 12.39]");
  // w = 40 → never fewer digits than whole percents
  EXPECT_EQ(format_share(wilson(1, 2)), "50 % [9, 91]");
  // ends exact at 0 and 100 %
  EXPECT_EQ(format_share(wilson(0, 10)), "0 % [0, 28]");
  EXPECT_EQ(format_share(wilson(10, 10)), "100 % [72, 100]");
  // zero width: whole percents
  EXPECT_EQ(format_share({.share = 1.0, .ci = {1.0, 1.0}}), "100 % [100, 100]");
  // no trials
  EXPECT_EQ(format_share(wilson(0, 0)), "nan");
  EXPECT_EQ(format_share({.share = 0.5, .ci = {}}), "nan");
}

}  // namespace
}  // namespace robosmc::stats
