#pragma once
/// \file
/// Output files of `robosmc run` (the command-line contract): summary.json and one CSV per run,
/// each written to a temporary file and renamed, so a reader never sees a half-written file.

#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "app/scenario/scenario.hpp"
#include "robosmc/sim/simulator.hpp"

namespace robosmc::app {

/// Writes `content` to `path` through a temporary file in the same folder and a rename.
void write_file_atomic(const std::string& path, const std::string& content);
/// The same with the content written by `write` into the temporary file's stream.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// The git commit the binary was built from ("…-dirty" with local changes; "unknown").
const char* git_commit();

/// The manifest: version, commit, scenario sha256, seed, compiler, build type, MuJoCo version.
nlohmann::json manifest(const Scenario& scenario);

/// summary.json's "log": the rate the time series were logged at [Hz], the stride [samples]
/// and the format.
nlohmann::json log_json(const Scenario& scenario);

/// summary.json without its runs: scenario, plant, dof, timing, integrator, log and manifest.
nlohmann::json summary_document(const Scenario& scenario);

/// One run's entry of summary.json.
nlohmann::json run_entry(const std::string& controller, const RunResult& result,
                         const std::string& timeseries_file);

/// summary.json's "guards" of a run: every Status other than ok that update() reported at least
/// once, as {"count": samples, "first_t": the first one's t [s]} (docs/scenarios.md).
nlohmann::json status_counts_json(const StatusCounts& counts);

/// Metrics as JSON: vectors as arrays; NaN (e.g. a settling time never reached) as null.
nlohmann::json metrics_json(const Metrics& metrics);

/// An output folder's summary.json read back (by `robosmc report` and `plot`), checked like a
/// scenario: at most kMaxInputBytes, valid JSON, and every key robosmc reads of the right type
/// (runs a list of objects, each controller and timeseries a file name, samples a whole number,
/// metrics numbers, lists of numbers or null, figures as written). Throws ScenarioError (bad
/// input: exit 2) naming the file, the key and what was expected.
nlohmann::json read_summary_file(const std::string& path);

/// One output folder, as `robosmc run` writes it and `robosmc report` reads it:
/// `<controller>.csv.zst` (or `.csv`: the scenario's log_format) per run, `scenario.yaml` (a copy
/// of the scenario file, headed by where it came from and the --set overrides) and
/// `summary.json`, written last, so a folder with a summary.json is complete. Every file goes
/// through write_file_atomic.
class OutputFolder {
 public:
  /// Creates `dir` (throws std::runtime_error when it cannot).
  OutputFolder(std::string dir, const Scenario& scenario);

  /// Writes the run's time series (every stride-th sample) and adds its entry to the summary;
  /// returns that entry, so a caller may add to it (e.g. statistics over seeds) before finish().
  nlohmann::json& add(const std::string& controller, const RunResult& result);

  nlohmann::json& summary() noexcept { return summary_; }
  const std::string& dir() const noexcept { return dir_; }

  /// Writes scenario.yaml and summary.json.
  void finish();

 private:
  std::string dir_;
  std::string scenario_copy_;
  nlohmann::json summary_;
  LogSettings log_;
  long stride_ = 1;  // samples per logged row
};

}  // namespace robosmc::app
