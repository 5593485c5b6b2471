#include "app/realtime/latency_stats.hpp"

#include <algorithm>
#include <cmath>

namespace robosmc::app {

std::int64_t nearest_rank(const std::vector<std::int64_t>& sorted, double p) {
  const auto n = static_cast<double>(sorted.size());
  // ⌈p n / 100⌉ with the product rounded first, so 99.9 % of 1000 is rank 999, not 1000
  const double rank = std::ceil(std::round(p * n * 1e6) / 1e8);
  const auto index = static_cast<std::size_t>(std::clamp(rank, 1.0, n)) - 1;
  return sorted[index];
}

LatencyFigures latency_figures(std::vector<std::int64_t>& values) {
  LatencyFigures figures;
  if (values.empty()) return figures;
  std::sort(values.begin(), values.end());
  figures.count = static_cast<long>(values.size());
  figures.median = nearest_rank(values, 50.0);
  figures.p99 = nearest_rank(values, 99.0);
  figures.p999 = nearest_rank(values, 99.9);
  figures.worst = values.back();
  return figures;
}

}  // namespace robosmc::app
