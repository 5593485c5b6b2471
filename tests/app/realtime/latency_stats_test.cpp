// The figures robosmc realtime reports: nearest-rank percentiles on known arrays.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "app/realtime/latency_stats.hpp"

namespace robosmc::app {
namespace {

TEST(LatencyFigures, OneToAThousandShuffled) {
  std::vector<std::int64_t> values(1000);
  std::iota(values.begin(), values.end(), 1);
  std::shuffle(values.begin(), values.end(), std::mt19937_64(7));
  const LatencyFigures f = latency_figures(values);
  // the ⌈p n / 100⌉-th smallest of 1..1000 is ⌈10 p⌉
  EXPECT_EQ(f.median, 500);
  EXPECT_EQ(f.p99, 990);
  EXPECT_EQ(f.p999, 999);
  EXPECT_EQ(f.worst, 1000);
  EXPECT_EQ(f.count, 1000);
}

TEST(LatencyFigures, SmallArraysGiveRecordedValues) {
  std::vector<std::int64_t> ten = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  const LatencyFigures f = latency_figures(ten);
  EXPECT_EQ(f.median, 5);  // rank 5
  EXPECT_EQ(f.p99, 10);    // rank ⌈9.9⌉ = 10
  EXPECT_EQ(f.p999, 10);
  std::vector<std::int64_t> one = {-3};  // a signed value stays itself
  const LatencyFigures g = latency_figures(one);
  EXPECT_EQ(g.median, -3);
  EXPECT_EQ(g.worst, -3);
  std::vector<std::int64_t> none;
  const LatencyFigures z = latency_figures(none);
  EXPECT_EQ(z.count, 0);
  EXPECT_EQ(z.worst, 0);
}

TEST(LatencyFigures, NearestRankAtTheEdges) {
  const std::vector<std::int64_t> sorted = {1, 2, 3, 4};
  EXPECT_EQ(nearest_rank(sorted, 25.0), 1);
  EXPECT_EQ(nearest_rank(sorted, 25.1), 2);
  EXPECT_EQ(nearest_rank(sorted, 100.0), 4);
  EXPECT_EQ(nearest_rank(sorted, 1e-9), 1);
}

}  // namespace
}  // namespace robosmc::app
