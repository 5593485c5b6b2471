// Simulation overhead: a closed-loop Panda run (computed torque, 1 kHz control, MuJoCo RK4 at
// 1 ms) against a bare MuJoCo stepping loop of the same length and integrator. The ratio of the two
// times is robosmc's simulation overhead (controller included). Also the real-time factor of an
// analytic plant.
//
//   build/…/bench/sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include "robosmc/control/computed_torque.hpp"
#include "robosmc/control/pd.hpp"
#include "robosmc/model/mujoco_model.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/simulator.hpp"

namespace {

using namespace robosmc;

constexpr double kDuration = 5.0;  // simulated seconds per iteration
const char* kPanda = ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml";

Vector home() {
  Vector q(7);
  q << 0.0, 0.0, 0.0, -1.57079, 0.0, 1.57079, -0.7853;
  return q;
}

/// The bare loop: ctrl = gravity compensation, mj_step at the model's 1 ms RK4.
void BM_BareMujoco_Panda(benchmark::State& state) {
  char error[1000];
  mjModel* m = mj_loadXML(kPanda, nullptr, error, sizeof(error));
  mjData* d = mj_makeData(m);
  const int steps = static_cast<int>(kDuration / m->opt.timestep);
  for (auto _ : state) {
    mj_resetData(m, d);
    const Vector q = home();
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
    mj_forward(m, d);
    for (int k = 0; k < steps; ++k) {
      for (int i = 0; i < m->nv; ++i) d->qfrc_applied[i] = d->qfrc_bias[i];
      mj_step(m, d);
    }
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["sim_s"] = kDuration;
  state.counters["rt_factor"] = benchmark::Counter(kDuration * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_BareMujoco_Panda)->Unit(benchmark::kMillisecond);

/// The same length through robosmc's Simulator with a computed-torque controller on a MuJoCo
/// model, sinusoidal reference, metrics and log.
void BM_Simulator_Panda_ComputedTorque(benchmark::State& state) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = kDuration;
  p.substeps = 1;
  SinusoidParams s;
  s.offset = home();
  s.amplitude = Vector::Constant(7, 0.2);
  s.omega = Vector::Constant(7, 1.0);
  s.phase = Vector::Zero(7);
  JointState x0(7);
  x0.q = home();
  Simulator sim;
  if (auto err = sim.configure(p, std::make_unique<MujocoPlant>(MujocoModel::load(kPanda)),
                               std::make_unique<SinusoidTrajectory>(s), x0))
    state.SkipWithError(err->message.c_str());
  ComputedTorqueParams g;
  g.kp = Vector::Constant(7, 400.0);
  g.kd = Vector::Constant(7, 40.0);
  ComputedTorqueController c;
  if (auto err = c.configure(g, MujocoModel::load(kPanda))) state.SkipWithError(err->message.c_str());
  for (auto _ : state) {
    const RunResult r = sim.run(c);
    benchmark::DoNotOptimize(r.metrics.rms_norm);
  }
  state.counters["rt_factor"] = benchmark::Counter(kDuration * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Simulator_Panda_ComputedTorque)->Unit(benchmark::kMillisecond);

/// Same, with a PD controller (no model in the loop): the overhead of the loop itself.
void BM_Simulator_Panda_Pd(benchmark::State& state) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = kDuration;
  p.substeps = 1;
  ConstantParams hold;
  hold.q = home();
  JointState x0(7);
  x0.q = home();
  Simulator sim;
  if (auto err = sim.configure(p, std::make_unique<MujocoPlant>(MujocoModel::load(kPanda)),
                               std::make_unique<ConstantTrajectory>(hold), x0))
    state.SkipWithError(err->message.c_str());
  PdParams g;
  g.kp = Vector::Constant(7, 600.0);
  g.kd = Vector::Constant(7, 50.0);
  PdController c;
  if (auto err = c.configure(g)) state.SkipWithError(err->message.c_str());
  for (auto _ : state) {
    const RunResult r = sim.run(c);
    benchmark::DoNotOptimize(r.metrics.rms_norm);
  }
  state.counters["rt_factor"] = benchmark::Counter(kDuration * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Simulator_Panda_Pd)->Unit(benchmark::kMillisecond);

/// Real-time factor of an analytic plant: a 3-link planar arm, RK4 at 0.1 ms, PD at 1 kHz.
void BM_Simulator_Planar3_Pd(benchmark::State& state) {
  SimulationParams p;
  p.sample_time = 1e-3;
  p.duration = kDuration;
  p.substeps = 10;
  ConstantParams hold;
  hold.q = Vector::Constant(3, 0.3);
  Simulator sim;
  if (auto err = sim.configure(p,
                               std::make_unique<AnalyticPlant>(std::make_unique<PlanarArm>(
                                   PlanarArmParams::uniform(3, 0.5, 2.0))),
                               std::make_unique<ConstantTrajectory>(hold), JointState(3)))
    state.SkipWithError(err->message.c_str());
  PdParams g;
  g.kp = Vector::Constant(3, 200.0);
  g.kd = Vector::Constant(3, 20.0);
  PdController c;
  if (auto err = c.configure(g)) state.SkipWithError(err->message.c_str());
  for (auto _ : state) {
    const RunResult r = sim.run(c);
    benchmark::DoNotOptimize(r.metrics.rms_norm);
  }
  state.counters["rt_factor"] = benchmark::Counter(kDuration * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Simulator_Planar3_Pd)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
