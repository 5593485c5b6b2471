#pragma once
/// \file
/// Small plants and a simulator factory shared by the simulator tests.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "robosmc/model/planar_arm.hpp"
#include "robosmc/sim/simulator.hpp"

namespace robosmc::test {

/// The index of a named column of a run's log; a missing one throws (the test fails naming it)
/// instead of indexing with an empty optional.
inline Eigen::Index log_column(const RunLog& log, const std::string& name) {
  const std::optional<Eigen::Index> j = log.column(name);
  if (!j) throw std::out_of_range("the run's log has no column '" + name + "'");
  return *j;
}

/// One horizontal rod (no gravity): q̈ = τ / J with J = m l²/3 = 1 kg·m².
inline std::unique_ptr<RobotModel> rod(double torque_limit = INFINITY) {
  PlanarArmParams p = PlanarArmParams::uniform(1, 1.0, 3.0);
  p.gravity = 0.0;
  p.torque_limit = Vector::Constant(1, torque_limit);
  return std::make_unique<PlanarArm>(p);
}

/// Holds every joint at q.
inline std::unique_ptr<Trajectory> hold(Eigen::Index n, double q = 0.0) {
  ConstantParams c;
  c.q = Vector::Constant(n, q);
  return std::make_unique<ConstantTrajectory>(c);
}

/// A configured simulator on an analytic plant (default: hold 0 from rest); a configure error
/// fails the test.
inline Simulator make(SimulationParams p, std::unique_ptr<RobotModel> model,
                      std::unique_ptr<Trajectory> traj = nullptr, JointState x0 = JointState()) {
  const Eigen::Index n = model->dof();
  if (x0.dof() == 0) x0 = JointState(n);
  if (!traj) traj = hold(n);
  Simulator sim;
  auto err =
      sim.configure(p, std::make_unique<AnalyticPlant>(std::move(model)), std::move(traj), x0);
  EXPECT_FALSE(err) << err->message;
  return sim;
}

}  // namespace robosmc::test
