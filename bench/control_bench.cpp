// update() time of the baseline controllers on the 7-DOF Panda, median and worst case.
//
//   build/…/bench/control_bench --benchmark_repetitions=5
//
// Each benchmark times every call individually and reports, besides Google Benchmark's mean,
// the median and the worst single update() in microseconds (counters median_us, worst_us):
// real-time loops live by the worst case.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/ffotsmc_spo.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/model/mujoco_model.hpp"

namespace {

using namespace robosmc;

std::unique_ptr<RobotModel> panda() {
  return MujocoModel::load(ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml");
}

/// Times `c.update` call by call on a moving reference; sets median/worst counters.
void time_updates(benchmark::State& state, Controller& c) {
  const Eigen::Index n = c.dof();
  JointState x(n);
  Reference r(n);
  x.q << 0.0, 0.0, 0.0, -1.57, 0.0, 1.57, -0.78;
  r.q = x.q;
  Vector tau(n);
  c.reset(x, 0.0);
  std::vector<double> times;
  times.reserve(1 << 20);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    r.q[0] = 0.3 * std::sin(t);
    r.qdot[0] = 0.3 * std::cos(t);
    x.q[0] = 0.29 * std::sin(t);
    const auto start = std::chrono::steady_clock::now();
    const Status status = c.update({t, x, r}, tau);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(tau.data());
    if (times.size() < times.capacity())
      times.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    state.counters["median_us"] = times[times.size() / 2];
    state.counters["worst_us"] = times.back();
  }
}

void BM_PdGravity_Panda(benchmark::State& state) {
  PdParams p;
  p.kp = Vector::Constant(7, 600.0);
  p.kd = Vector::Constant(7, 50.0);
  p.gravity_compensation = true;
  PdController c;
  if (auto err = c.configure(p, panda())) state.SkipWithError(err->message.c_str());
  time_updates(state, c);
}
BENCHMARK(BM_PdGravity_Panda);

void BM_Pd_Panda(benchmark::State& state) {
  PdParams p;
  p.kp = Vector::Constant(7, 600.0);
  p.kd = Vector::Constant(7, 50.0);
  PdController c;
  if (auto err = c.configure(p)) state.SkipWithError(err->message.c_str());
  time_updates(state, c);
}
BENCHMARK(BM_Pd_Panda);

void BM_ComputedTorque_Panda(benchmark::State& state) {
  ComputedTorqueParams p;
  p.kp = Vector::Constant(7, 400.0);
  p.kd = Vector::Constant(7, 40.0);
  ComputedTorqueController c;
  if (auto err = c.configure(p, panda())) state.SkipWithError(err->message.c_str());
  time_updates(state, c);
}
BENCHMARK(BM_ComputedTorque_Panda);

/// FFOTSMCSPO with the registry's defaults on 7 joints at h = 2 ms (Wang 2020's 7-DOF case).
void run_ffotsmc_spo(benchmark::State& state, FractionalMemory memory) {
  FfotsmcSpoParams p;
  if (auto err = FfotsmcSpoParams::preset("FFOTSMCSPO", 7, p))
    return state.SkipWithError(err->message.c_str());
  p.sample_time = 2e-3;
  p.memory = memory;
  FfotsmcSpoController c;
  if (auto err = c.configure(p)) state.SkipWithError(err->message.c_str());
  time_updates(state, c);
}
void BM_FfotsmcSpo_Panda_Window(benchmark::State& state) {
  run_ffotsmc_spo(state, FractionalMemory::window);
}
BENCHMARK(BM_FfotsmcSpo_Panda_Window);
void BM_FfotsmcSpo_Panda_Fast(benchmark::State& state) {
  run_ffotsmc_spo(state, FractionalMemory::fast);
}
BENCHMARK(BM_FfotsmcSpo_Panda_Fast);

}  // namespace

BENCHMARK_MAIN();
