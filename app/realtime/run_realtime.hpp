#pragma once
/// \file
/// `robosmc realtime SCENARIO.yaml --cycles N [--controller NAME] [--out DIR]`: one controller
/// of a scenario in the timed loop of realtime_loop.hpp against the scenario's plant behind the
/// robot-driver interface (simulated_robot.hpp); prints the update-time and jitter figures and
/// writes them to DIR/summary.json (docs/deployment.md, "Timing a controller").

#include <iosfwd>
#include <string>
#include <vector>

#include "app/realtime/realtime_loop.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

struct RealtimeOptions {
  std::string scenario;
  std::string out_dir;     ///< empty = out/<scenario name>-realtime/ (rules: staged_folder.hpp)
  std::string controller;  ///< empty = the scenario's first
  std::vector<std::string> overrides;  ///< --set key=value, as for robosmc run
  long cycles = 100'000;               ///< in 1..kMaxRealtimeCycles
  bool request_fifo = true;
  bool request_lock = true;
  bool wait_for_state = false;  ///< lockstep with the plant (SimulatedRobot), for tests
  bool quiet = false;           ///< no table on stdout
};

/// Runs the loop and writes the folder whole or not at all. Returns the exit status: 2 with one
/// message on `err` for bad input (cycles out of range, a scenario that does not load, an unknown
/// controller, an output folder robosmc may not write), nothing written; 1 for a failure.
int run_realtime(const Registry& registry, const RealtimeOptions& options, std::ostream& out,
                 std::ostream& err);

}  // namespace robosmc::app
