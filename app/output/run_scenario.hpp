#pragma once
/// \file
/// Runs a scenario into an output folder: what `robosmc run` does, and what the reproductions and
/// `robosmc compare` call for each of their scenarios. The runs come back typed (ScenarioRuns);
/// summary.json is what is written for other programs, never read back.

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/output/output_folder.hpp"
#include "app/scenario/registry.hpp"
#include "app/scenario/scenario.hpp"
#include "robosmc/sim/simulator.hpp"

namespace robosmc::app {

struct RunOptions {
  std::string scenario;
  std::string out_dir;  ///< empty = out/<scenario name>/ (its rules: staged_folder.hpp)
  std::vector<std::string> controllers;
  std::vector<std::string> overrides;
  bool quiet = false;  ///< no table on stdout
  /// `--record`: also write `<controller>.replay` per run (app/output/replay_file.hpp).
  bool record = false;
  /// Keep each run's time series in the ScenarioRuns handed back; otherwise a run's log is
  /// dropped once its CSV is written, so a scenario holds one log at a time.
  bool keep_logs = false;
  /// Called with summary.json's document before it is written, e.g. to add a paper's values.
  std::function<void(nlohmann::json& summary)> annotate;
};

/// One controller's run of a scenario.
struct ControllerRun {
  std::string controller;    ///< its name in the scenario
  RunResult result;          ///< its log empty unless the caller kept the logs
  Eigen::Index samples = 0;  ///< samples run (the log's rows, also when the log was dropped)
};

/// The runs of one scenario, in the scenario's order, with what the tables print about it.
struct ScenarioRuns {
  std::string scenario;  ///< the scenario's name
  std::string plant;     ///< the plant model's name (summary.json's "plant")
  Eigen::Index dof = 0;
  double sample_time = 0.0;  ///< [s]
  double duration = 0.0;     ///< [s]
  std::vector<ControllerRun> runs;

  /// The run of the controller named `controller`, or nullptr.
  const RunResult* find(std::string_view controller) const;
};

/// Runs every controller of `scenario`, in order. With a folder, adds each run to it (its CSV
/// and summary entry); the caller may add to the summary and then calls folder->finish().
/// Without `keep_logs`, each run's log is dropped after it was written. With `record` and a
/// folder, each run's replay file goes into the folder too.
ScenarioRuns run_controllers(Scenario& scenario, OutputFolder* folder = nullptr,
                             bool keep_logs = true, bool record = false);

/// Runs a scenario, prints the metrics table to `out`, writes summary.json and the CSVs into a
/// staging folder moved into place at the end (nothing is left on bad input or failure).
/// Returns the exit status (2 for bad input, with one message on `err`, also for an output folder
/// robosmc may not write; 1 for a failure). `runs` receives the runs when non-null (for
/// `compare`).
int run_scenario(const Registry& registry, const RunOptions& options, std::ostream& out,
                 std::ostream& err, ScenarioRuns* runs = nullptr);

/// Prints the metrics table of a scenario's runs (what `robosmc run` prints).
void print_summary_table(const ScenarioRuns& runs, std::ostream& out);

}  // namespace robosmc::app
