// Simulation overhead: a closed-loop Panda run (computed torque, 1 kHz control, MuJoCo RK4 at
// 1 ms) against a bare MuJoCo stepping loop of the same length and integrator. The ratio of the two
// times is robosmc's simulation overhead (controller included). Also the real-time factor of an
// analytic plant, and the cost of one derivative evaluation (forward dynamics with friction) of
// the analytic models RK4 calls four times per substep. The loops are app/bench/sim_loops.hpp's,
// shared with `robosmc bench`.
//
//   build/…/bench/sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "robosmc/model/comau_smart3.hpp"
#include "robosmc/model/edda.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "app/bench/sim_loops.hpp"

namespace {

using namespace robosmc;

constexpr double kDuration = 5.0;  // simulated seconds per iteration
const char* kPanda = ROBOSMC_SOURCE_DIR "/robots/panda_arm_torque.xml";

void set_rt_factor(benchmark::State& state) {
  state.counters["rt_factor"] = benchmark::Counter(
      kDuration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// The bare loop: ctrl = gravity compensation, mj_step at the model's 1 ms RK4.
void BM_BareMujoco_Panda(benchmark::State& state) {
  bench::BareMujocoLoop loop(kPanda);
  for (auto _ : state) {
    loop.run(kDuration);
    benchmark::DoNotOptimize(loop.first_position());
  }
  state.counters["sim_s"] = kDuration;
  set_rt_factor(state);
}
BENCHMARK(BM_BareMujoco_Panda)->Unit(benchmark::kMillisecond);

/// The closed loop through robosmc's Simulator; `computed_torque` false = a PD hold (no model in
/// the loop): the overhead of the loop itself.
void run_closed_loop(benchmark::State& state, bool computed_torque) {
  bench::PandaClosedLoop loop;
  if (auto err = loop.configure(kPanda, kDuration, computed_torque)) {
    state.SkipWithError(err->message.c_str());
    return;
  }
  for (auto _ : state) {
    const RunResult r = loop.run();
    benchmark::DoNotOptimize(r.metrics.rms_norm);
  }
  set_rt_factor(state);
}
void BM_Simulator_Panda_ComputedTorque(benchmark::State& state) {
  run_closed_loop(state, true);
}
BENCHMARK(BM_Simulator_Panda_ComputedTorque)->Unit(benchmark::kMillisecond);
void BM_Simulator_Panda_Pd(benchmark::State& state) {
  run_closed_loop(state, false);
}
BENCHMARK(BM_Simulator_Panda_Pd)->Unit(benchmark::kMillisecond);

/// Real-time factor of an analytic plant: a 3-link planar arm, PD at 1 kHz, RK4 at 0.1 ms or
/// dopri5 at 1e-10 (the scenarios' default).
void run_planar3(benchmark::State& state, AnalyticIntegrator integrator, int substeps) {
  bench::PdHoldLoop loop;
  auto plant = std::make_unique<AnalyticPlant>(
      std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0)));
  if (auto err = plant->set_integrator(integrator)) {
    state.SkipWithError(err->message.c_str());
    return;
  }
  if (auto err = loop.configure(std::move(plant), JointState(3), Vector::Constant(3, 0.3),
                                kDuration, 200.0, 20.0, substeps)) {
    state.SkipWithError(err->message.c_str());
    return;
  }
  for (auto _ : state) {
    const RunResult r = loop.run();
    benchmark::DoNotOptimize(r.metrics.rms_norm);
  }
  set_rt_factor(state);
}
void BM_Simulator_Planar3_Pd(benchmark::State& state) {
  run_planar3(state, {AnalyticIntegrator::Type::rk4, 1e-10}, 10);
}
BENCHMARK(BM_Simulator_Planar3_Pd)->Unit(benchmark::kMillisecond);
void BM_Simulator_Planar3_Pd_Dopri5(benchmark::State& state) {
  run_planar3(state, {AnalyticIntegrator::Type::dopri5, 1e-10}, 1);
}
BENCHMARK(BM_Simulator_Planar3_Pd_Dopri5)->Unit(benchmark::kMillisecond);

/// One evaluation of the plant's derivative q̈ = M⁻¹(τ − C q̇ − g − friction), as RK4 calls it
/// four times per substep: a new q each call (no cached angles), friction on.
void run_derivative(benchmark::State& state, RobotModel& model) {
  const Eigen::Index n = model.dof();
  Vector q = Vector::LinSpaced(n, 0.1, 0.7), qdot = Vector::LinSpaced(n, -0.4, 0.5);
  const Vector tau = Vector::LinSpaced(n, 5.0, -3.0);
  Vector qddot = Vector::Zero(n);
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-4;
    q[0] = 0.1 + std::sin(t);
    model.forward_dynamics(q, qdot, tau, qddot);
    benchmark::DoNotOptimize(qddot.data());
    benchmark::ClobberMemory();
  }
}
void BM_Derivative_Edda(benchmark::State& state) {
  EddaParams p;
  p.viscous_friction = Vector::Constant(2, 1.0);
  p.coulomb_friction = Vector::Constant(2, 2.0);
  EddaModel model(p);
  run_derivative(state, model);
}
BENCHMARK(BM_Derivative_Edda);
void BM_Derivative_ComauSmart3(benchmark::State& state) {
  PlanarArm model(comau_smart3_params());
  run_derivative(state, model);
}
BENCHMARK(BM_Derivative_ComauSmart3);
void BM_Derivative_Planar2(benchmark::State& state) {
  PlanarArm model(PlanarArmParams::uniform(2, 0.5, 2.0));
  run_derivative(state, model);
}
BENCHMARK(BM_Derivative_Planar2);

}  // namespace

BENCHMARK_MAIN();
