#pragma once
/// \file
/// The one thing a control loop needs from a robot, in plain C++: the measured state at a cycle
/// and the torque for it. A real robot's driver implements it over its bus; robosmc's simulated
/// robot (app/realtime/simulated_robot.hpp) implements it over a scenario's plant, so the timed
/// loop of `robosmc realtime` talks to a simulation exactly as it would to hardware.
///
/// Cycle k of a loop: `read(k, measured)` → the controller's update → `write(k, tau)`. Both calls
/// are real-time safe in every implementation: noexcept, no allocation, no lock, bounded time.

#include "robosmc/core/types.hpp"

namespace robosmc {

class RobotDriver {
 public:
  virtual ~RobotDriver() = default;

  /// Joints of the robot.
  virtual Eigen::Index dof() const noexcept = 0;

  /// Writes the newest measured state into `measured` (sized dof()). Returns true when it is the
  /// state for `cycle` (the robot's response to the torques of cycles < `cycle`), false when the
  /// robot has not produced that one yet and `measured` holds an older one. Real-time safe.
  virtual bool read(long cycle, JointState& measured) noexcept = 0;

  /// The joint torques for `cycle` [N·m] (size dof()). Real-time safe.
  virtual void write(long cycle, const Vector& tau) noexcept = 0;
};

}  // namespace robosmc
