// The cost of the ensemble statistics a campaign computes for each metric column.
//
//   build/…/bench/stats_bench
//
// BM_Summarize/m: one column of m values (B = 2000 resamples: 2000·m draws). BM_SummarizeEach/k:
// k columns of 1000 values summarised together, sharing their draws: compare with k times
// BM_Summarize/1000 (items_per_second counts columns).
#include <benchmark/benchmark.h>

#include <random>
#include <span>
#include <vector>

#include "robosmc/stats/ensemble.hpp"

namespace {

namespace st = robosmc::stats;

std::vector<double> column(std::size_t m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> x(m);
  for (double& v : x) v = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return x;
}

void BM_Summarize(benchmark::State& state) {
  const std::vector<double> x = column(static_cast<std::size_t>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(st::summarize(x));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Summarize)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_SummarizeEach(benchmark::State& state) {
  std::vector<std::vector<double>> columns;
  for (std::int64_t c = 0; c < state.range(0); ++c)
    columns.push_back(column(1000, static_cast<std::uint64_t>(c) + 1));
  const std::vector<std::span<const double>> spans(columns.begin(), columns.end());
  for (auto _ : state) benchmark::DoNotOptimize(st::summarize_each(spans));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_SummarizeEach)->Arg(1)->Arg(4)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
