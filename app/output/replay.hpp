#pragma once
/// \file
/// `robosmc replay FILE`: rebuilds the recorded controller from the replay file's scenario text,
/// feeds it the recorded inputs and compares its commands with the recorded ones, bit for bit
/// (docs/replay.md). With overrides (`--set`, as for `robosmc run`) it replays a changed
/// controller and reports how far the commands moved.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/output/replay_file.hpp"
#include "app/scenario/registry.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {

struct ReplayOptions {
  std::string file;
  std::string controller;  ///< the scenario's controller to feed; empty = the recorded one
  std::vector<std::string> overrides;  ///< applied after the recorded ones
  std::string out_dir;  ///< when set: a CSV of recorded and replayed tau (whole or nothing)
};

/// How the replayed commands compare with the recorded ones.
struct ReplayComparison {
  std::uint64_t samples = 0;
  std::uint64_t differing = 0;  ///< samples whose tau (any bit) or status differs
  std::uint64_t first = 0;      ///< the first differing sample (when differing > 0)
  double first_t = 0.0;         ///< [s] its time
  double max_abs_difference = 0.0;  ///< max over samples and joints of |Δτ| [N·m]
  std::uint64_t status_differing = 0;  ///< samples whose Status differs
};

/// The replayed commands of every sample, row k = sample k (for the CSV), when `taus` is set.
ReplayComparison replay_controller(const Registry& registry, const ReplayFile& file,
                                   const ReplayOptions& options, Matrix* taus = nullptr,
                                   std::vector<Status>* statuses = nullptr);

/// The whole command; returns the exit status: 0 reproduced bit for bit, 1 the commands differ,
/// 2 bad input (a bad replay file, scenario or --set), with one message on `err`.
int run_replay(const Registry& registry, const ReplayOptions& options, std::ostream& out,
               std::ostream& err);

/// The header of `controller`'s replay file in a run of `scenario` (app/output/run_scenario.cpp,
/// campaigns): its text, overrides, name, type, timing and initial state.
ReplayHeader replay_header(const Scenario& scenario, const std::string& controller);

}  // namespace robosmc::app
