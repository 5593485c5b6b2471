#pragma once
/// \file
/// A simulated robot behind the RobotDriver interface (robosmc/deploy/robot_driver.hpp): the
/// scenario's plant (analytic or MuJoCo) advanced on a thread of its own, one sample per torque
/// it receives, as a robot's firmware would. The torque and the measured state cross between the
/// threads through lock-free mailboxes (robosmc/core/triple_buffer.hpp), so the control thread's read() and
/// write() never lock, allocate or wait (unless asked to, see `wait_for_state`).
///
/// Cycle k: read(k) gives x_k, the state after the torques of cycles < k; write(k, τ_k) wakes the
/// plant thread, which saturates τ_k to the model's torque limits, integrates one sample h with
/// it held (no disturbance or sensor noise: the scenario's perturbations are simulator-only) and
/// publishes x_{k+1}. When the plant is late, read() returns the newest state and says it is
/// stale; when torques arrive faster than the plant steps, it applies the newest (counted). A
/// plant whose state becomes non-finite stops there, as a robot faults: that state is never
/// published, the reads after it are stale, and diverged_at() says at which step.

#include <atomic>
#include <thread>

#include "robosmc/core/triple_buffer.hpp"
#include "robosmc/deploy/robot_driver.hpp"
#include "robosmc/sim/plant.hpp"

namespace robosmc::app {

class SimulatedRobot final : public RobotDriver {
 public:
  /// Resets `plant` (its timing already set, e.g. by the scenario's Simulator) to x0; `plant`
  /// must outlive the robot. `wait_for_state`: read(k) waits until x_k exists (lockstep: the run
  /// is then the same as a synchronous loop, bit for bit; a test's mode, not a real robot's).
  /// Not real-time.
  SimulatedRobot(Plant& plant, const JointState& x0, double sample_time,
                 bool wait_for_state = false);
  ~SimulatedRobot() override;
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  /// Starts the plant thread; with `fifo_priority` in 1..99 it asks for SCHED_FIFO at that
  /// priority (a robot's firmware is real-time too), see fifo(). Not real-time.
  void start(int fifo_priority = 0);
  /// Whether the plant thread got SCHED_FIFO (once it started stepping).
  bool fifo() const noexcept { return fifo_.load(std::memory_order_acquire); }
  /// Stops and joins it (also done by the destructor). Not real-time.
  void stop();

  Eigen::Index dof() const noexcept override { return dof_; }
  bool read(long cycle, JointState& measured) noexcept override;
  void write(long cycle, const Vector& tau) noexcept override;

  /// Plant samples integrated so far; torques replaced by a newer one before the plant took them.
  /// Exact once stop() returned.
  long steps() const noexcept { return steps_.load(std::memory_order_acquire); }
  long skipped_torques() const noexcept { return skipped_.load(std::memory_order_acquire); }
  /// The plant step whose state was non-finite (1-based), or 0 while it has not diverged.
  long diverged_at() const noexcept { return diverged_at_.load(std::memory_order_acquire); }

 private:
  struct StateSample {
    long cycle = 0;  // x_cycle
    JointState x;
  };
  struct TorqueSample {
    long cycle = 0;
    Vector tau;
  };
  void plant_thread(int fifo_priority) noexcept;

  Plant& plant_;
  Eigen::Index dof_;
  double sample_time_;
  bool wait_for_state_;
  TripleBuffer<StateSample> states_;
  TripleBuffer<TorqueSample> torques_;
  Vector applied_;  // the plant thread's saturated torque, sized here: that thread never allocates
  std::atomic<long> states_published_{0};  // x_k published: k (x0 at construction)
  std::atomic<long> torques_written_{0};   // write() calls, and the stop request's wake-up
  std::atomic<bool> stopping_{false}, fifo_{false};
  std::atomic<long> steps_{0}, skipped_{0}, diverged_at_{0};
  std::thread thread_;
};

}  // namespace robosmc::app
