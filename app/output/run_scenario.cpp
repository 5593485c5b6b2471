#include "app/output/run_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/output/replay.hpp"
#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/scenario/exit_status.hpp"

namespace robosmc::app {
namespace {

// 4 significant digits; a non-finite value (null in summary.json) as "-"
std::string cell(double v) {
  return std::isfinite(v) ? format_scientific(v, 4) : "-";
}

// max of the finite entries and 0
double max_of(const Vector& v) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i])) m = std::max(m, v[i]);
  return m;
}

}  // namespace

const RunResult* ScenarioRuns::find(std::string_view controller) const {
  for (const ControllerRun& r : runs)
    if (r.controller == controller) return &r.result;
  return nullptr;
}

ScenarioRuns run_controllers(Scenario& sc, OutputFolder* folder, bool keep_logs, bool record) {
  ScenarioRuns out;
  out.scenario = sc.name;
  out.plant = sc.plant_name;
  out.dof = sc.dof;
  out.sample_time = sc.simulator.params().sample_time;
  out.duration = sc.simulator.params().duration;
  for (auto& [name, controller] : sc.controllers) {
    std::optional<ReplayRecorder> recorder;
    if (record && folder) recorder.emplace(replay_header(sc, name));
    ControllerRun& run = out.runs.emplace_back(
        ControllerRun{name, sc.simulator.run(*controller, recorder ? &*recorder : nullptr)});
    run.samples = run.result.log.data.rows();
    if (folder) {
      nlohmann::json& entry = folder->add(name, run.result);
      if (recorder) {
        const std::string file = name + ".replay";
        write_file_atomic((std::filesystem::path(folder->dir()) / file).string(),
                          recorder->file_bytes());
        entry["replay"] = file;
      }
    }
    if (!keep_logs) run.result.log = RunLog{};
  }
  return out;
}

void print_summary_table(const ScenarioRuns& s, std::ostream& out) {
  out << "scenario " << s.scenario << ": plant " << s.plant << ", " << s.dof
      << " dof, h = " << s.sample_time << " s, duration " << s.duration << " s\n";
  // the controller column as wide as the longest name, with at least one space after it
  std::size_t name_width = 22;
  for (const auto& run : s.runs) name_width = std::max(name_width, run.controller.size() + 1);
  const Table table({{"controller", name_width},
                     {"status", 10},
                     {"rms|e| rad", 13, Align::right},
                     {"max MAE rad", 13, Align::right},
                     {"max|e| rad", 13, Align::right},
                     {"final|e|", 13, Align::right},
                     {"chatter Nm/s", 14, Align::right},
                     {"energy", 13, Align::right},
                     {"sat %", 10, Align::right}});
  table.header(out);
  for (const auto& [controller, r, run_samples] : s.runs) {
    const Metrics& m = r.metrics;
    const long saturated =
        r.saturated_samples.size() ? std::max(0, r.saturated_samples.maxCoeff()) : 0;
    const double samples = std::max<double>(1.0, static_cast<double>(run_samples));
    table.row(out, {controller, std::string(to_string(r.status)), cell(m.rms_norm),
                    cell(max_of(m.mae)), cell(max_of(m.max_abs)), cell(max_of(m.final_abs)),
                    cell(max_of(m.chattering)), cell(m.control_energy),
                    format_fixed(100.0 * static_cast<double>(saturated) / samples, 1)});
    if (!r.message.empty()) out << "    " << r.message << '\n';
  }
}

int run_scenario(const Registry& registry, const RunOptions& options, std::ostream& out,
                 std::ostream& err, ScenarioRuns* runs_out) {
  Scenario sc;
  try {
    sc = load_scenario(options.scenario, registry, {options.overrides, options.controllers});
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  // the outputs go to a staging folder, moved into place once all are written
  const std::string dir = options.out_dir.empty() ? "out/" + sc.name : options.out_dir;
  std::optional<StagedFolder> staged;
  std::optional<OutputFolder> folder;
  try {
    staged.emplace(dir);
    folder.emplace(staged->path(), sc);
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  ScenarioRuns runs;
  try {
    runs = run_controllers(sc, &*folder, options.keep_logs, options.record);
    if (options.annotate) options.annotate(folder->summary());
    folder->finish();
    staged->commit();
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitFailure;
  }
  if (!options.quiet) {
    print_summary_table(runs, out);
    out << "outputs in " << dir << "/\n";
  }
  if (runs_out) *runs_out = std::move(runs);
  return kExitOk;
}

}  // namespace robosmc::app
