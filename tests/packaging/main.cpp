// Uses the installed library: a two-link arm under computed torque, a short simulated run.
#include <robosmc/control/computed_torque.hpp>
#include <robosmc/model/planar_arm.hpp>
#include <robosmc/sim/simulator.hpp>
#include <robosmc/version.hpp>

#include <cmath>
#include <iostream>

int main() {
  using namespace robosmc;
  auto arm = std::make_unique<PlanarArm>(PlanarArmParams::uniform(2, 1.0, 1.0));
  ComputedTorqueParams gains;
  gains.kp = Vector::Constant(2, 400.0);
  gains.kd = Vector::Constant(2, 40.0);
  ComputedTorqueController controller;
  if (auto err = controller.configure(gains, arm->clone())) {
    std::cerr << err->message << '\n';
    return 1;
  }
  PointToPointParams move;
  move.q0 = Vector::Zero(2);
  move.q1 = Vector::Constant(2, 0.5);
  move.duration = 1.0;
  SimulationParams sim_params;
  sim_params.sample_time = 1e-3;
  sim_params.duration = 1.5;
  Simulator sim;
  if (auto err = sim.configure(sim_params, std::make_unique<AnalyticPlant>(std::move(arm)),
                               std::make_unique<QuinticTrajectory>(move), JointState(2))) {
    std::cerr << err->message << '\n';
    return 1;
  }
  const RunResult result = sim.run(controller);
  std::cout << "robosmc " << kVersion << ": rms error " << result.metrics.rms_norm << " rad\n";
  return result.status == RunStatus::ok && result.metrics.rms_norm < 1e-3 ? 0 : 1;
}
