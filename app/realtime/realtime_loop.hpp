#pragma once
/// \file
/// The timed loop of `robosmc realtime`: a controller on a thread of its own, woken at absolute
/// deadlines k·h on CLOCK_MONOTONIC (clock_nanosleep with TIMER_ABSTIME), doing one ControlCycle
/// per deadline: read the robot's state → the reference at t_k → the controller's update() →
/// write the torque. The thread asks for SCHED_FIFO and the process for mlockall(MCL_CURRENT |
/// MCL_FUTURE); where either is refused the loop runs without it and says what and why.
///
/// Every cycle records, into arrays sized before the thread starts, the update() time alone,
/// the wake-up latency (wake-up − deadline) and the period's error (wake-up − previous wake-up −
/// h); a cycle whose work ends after the next deadline is a deadline miss. Nothing on the
/// controller thread's path allocates, locks or logs.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "robosmc/control/controller.hpp"
#include "robosmc/deploy/robot_driver.hpp"
#include "robosmc/sim/trajectory.hpp"

namespace robosmc::app {

/// One cycle: read → reference → update → write. Real-time safe (run() is noexcept, allocates
/// nothing and takes no lock), so it may be driven by any timer, or called in a test.
class ControlCycle {
 public:
  /// Sizes the buffers; the three must outlive the cycle and have one dof. Throws
  /// std::invalid_argument when they do not. Not real-time.
  ControlCycle(RobotDriver& robot, Controller& controller, const Trajectory& trajectory);

  /// Starts the controller at the robot's current state (read at cycle 0), t = 0. Real-time safe.
  void reset() noexcept;
  /// Cycle `k` at t = k h: returns the controller's update() time alone [ns].
  std::int64_t run(long k, double t) noexcept;

  const Vector& command() const noexcept { return tau_; }  ///< the torque last written [N·m]
  Status worst_status() const noexcept { return worst_; }
  long not_ok_cycles() const noexcept { return not_ok_; }  ///< update() other than ok
  long stale_states() const noexcept { return stale_; }    ///< read() gave an older state
  /// sqrt(mean over the cycles of ‖q_d − q‖²) of the measured states [rad].
  double error_rms() const noexcept;
  long cycles() const noexcept { return cycles_; }

 private:
  RobotDriver& robot_;
  Controller& controller_;
  const Trajectory& trajectory_;
  JointState measured_;
  Reference reference_;
  Vector tau_;
  Status worst_ = Status::ok;
  long not_ok_ = 0, stale_ = 0, cycles_ = 0;
  double error_sq_sum_ = 0.0;
};

/// The limit on --cycles: the three recorded arrays take 24 bytes a cycle (240 MB at the limit).
inline constexpr long kMaxRealtimeCycles = 10'000'000;

struct RealtimeSettings {
  long cycles = 100'000;      ///< deadlines to run, in (0, kMaxRealtimeCycles]
  double sample_time = 1e-3;  ///< h [s], > 0
  bool request_fifo = true;   ///< ask for SCHED_FIFO on the controller thread
  int fifo_priority = 80;     ///< its priority, 1..99 (the system refuses another: fallback)
  bool request_lock = true;   ///< ask for mlockall(MCL_CURRENT | MCL_FUTURE)
};

/// What the loop recorded; the arrays in cycle order (period_error_ns from cycle 1 on).
struct RealtimeRecord {
  std::vector<std::int64_t> update_ns, wake_latency_ns, period_error_ns;
  long deadline_misses = 0;
  bool fifo = false;           ///< SCHED_FIFO was in effect
  bool memory_locked = false;  ///< mlockall was in effect
  std::string fifo_refusal;    ///< why not, e.g. "Operation not permitted" (empty if in effect)
  std::string lock_refusal;
};

/// Runs settings.cycles cycles of `cycle` on a new thread at the settings' rate. Warnings (one
/// line each: what was refused and why) go to `warn` before the loop starts. The memory lock is
/// released when the loop ends. Throws std::invalid_argument on bad settings, std::system_error
/// when no thread can be started. Not real-time itself: it starts the real-time thread.
RealtimeRecord run_realtime_loop(ControlCycle& cycle, const RealtimeSettings& settings,
                                 std::ostream& warn);

}  // namespace robosmc::app
