// Our dopri5 (sim/analytic_plant.cpp) against Boost.Odeint's Dormand–Prince (Debian's Boost,
// header-only) on the same derivative: a 3-link planar arm swinging freely (zero torque, no
// friction: a smooth chaotic double-pendulum-like motion, so neither has an event to handle) for
// 2 s in 1 ms samples, each integrator stepping to every sample boundary as the closed loop needs
// (odeint: controlled_runge_kutta<runge_kutta_dopri5>::try_step, its step size kept from sample
// to sample; ours: AnalyticPlant::advance). Counters: derivative evaluations per simulated s and
// the final |q − q_ref| against our dopri5 at 1e-13 with steps <= h/50. The two tolerances mean
// different norms (ours: RMS of err_i / (tol (1 + |y_i|)); odeint: max of err_i / (tol + tol
// (|y_i| + h |y'_i|))), so compare evaluations and time at the error each reaches, not at equal
// tol.
//
//   build/…/bench/odeint_bench
#include <benchmark/benchmark.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <memory>

#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/plant.hpp"

namespace {

using namespace robosmc;

constexpr double kSample = 1e-3;
constexpr int kSamples = 2000;  // 2 s

JointState start() {
  JointState x(3);
  x.q << 0.9, -0.4, 0.6;
  return x;
}

std::unique_ptr<PlanarArm> arm() {
  return std::make_unique<PlanarArm>(PlanarArmParams::uniform(3, 0.5, 2.0));
}

// our dopri5, through the plant as the simulator drives it; returns the final q
Vector run_ours(double tolerance, int substeps, long* evaluations) {
  AnalyticPlant plant(arm());
  if (plant.set_integrator({AnalyticIntegrator::Type::dopri5, tolerance}) ||
      plant.set_timing(kSample, substeps))
    return Vector();
  struct NoInput final : ExternalInput {
    void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                  Eigen::Ref<Vector>) const noexcept override {}
  } none;
  plant.reset(start());
  const Vector tau = Vector::Zero(3);
  for (int k = 0; k < kSamples; ++k) plant.advance(kSample * k, tau, none);
  if (evaluations) *evaluations = static_cast<long>(plant.integrator_counts().evaluations);
  return plant.state().q;
}

const Vector& reference() {
  static const Vector q = run_ours(1e-13, 50, nullptr);
  return q;
}

using State = std::array<double, 6>;

// Boost.Odeint's Dormand–Prince, controlled (abs = rel = tolerance), stepping to every sample
Vector run_odeint(double tolerance, bool reset_each_sample, long* evaluations) {
  namespace odeint = boost::numeric::odeint;
  auto model = arm();
  Vector q(3), qdot(3), qddot(3);
  const Vector tau = Vector::Zero(3);
  long calls = 0;
  auto system = [&](const State& x, State& dxdt, double) {
    ++calls;
    for (int i = 0; i < 3; ++i) {
      q[i] = x[static_cast<std::size_t>(i)];
      qdot[i] = x[static_cast<std::size_t>(i + 3)];
    }
    model->forward_dynamics(q, qdot, tau, qddot);
    for (int i = 0; i < 3; ++i) {
      dxdt[static_cast<std::size_t>(i)] = qdot[i];
      dxdt[static_cast<std::size_t>(i + 3)] = qddot[i];
    }
  };
  auto stepper = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
  const JointState x0 = start();
  State x{x0.q[0], x0.q[1], x0.q[2], 0.0, 0.0, 0.0};
  double t = 0.0, dt = kSample;
  for (int k = 1; k <= kSamples; ++k) {
    const double end = kSample * k;
    // a closed loop changes τ at every sample, so the derivative carried over from the last step
    // (first same as last) is stale there: reset() makes the next try_step evaluate it afresh
    if (reset_each_sample) stepper.reset();
    while (t < end) {
      double step = std::min(dt, end - t);
      const bool last = step == end - t;
      if (stepper.try_step(system, x, t, step) == odeint::success) {
        if (last) t = end;                      // land on the sample time exactly
        dt = last ? std::max(dt, step) : step;  // keep the grown step past the boundary
      } else {
        dt = step;  // rejected: try_step shrank it
      }
    }
  }
  if (evaluations) *evaluations = calls;
  return Vector::Map(x.data(), 3);
}

void report(benchmark::State& state, const Vector& q, long evaluations) {
  state.counters["evaluations_per_s"] = static_cast<double>(evaluations) / (kSample * kSamples);
  state.counters["q_error_rad"] = (q - reference()).cwiseAbs().maxCoeff();
  state.counters["realtime_x"] = benchmark::Counter(
      kSample * kSamples * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Planar3Swing_OurDopri5(benchmark::State& state) {
  const double tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  long evaluations = 0;
  Vector q;
  for (auto _ : state) q = run_ours(tol, 1, &evaluations);
  report(state, q, evaluations);
}
BENCHMARK(BM_Planar3Swing_OurDopri5)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);

// second argument 1: the stepper reset at every sample, as a closed loop must (τ changes there);
// 0: the derivative carried across samples (right only here, where τ is constant)
void BM_Planar3Swing_OdeintDopri5(benchmark::State& state) {
  const double tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  long evaluations = 0;
  Vector q;
  for (auto _ : state) q = run_odeint(tol, state.range(1) == 1, &evaluations);
  report(state, q, evaluations);
}
BENCHMARK(BM_Planar3Swing_OdeintDopri5)
    ->ArgsProduct({{8, 10, 12}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
