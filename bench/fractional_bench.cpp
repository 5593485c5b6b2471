// Cost of one update() of the fractional operators at the paper's 2 ms: the 50-term window
// (Wang 2020 eq. (35)), full memory over the 37.5 s experiment (18,750 samples, timed at the end of
// the history where it costs most) and the fast sum-of-exponentials operator at two tolerances.
//
//   build/…/bench/fractional_bench
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_bank.hpp"
#include "robosmc/fractional/soe_operator.hpp"

namespace {

using namespace robosmc;

constexpr double kStep = 2e-3;
constexpr std::size_t kSamples = 18'750;

template <typename Op>
void run(benchmark::State& state, Op& op, bool warm) {
  op.reset(0.0);
  double t = 0.0;
  if (warm)  // fill the history so the full-memory sum is at its longest
    for (std::size_t k = 0; k + 1 < kSamples; ++k) op.update(std::sin(t += kStep));
  for (auto _ : state) {
    t += kStep;
    benchmark::DoNotOptimize(op.update(std::sin(t)));
  }
}

void BM_GL_Window50(benchmark::State& state) {
  GlParams p;
  p.order = static_cast<double>(state.range(0)) / 10.0;
  p.sample_time = kStep;
  p.memory = GlMemory::window(50);
  GrunwaldLetnikov op;
  if (auto err = op.configure(p)) state.SkipWithError(err->message.c_str());
  run(state, op, true);
}
BENCHMARK(BM_GL_Window50)->Arg(7)->Arg(13);

void BM_GL_FullMemory_18750(benchmark::State& state) {
  GlParams p;
  p.order = static_cast<double>(state.range(0)) / 10.0;
  p.sample_time = kStep;
  p.memory = GlMemory::full(1e6 * kStep);  // never past capacity during the benchmark
  GrunwaldLetnikov op;
  if (auto err = op.configure(p)) state.SkipWithError(err->message.c_str());
  run(state, op, true);
}
BENCHMARK(BM_GL_FullMemory_18750)->Arg(7)->Arg(13)->Iterations(2000);

void BM_Soe(benchmark::State& state) {
  SoeParams p;
  p.order = static_cast<double>(state.range(0)) / 10.0;
  p.sample_time = kStep;
  p.tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  p.max_history = 1'000'000;
  SoeOperator op;
  if (auto err = op.configure(p)) state.SkipWithError(err->message.c_str());
  state.counters["exponentials"] = static_cast<double>(op.num_exponentials());
  run(state, op, true);
}
BENCHMARK(BM_Soe)->Args({7, 6})->Args({7, 9})->Args({13, 6})->Args({13, 9});

// ---- a 7-DOF controller's operator: seven channels per update -----------------------------------

constexpr std::size_t kChannels = 7;

// the inputs come from a precomputed table (a sine per channel), so the time is the operators';
// `update_all` pushes one sample of every channel
template <typename UpdateAll>
void run_channels(benchmark::State& state, UpdateAll update_all) {
  constexpr std::size_t kTable = 4096;
  std::vector<std::array<double, kChannels>> table(kTable);
  for (std::size_t k = 0; k < kTable; ++k)
    for (std::size_t c = 0; c < kChannels; ++c)
      table[k][c] = std::sin(kStep * static_cast<double>(k) + 0.5 * static_cast<double>(c));
  std::array<double, kChannels> y{};
  std::size_t k = 0;
  for (; k + 1 < kSamples; ++k) update_all(table[k % kTable], y);  // the history at its longest
  for (auto _ : state) {
    update_all(table[++k % kTable], y);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
}

template <typename Op, typename Params>
void run_operators(benchmark::State& state, const Params& p) {
  std::vector<Op> ops(kChannels);
  for (auto& op : ops)
    if (auto err = op.configure(p)) state.SkipWithError(err->message.c_str());
  run_channels(state, [&](const auto& x, auto& y) {
    for (std::size_t c = 0; c < kChannels; ++c) y[c] = ops[c].update(x[c]);
  });
}

GlParams gl_params(GlMemory memory) {
  GlParams p;
  p.order = 0.7;
  p.sample_time = kStep;
  p.memory = memory;
  return p;
}

SoeParams soe_params() {
  SoeParams p;
  p.order = 0.7;
  p.sample_time = kStep;
  p.tolerance = 1e-6;
  p.max_history = 1'000'000;
  return p;
}

void BM_7ch_GL_FullMemory_18750(benchmark::State& state) {
  run_operators<GrunwaldLetnikov>(state, gl_params(GlMemory::full(1e6 * kStep)));
}
BENCHMARK(BM_7ch_GL_FullMemory_18750)->Iterations(1000);

void BM_7ch_GL_Window50(benchmark::State& state) {
  run_operators<GrunwaldLetnikov>(state, gl_params(GlMemory::window(50)));
}
BENCHMARK(BM_7ch_GL_Window50);

void BM_7ch_SoeOperators(benchmark::State& state) {  // seven SoeOperators, one call each
  run_operators<SoeOperator>(state, soe_params());
}
BENCHMARK(BM_7ch_SoeOperators);

void BM_7ch_SoeBank(benchmark::State& state) {  // one bank of seven channels; 0 portable, 1 avx2
  const auto kernel = state.range(0) == 1 ? SoeKernel::avx2 : SoeKernel::portable;
  SoeBank bank;
  const std::vector<SoeParams> channels(kChannels, soe_params());
  if (auto err = bank.configure(channels, kernel)) state.SkipWithError(err->message.c_str());
  state.SetLabel(to_string(kernel));
  run_channels(state, [&](const auto& x, auto& y) { bank.update(x, y); });
}
BENCHMARK(BM_7ch_SoeBank)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
