#include "app/bench/fractional_cost.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "app/bench/timing.hpp"
#include "robosmc/fractional/grunwald_letnikov.hpp"
#include "robosmc/fractional/soe_bank.hpp"
#include "robosmc/fractional/soe_operator.hpp"

namespace robosmc::app {

using bench_timing::Clock;
using bench_timing::median;
using bench_timing::PinnedThread;
using bench_timing::seconds_since;

/// One update of a 7-DOF controller's fractional operator (D^0.7 of seven channels at 2 ms) after
/// an 18,750-sample history (Wang 2020's 37.5 s experiment), for each implementation: full-memory
/// GL, the 50-term window (eq. (35)), seven SoeOperators, and one SoeBank with each SIMD kernel
/// (fast memory at 1e-6). Median ns per update over batches. Targets: full memory / bank >= 200,
/// bank / window <= 1.5.
nlohmann::json measure_fractional_operator(bool quick) {
  constexpr std::size_t kChannels = 7, kHistory = 18'750, kTable = 4096;
  constexpr double kOrder = 0.7, kStep = 2e-3, kTolerance = 1e-6;
  using Sample = std::array<double, kChannels>;
  std::vector<Sample> table(kTable);  // precomputed inputs: the time is the operators'
  for (std::size_t k = 0; k < kTable; ++k)
    for (std::size_t c = 0; c < kChannels; ++c)
      table[k][c] = std::sin(kStep * static_cast<double>(k) + 0.5 * static_cast<double>(c));
  const int reps = quick ? 3 : 7;
  // ns per update of `update_all(in, out)`: the history filled, then `reps` batches timed
  auto time_updates_of = [&](auto update_all, int batch) {
    Sample out{};
    std::size_t k = 0;
    for (; k < kHistory; ++k) update_all(table[k % kTable], out);
    std::vector<double> ns;
    double sink = 0.0;
    for (int r = 0; r < reps; ++r) {
      const Clock::time_point start = Clock::now();
      for (int b = 0; b < batch; ++b, ++k) {
        update_all(table[k % kTable], out);
        sink += out[0];
      }
      ns.push_back(1e9 * seconds_since(start) / batch);
    }
    if (!std::isfinite(sink)) throw std::runtime_error("fractional bench: non-finite output");
    return median(ns);
  };
  auto operators = [&](auto prototype, const auto& params, int batch) {
    std::vector<decltype(prototype)> ops(kChannels);
    for (auto& op : ops)
      if (auto e = op.configure(params)) throw std::runtime_error(e->message);
    return time_updates_of(
        [&](const Sample& in, Sample& out) {
          for (std::size_t c = 0; c < kChannels; ++c) out[c] = ops[c].update(in[c]);
        },
        batch);
  };
  auto bank_ns = [&](const SoeParams& params, SoeKernel kernel, int batch) {
    SoeBank bank;
    if (auto e = bank.configure(std::vector<SoeParams>(kChannels, params), kernel))
      throw std::runtime_error(e->message);
    return time_updates_of([&](const Sample& in, Sample& out) { bank.update(in, out); }, batch);
  };
  const int fast_batch = quick ? 2000 : 200'000;
  const int full_batch = quick ? 20 : 500;
  GlParams gl;
  gl.order = kOrder;
  gl.sample_time = kStep;
  gl.memory = GlMemory::full(static_cast<double>(kHistory + reps * full_batch + 1) * kStep);
  GlParams window = gl;
  window.memory = GlMemory::window(50);
  SoeParams soe;
  soe.order = kOrder;
  soe.sample_time = kStep;
  soe.tolerance = kTolerance;
  soe.max_history = 1'000'000;
  SoeOperator one;
  if (auto e = one.configure(soe)) throw std::runtime_error(e->message);

  const PinnedThread pin;
  const double full_ns = operators(GrunwaldLetnikov{}, gl, full_batch);
  const double window_ns = operators(GrunwaldLetnikov{}, window, fast_batch);
  const double separate_ns = operators(SoeOperator{}, soe, fast_batch);
  const double portable_ns = bank_ns(soe, SoeKernel::portable, fast_batch);
  const SoeKernel best = best_soe_kernel();
  const double bank =
      best == SoeKernel::avx2 ? bank_ns(soe, SoeKernel::avx2, fast_batch) : portable_ns;
  nlohmann::json j = {{"operator", "D^0.7, 7 channels, h = 2 ms, after 18,750 samples"},
                      {"tolerance", kTolerance},
                      {"exponentials", one.num_exponentials()},
                      {"pinned", pin.pinned()},
                      {"full_memory_ns", full_ns},
                      {"window50_ns", window_ns},
                      {"soe_operators_ns", separate_ns},
                      {"soe_bank_portable_ns", portable_ns},
                      {"kernel", to_string(best)},
                      {"soe_bank_ns", bank},
                      {"full_over_bank", full_ns / bank},
                      {"bank_over_window", bank / window_ns},
                      {"target_full_over_bank", 200.0},
                      {"target_bank_over_window", 1.5},
                      {"target_met", full_ns / bank >= 200.0},
                      {"target_window_met", bank / window_ns <= 1.5}};
  if (best == SoeKernel::avx2) j["soe_bank_avx2_ns"] = bank;
  return j;
}

}  // namespace robosmc::app
