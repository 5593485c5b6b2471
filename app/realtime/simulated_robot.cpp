#include "app/realtime/simulated_robot.hpp"

#include <pthread.h>
#include <sched.h>

#include <limits>

namespace robosmc::app {

namespace {

// the realtime loop's plant sees only the commanded torque (both outputs arrive zeroed)
class NoExternalInput final : public ExternalInput {
 public:
  void evaluate(double, const JointState&, Eigen::Ref<Vector>,
                Eigen::Ref<Vector>) const noexcept override {}
};

}  // namespace

SimulatedRobot::SimulatedRobot(Plant& plant, const JointState& x0, double sample_time,
                               bool wait_for_state)
    : plant_(plant),
      dof_(plant.dof()),
      sample_time_(sample_time),
      wait_for_state_(wait_for_state),
      states_(StateSample{0, x0}),
      torques_(TorqueSample{0, Vector::Zero(plant.dof())}),
      applied_(Vector::Zero(plant.dof())) {
  plant_.reset(x0);
}

SimulatedRobot::~SimulatedRobot() {
  stop();
}

void SimulatedRobot::start(int fifo_priority) {
  stopping_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this, fifo_priority] { plant_thread(fifo_priority); });
}

void SimulatedRobot::stop() {
  if (!thread_.joinable()) return;
  stopping_.store(true, std::memory_order_release);
  torques_written_.fetch_add(1, std::memory_order_release);
  torques_written_.notify_one();
  thread_.join();
}

bool SimulatedRobot::read(long cycle, JointState& measured) noexcept {
  if (wait_for_state_)
    for (long published = states_published_.load(std::memory_order_acquire); published < cycle;
         published = states_published_.load(std::memory_order_acquire))
      states_published_.wait(published, std::memory_order_acquire);
  states_.refresh();
  const StateSample& newest = states_.front();
  measured.q = newest.x.q;  // same sizes: copies, no allocation
  measured.qdot = newest.x.qdot;
  return newest.cycle == cycle;
}

void SimulatedRobot::write(long cycle, const Vector& tau) noexcept {
  TorqueSample& slot = torques_.back();
  slot.cycle = cycle;
  slot.tau = tau;
  torques_.publish();
  torques_written_.fetch_add(1, std::memory_order_release);
  torques_written_.notify_one();  // a futex wake when the plant thread sleeps; never blocks
}

void SimulatedRobot::plant_thread(int fifo_priority) noexcept {
  if (fifo_priority > 0) {
    sched_param priority{};
    priority.sched_priority = fifo_priority;
    fifo_.store(pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority) == 0,
                std::memory_order_release);
  }
  const NoExternalInput no_external;
  const Vector& tau_max = plant_.model().torque_limit();
  long seen = 0;  // torques_written_ as last handled
  long step = 0;
  for (;;) {
    torques_written_.wait(seen, std::memory_order_acquire);
    const long written = torques_written_.load(std::memory_order_acquire);
    if (stopping_.load(std::memory_order_acquire)) break;
    if (written - seen > 1) skipped_.fetch_add(written - seen - 1, std::memory_order_release);
    seen = written;
    if (!torques_.refresh()) continue;  // taken with an earlier wake-up already
    if (diverged_at_.load(std::memory_order_relaxed) > 0) continue;  // faulted: no more steps
    const TorqueSample& command = torques_.front();
    // the actuators' limits, as the simulator's saturation step
    applied_ = command.tau.cwiseMax(-tau_max).cwiseMin(tau_max);
    plant_.advance(static_cast<double>(step) * sample_time_, applied_, no_external);
    ++step;
    steps_.store(step, std::memory_order_release);
    if (!plant_.state().q.allFinite() || !plant_.state().qdot.allFinite()) {
      diverged_at_.store(step, std::memory_order_release);
      // a lockstep reader waits no more: it reads the last finite state, stale
      states_published_.store(std::numeric_limits<long>::max(), std::memory_order_release);
      states_published_.notify_one();
      continue;
    }
    StateSample& slot = states_.back();
    slot.cycle = command.cycle + 1;
    slot.x.q = plant_.state().q;
    slot.x.qdot = plant_.state().qdot;
    states_.publish();
    states_published_.store(command.cycle + 1, std::memory_order_release);
    if (wait_for_state_) states_published_.notify_one();
  }
}

}  // namespace robosmc::app
