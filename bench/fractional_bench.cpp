// Cost of one update() of the fractional operators at the paper's 2 ms: the 50-term window
// (Wang 2020 eq. (35)), full memory over the 37.5 s experiment (18,750 samples, timed at the end of
// the history where it costs most) and the fast sum-of-exponentials operator at two tolerances.
//
//   build/…/bench/fractional_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "robosmc/fractional/grunwald_letnikov.hpp"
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

}  // namespace

BENCHMARK_MAIN();
