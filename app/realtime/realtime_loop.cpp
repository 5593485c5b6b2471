#include "app/realtime/realtime_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace robosmc::app {

namespace {

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

std::int64_t monotonic_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kNanosecondsPerSecond + now.tv_nsec;
}

timespec to_timespec(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNanosecondsPerSecond);
  ts.tv_nsec = static_cast<long>(ns % kNanosecondsPerSecond);
  return ts;
}

// what the controller thread needs: everything sized and set before it starts
struct LoopJob {
  ControlCycle* cycle;
  RealtimeSettings settings;
  RealtimeRecord* record;
};

// the controller thread: sleep to the deadline, one cycle, record; nothing else
void* controller_thread(void* argument) noexcept {
  LoopJob& job = *static_cast<LoopJob*>(argument);
  RealtimeRecord& record = *job.record;
  const double h = job.settings.sample_time;
  const auto period = static_cast<std::int64_t>(std::llround(h * 1e9));
  const long cycles = job.settings.cycles;
  // a normal-priority thread's sleeps end up to 50 us late by default (timer slack); 1 ns here
  // (SCHED_FIFO threads have none anyway)
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  job.cycle->reset();
  // the first deadline two periods ahead: the thread's start-up is not the first cycle's cost
  std::int64_t deadline = monotonic_ns() + 2 * period;
  std::int64_t previous_wake = 0;
  for (long k = 0; k < cycles; ++k) {
    const timespec until = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
    }
    const std::int64_t wake = monotonic_ns();
    record.wake_latency_ns[static_cast<std::size_t>(k)] = wake - deadline;
    if (k > 0)
      record.period_error_ns[static_cast<std::size_t>(k - 1)] = wake - previous_wake - period;
    record.update_ns[static_cast<std::size_t>(k)] = job.cycle->run(k, static_cast<double>(k) * h);
    if (monotonic_ns() > deadline + period) ++record.deadline_misses;
    previous_wake = wake;
    deadline += period;  // absolute deadlines: a late cycle does not shift the ones after it
  }
  return nullptr;
}

}  // namespace

// ---- ControlCycle --------------------------------------------------------------------------

ControlCycle::ControlCycle(RobotDriver& robot, Controller& controller, const Trajectory& trajectory)
    : robot_(robot), controller_(controller), trajectory_(trajectory) {
  const Eigen::Index n = robot.dof();
  if (controller.dof() != n || trajectory.dof() != n)
    throw std::invalid_argument("realtime: the robot has " + std::to_string(n) +
                                " joints, the controller " + std::to_string(controller.dof()) +
                                ", the trajectory " + std::to_string(trajectory.dof()));
  measured_ = JointState(n);
  reference_ = Reference(n);
  tau_ = Vector::Zero(n);
}

void ControlCycle::reset() noexcept {
  robot_.read(0, measured_);
  controller_.reset(measured_, 0.0);
  tau_.setZero();
  worst_ = Status::ok;
  not_ok_ = stale_ = cycles_ = 0;
  error_sq_sum_ = 0.0;
}

std::int64_t ControlCycle::run(long k, double t) noexcept {
  // sense, reference
  if (!robot_.read(k, measured_)) ++stale_;
  trajectory_.evaluate(t, reference_);
  // control: the update() alone is timed
  const std::int64_t begin = monotonic_ns();
  const Status status = controller_.update({t, measured_, reference_}, tau_);
  const std::int64_t end = monotonic_ns();
  // actuate
  robot_.write(k, tau_);
  // the run's figures: statuses and ‖e‖² of what the controller saw
  worst_ = worst(worst_, status);
  if (status != Status::ok) ++not_ok_;
  const double error_sq = (reference_.q - measured_.q).squaredNorm();
  if (std::isfinite(error_sq)) error_sq_sum_ += error_sq;  // a bad reading does not void the RMS
  ++cycles_;
  return end - begin;
}

double ControlCycle::error_rms() const noexcept {
  return cycles_ > 0 ? std::sqrt(error_sq_sum_ / static_cast<double>(cycles_)) : 0.0;
}

// ---- the loop ------------------------------------------------------------------------------

RealtimeRecord run_realtime_loop(ControlCycle& cycle, const RealtimeSettings& settings,
                                 std::ostream& warn) {
  if (settings.cycles <= 0 || settings.cycles > kMaxRealtimeCycles)
    throw std::invalid_argument("realtime: cycles = " + std::to_string(settings.cycles) +
                                " must be in 1.." + std::to_string(kMaxRealtimeCycles));
  if (!(settings.sample_time > 0.0) || !std::isfinite(settings.sample_time))
    throw std::invalid_argument("realtime: the sample time must be > 0");

  RealtimeRecord record;
  const auto n = static_cast<std::size_t>(settings.cycles);
  record.update_ns.assign(n, 0);
  record.wake_latency_ns.assign(n, 0);
  record.period_error_ns.assign(n - 1, 0);

  // every page the loop touches stays in memory, where permitted
  if (settings.request_lock) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      record.memory_locked = true;
    } else {
      record.lock_refusal = std::strerror(errno);
      warn << "robosmc: warning: mlockall(MCL_CURRENT | MCL_FUTURE) refused ("
           << record.lock_refusal << "): memory may be paged\n";
    }
  } else {
    record.lock_refusal = "not requested";
  }

  LoopJob job{&cycle, settings, &record};
  pthread_t thread{};
  int started = -1;
  if (settings.request_fifo) {
    pthread_attr_t attributes;
    pthread_attr_init(&attributes);
    sched_param priority{};
    priority.sched_priority = settings.fifo_priority;
    pthread_attr_setinheritsched(&attributes, PTHREAD_EXPLICIT_SCHED);
    pthread_attr_setschedpolicy(&attributes, SCHED_FIFO);
    pthread_attr_setschedparam(&attributes, &priority);
    started = pthread_create(&thread, &attributes, controller_thread, &job);
    pthread_attr_destroy(&attributes);
    if (started == 0) {
      record.fifo = true;
    } else {
      record.fifo_refusal = std::strerror(started);
      warn << "robosmc: warning: SCHED_FIFO priority " << settings.fifo_priority << " refused ("
           << record.fifo_refusal << "): the controller thread runs at normal priority\n";
    }
  } else {
    record.fifo_refusal = "not requested";
  }
  if (started != 0) {
    started = pthread_create(&thread, nullptr, controller_thread, &job);
    if (started != 0) {
      if (record.memory_locked) munlockall();
      throw std::system_error(started, std::generic_category(), "realtime: cannot start a thread");
    }
  }
  pthread_join(thread, nullptr);
  if (record.memory_locked) munlockall();
  return record;
}

}  // namespace robosmc::app
