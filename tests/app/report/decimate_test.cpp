// The figures' line decimation (app/report/decimate.hpp): per pixel column the first, last,
// smallest and largest sample (M4), then what a straight line carries to within half a pixel
// dropped. Properties: bounded size, every column's extremes kept exactly, a short line kept
// whole, a chattering envelope and a lone spike kept, a smooth line reduced to a few points that
// stay within the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "app/report/decimate.hpp"

namespace robosmc::app {
namespace {

struct Line {
  std::vector<double> t, v;
};

Line sampled(std::size_t n, double duration, double (*f)(double)) {
  Line l;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = duration * static_cast<double>(k) / static_cast<double>(n - 1);
    l.t.push_back(t);
    l.v.push_back(f(t));
  }
  return l;
}

TEST(MinMaxDecimate, KeepsEachColumnsFirstLastMinAndMaxInTimeOrder) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise;
  Line l;
  for (int k = 0; k < 100000; ++k) l.t.push_back(1e-4 * k), l.v.push_back(noise(rng));
  const int buckets = 700;
  const std::vector<Point> out = min_max_decimate(l.t, l.v, 0.0, l.t.back(), buckets);
  EXPECT_LE(out.size(), 4u * buckets);
  EXPECT_GE(out.size(), 3u * buckets);  // noise: first, last, min, max mostly distinct
  EXPECT_TRUE(std::is_sorted(out.begin(), out.end(),
                             [](const Point& a, const Point& b) { return a.t < b.t; }));
  // per column, the extremes of the kept points are those of the samples, exactly
  const double width = l.t.back() / buckets;
  for (int b = 0; b < buckets; ++b) {
    double lo = INFINITY, hi = -INFINITY, out_lo = INFINITY, out_hi = -INFINITY;
    for (std::size_t k = 0; k < l.t.size(); ++k)
      if (std::min<long>(buckets - 1, static_cast<long>(std::floor(l.t[k] / width))) == b)
        lo = std::min(lo, l.v[k]), hi = std::max(hi, l.v[k]);
    for (const Point& p : out)
      if (std::min<long>(buckets - 1, static_cast<long>(std::floor(p.t / width))) == b)
        out_lo = std::min(out_lo, p.v), out_hi = std::max(out_hi, p.v);
    ASSERT_EQ(out_lo, lo) << b;
    ASSERT_EQ(out_hi, hi) << b;
  }
  // each kept point is a sample, not an interpolation
  for (const Point& p : out) {
    const auto k = static_cast<std::size_t>(std::lround(p.t / 1e-4));
    ASSERT_EQ(p.v, l.v[k]);
  }
}

TEST(MinMaxDecimate, AShortLineIsKeptWholeAndTheWindowAndNonFiniteValuesAreRespected) {
  const Line l = sampled(50, 1.0, [](double t) { return std::sin(7.0 * t); });
  const std::vector<Point> whole = min_max_decimate(l.t, l.v, 0.0, 1.0, 700);
  ASSERT_EQ(whole.size(), 50u);
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(whole[k].v, l.v[k]);
  // a window keeps only the samples inside it
  const std::vector<Point> window = min_max_decimate(l.t, l.v, 0.25, 0.5, 700);
  for (const Point& p : window) EXPECT_TRUE(p.t >= 0.25 && p.t <= 0.5);
  EXPECT_EQ(window.size(), 12u);  // k = 13 … 24: t = k / 49
  // a NaN or an infinity (a diverged run) is left out, never drawn
  Line bad = l;
  bad.v[10] = NAN, bad.v[11] = INFINITY;
  EXPECT_EQ(min_max_decimate(bad.t, bad.v, 0.0, 1.0, 700).size(), 48u);
  EXPECT_TRUE(min_max_decimate(l.t, l.v, 1.0, 0.0, 700).empty());
  EXPECT_TRUE(min_max_decimate(l.t, l.v, 0.0, 1.0, 0).empty());
}

// a first-order SMC's torque: ±10 N·m chattering at the sample rate around a slow mean
TEST(MinMaxDecimate, AChatteringEnvelopeAndALoneSpikeSurvive) {
  Line l;
  for (int k = 0; k < 80000; ++k) {
    const double t = 1e-4 * k;
    l.t.push_back(t);
    l.v.push_back(std::sin(t) + (k % 2 ? 10.0 : -10.0));
  }
  l.v[40001] = 500.0;  // one sample
  const std::vector<Point> out =
      simplify(min_max_decimate(l.t, l.v, 0.0, l.t.back(), 700), 700 / l.t.back(), 200.0 / 520.0,
               0.5);
  double hi = -INFINITY;
  for (const Point& p : out) hi = std::max(hi, p.v);
  EXPECT_EQ(hi, 500.0);
  // the envelope: every column keeps a point near +10 + sin t and one near −10 + sin t
  const double width = l.t.back() / 700;
  std::vector<int> upper(700, 0), lower(700, 0);
  for (const Point& p : out) {
    const auto b = std::min<std::size_t>(699, static_cast<std::size_t>(p.t / width));
    if (p.v > 8.0) upper[b] = 1;
    if (p.v < -8.0) lower[b] = 1;
  }
  EXPECT_EQ(std::count(upper.begin(), upper.end(), 1), 700);
  EXPECT_EQ(std::count(lower.begin(), lower.end(), 1), 700);
  EXPECT_LE(out.size(), 4u * 700);
}

TEST(Simplify, ASmoothLineShrinksAndStaysWithinTheTolerance) {
  const Line l = sampled(100000, 10.0, [](double t) { return std::exp(-t) * std::cos(2.0 * t); });
  const std::vector<Point> m4 = min_max_decimate(l.t, l.v, 0.0, 10.0, 700);
  const double t_scale = 70.0, v_scale = 230.0 / 1.6;  // 700 px over 10 s; 230 px over [-0.4, 1.2]
  const std::vector<Point> out = simplify(m4, t_scale, v_scale, 0.5);
  EXPECT_LT(out.size(), m4.size() / 5);  // a smooth line needs few points
  EXPECT_EQ(out.front().t, m4.front().t);
  EXPECT_EQ(out.back().t, m4.back().t);
  // every sample lies within 0.5 px (plus a sliver: the samples between the M4 points) of the
  // polyline kept, distances in pixels, perpendicular to the segment as RDP measures them
  std::size_t seg = 0;
  for (std::size_t k = 0; k < l.t.size(); ++k) {
    while (seg + 2 < out.size() && out[seg + 1].t < l.t[k]) ++seg;
    const double ax = out[seg].t * t_scale, ay = out[seg].v * v_scale;
    const double dx = out[seg + 1].t * t_scale - ax, dy = out[seg + 1].v * v_scale - ay;
    const double px = l.t[k] * t_scale - ax, py = l.v[k] * v_scale - ay;
    ASSERT_LE(std::abs(px * dy - py * dx) / std::hypot(dx, dy), 0.5 + 0.02) << "t = " << l.t[k];
  }
  // no tolerance, or too few points: unchanged
  EXPECT_EQ(simplify(m4, t_scale, v_scale, 0.0).size(), m4.size());
  EXPECT_EQ(simplify({{0, 0}, {1, 1}}, 1.0, 1.0, 0.5).size(), 2u);
}

}  // namespace
}  // namespace robosmc::app
