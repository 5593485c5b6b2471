#include "app/report/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace robosmc::app {

std::vector<Point> min_max_decimate(const std::vector<double>& t, const std::vector<double>& v,
                                    double t_begin, double t_end, int buckets) {
  std::vector<Point> out;
  const std::size_t n = std::min(t.size(), v.size());
  if (buckets < 1 || !(t_end >= t_begin)) return out;
  const double width = t_end > t_begin ? (t_end - t_begin) / buckets : 1.0;
  long current = -1;                         // the bucket being filled
  std::size_t first = 0, lo = 0, hi = 0, last = 0;  // its first and last sample, first min, max
  auto flush = [&] {
    if (current < 0) return;
    std::size_t picked[4] = {first, std::min(lo, hi), std::max(lo, hi), last};
    for (int i = 0; i < 4; ++i)
      if (i == 0 || picked[i] != picked[i - 1]) out.push_back({t[picked[i]], v[picked[i]]});
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (!(t[k] >= t_begin && t[k] <= t_end) || !std::isfinite(v[k])) continue;
    const long bucket =
        std::min<long>(buckets - 1, static_cast<long>(std::floor((t[k] - t_begin) / width)));
    if (bucket != current) {
      flush();
      current = bucket, first = lo = hi = last = k;
      continue;
    }
    last = k;
    if (v[k] < v[lo]) lo = k;
    if (v[k] > v[hi]) hi = k;
  }
  flush();
  return out;
}

std::vector<Point> simplify(const std::vector<Point>& points, double t_scale, double v_scale,
                            double tolerance) {
  const std::size_t n = points.size();
  if (n <= 2 || !(tolerance > 0.0)) return points;
  std::vector<char> keep(n, 0);
  keep.front() = keep.back() = 1;
  // an explicit stack of [first, last] spans: no recursion depth to worry about
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    if (b <= a + 1) continue;
    const double ax = points[a].t * t_scale, ay = points[a].v * v_scale;
    const double dx = points[b].t * t_scale - ax, dy = points[b].v * v_scale - ay;
    const double length = std::hypot(dx, dy);
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double px = points[k].t * t_scale - ax, py = points[k].v * v_scale - ay;
      // distance to the segment's line, or to its first point when the segment is a point
      const double d = length > 0.0 ? std::abs(px * dy - py * dx) / length : std::hypot(px, py);
      if (d > worst) worst = d, at = k;
    }
    if (worst > tolerance) {
      keep[at] = 1;
      spans.push_back({a, at});
      spans.push_back({at, b});
    }
  }
  std::vector<Point> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(points[k]);
  return out;
}

}  // namespace robosmc::app
