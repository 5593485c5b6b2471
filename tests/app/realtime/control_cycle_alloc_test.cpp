// robosmc realtime's control cycle (read, update, write through the mailboxes) allocates nothing.
// Apart from realtime_loop_test because the allocation counter replaces operator new, which the
// ThreadSanitizer runtime also defines: this test runs in the release and ASan passes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/papers/registry.hpp"
#include "app/realtime/realtime_loop.hpp"
#include "app/realtime/simulated_robot.hpp"
#include "app/scenario/scenario.hpp"
#include "support/alloc_counter.hpp"

namespace robosmc::app {
namespace {

TEST(ControlCycle, AllocatesNothing) {
  // the swing-up from t = 0 (the scenario holds the start, exactly, until 0.5 s)
  Scenario sc = load_scenario(
      ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml", registry(),
      {{"trajectory.t0=0"}, {"pd_gravity"}});
  const double h = sc.simulator.params().sample_time;
  SimulatedRobot robot(sc.simulator.plant(), sc.simulator.initial_state(), h, true);
  ControlCycle cycle(robot, *sc.controllers.front().controller, sc.simulator.trajectory());
  robot.start();
  cycle.reset();
  cycle.run(0, 0.0);  // the first wake-up of the plant thread's wait is not this thread's
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    for (long k = 1; k < 200; ++k) cycle.run(k, static_cast<double>(k) * h);
    allocations = scope.count();
  }
  robot.stop();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(cycle.stale_states(), 0);
}

}  // namespace
}  // namespace robosmc::app
