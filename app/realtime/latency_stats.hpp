#pragma once
/// \file
/// The figures `robosmc realtime` reports for a recorded array of times: median, 99th and 99.9th
/// percentile and the worst, by nearest rank (the p-th percentile of n values is the
/// ⌈p n / 100⌉-th smallest, so it is always one of the recorded values).

#include <cstdint>
#include <vector>

namespace robosmc::app {

struct LatencyFigures {
  std::int64_t median = 0, p99 = 0, p999 = 0, worst = 0;  ///< [ns]
  long count = 0;                                         ///< values they are over
};

/// The figures of `values` [ns], which it sorts in place. All zero for no values.
LatencyFigures latency_figures(std::vector<std::int64_t>& values);

/// The p-th percentile (0 < p <= 100) of `sorted` (ascending, not empty) by nearest rank.
std::int64_t nearest_rank(const std::vector<std::int64_t>& sorted, double p);

}  // namespace robosmc::app
