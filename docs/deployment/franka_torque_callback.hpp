// A robosmc controller in libfranka's 1 kHz torque loop:
//   robot.control(robosmc_torque_callback(adapter, 10.0));
// The adapter's reference comes from its trajectory (TorqueAdapter::set_trajectory).
inline auto robosmc_torque_callback(robosmc::TorqueAdapter& adapter, double duration) {
  return [&adapter, duration, time = 0.0](const franka::RobotState& state,
                                          franka::Duration period) mutable -> franka::Torques {
    time += period.toSec();  // 0 at the first call
    std::array<double, 7> tau{};
    adapter.update(time, state.q, state.dq, tau);  // clamped, finite, no allocation
    if (time >= duration) return franka::MotionFinished(franka::Torques(tau));
    return tau;
  };
}
