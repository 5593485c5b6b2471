#include "app/papers/compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/papers/catalog.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "app/scenario/bundled_data.hpp"
#include "app/tune/tuner.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string bundled_dir() { return bundled_path("scenarios/compare"); }

// max over joints; NaN if any is not finite (null in summary.json: a diverged run's metrics)
double max_of(const Vector& values) {
  if (values.size() == 0 || !values.allFinite()) return kNaN;
  return values.maxCoeff();
}

// max |tau_j| over the samples of a run's log (the logged torque); NaN if one is not finite
double max_abs_torque(const RunLog& log) {
  double m = 0.0;
  for (std::size_t j = 0; j < log.columns.size(); ++j) {
    if (log.columns[j].rfind("tau_", 0) != 0) continue;
    const auto tau = log.data.col(static_cast<Eigen::Index>(j));
    if (!tau.allFinite()) return kNaN;
    if (tau.size()) m = std::max(m, tau.cwiseAbs().maxCoeff());
  }
  return m;
}

std::string cell(double v, bool diverged) {
  if (diverged) return "DIVERGED";
  if (!std::isfinite(v)) return "n/a";
  return format_scientific(v, 4);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

void print_matrix(const std::vector<CompareEntry>& entries, std::ostream& out) {
  std::size_t wc = 10;
  for (const auto& e : entries) wc = std::max(wc, e.controller.size() + 1);
  // each cell padded to its width and followed by at least one space
  const Table table({{"controller", wc - 1, Align::left, " "},
                     {"|e|_RMS", 10, Align::left, " "},
                     {"MAE max", 10, Align::left, " "},
                     {"chatter max", 11, Align::left, " "},
                     {"max|tau|", 10, Align::left, " "},
                     {"sat."}});
  std::string last;
  for (const auto& e : entries) {
    if (e.scenario != last) {
      last = e.scenario;
      out << "\n" << e.scenario << " (plant " << e.plant << ")\n";
      table.header(out);
    }
    const bool diverged = e.status == "diverged";
    std::string sat = diverged ? "-" : format_fixed(100.0 * e.saturated_share, 0) + "%";
    if (!diverged && e.status != "ok") sat += "  (" + e.status + ")";
    table.row(out, {e.controller, cell(e.rms_norm, diverged), cell(e.mae_max, diverged),
                    cell(e.chattering_max, diverged), cell(e.max_abs_tau, diverged), sat});
  }
}

std::string matrix_csv(const std::vector<CompareEntry>& entries) {
  std::ostringstream s;
  s.precision(10);
  s << "scenario,plant,controller,status,rms_norm,mae_max,chattering_max,max_abs_tau,"
       "saturated_share\n";
  auto num = [](double v) {
    std::ostringstream n;
    n.precision(10);
    if (std::isfinite(v)) n << v;
    return n.str();
  };
  for (const auto& e : entries)
    s << e.scenario << ',' << e.plant << ',' << e.controller << ',' << e.status << ','
      << num(e.rms_norm) << ',' << num(e.mae_max) << ',' << num(e.chattering_max) << ','
      << num(e.max_abs_tau) << ',' << num(e.saturated_share) << '\n';
  return s.str();
}

nlohmann::json to_json(const std::vector<CompareEntry>& entries,
                       const std::vector<nlohmann::json>& scenarios) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& e : entries)
    rows.push_back({{"scenario", e.scenario},
                    {"plant", e.plant},
                    {"controller", e.controller},
                    {"status", e.status},
                    {"rms_norm", number_or_null(e.rms_norm)},
                    {"mae_max", number_or_null(e.mae_max)},
                    {"chattering_max", number_or_null(e.chattering_max)},
                    {"max_abs_tau", number_or_null(e.max_abs_tau)},
                    {"saturated_share", number_or_null(e.saturated_share)}});
  return {{"what",
           "per plant: the same reference, sample time, noise sequence and disturbance for every "
           "controller; every model-based controller uses the plant's own model except "
           "ffotsmc_spo (a diagonal M_o, C_o read off the plant, see each scenario file)"},
          {"units", {{"rms_norm", "rad"}, {"mae_max", "rad"}, {"chattering_max", "N m/s"},
                     {"max_abs_tau", "N m"}, {"saturated_share", "-"}}},
          {"scenarios", scenarios},
          {"matrix", rows}};
}

}  // namespace

std::vector<std::string> compare_scenarios(const std::string& dir) {
  const fs::path root = dir.empty() ? fs::path(bundled_dir()) : fs::path(dir);
  std::vector<std::string> files;
  if (!fs::is_directory(root)) return files;
  for (const auto& f : fs::directory_iterator(root))
    if (f.path().extension() == ".yaml") files.push_back(f.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

int run_compare(const CompareOptions& options, std::ostream& out, std::ostream& err,
                std::vector<CompareEntry>* result) {
  if (options.tuned && (options.budget < 1 || options.budget > kMaxTuneBudget)) {
    err << "robosmc compare: --budget " << options.budget << ": must be in [1, "
        << kMaxTuneBudget << "] closed-loop runs\n";
    return 2;
  }
  if (options.jobs < 1) {
    err << "robosmc compare: --jobs " << options.jobs << ": expected at least 1\n";
    return 2;
  }
  const auto files = compare_scenarios(options.scenario_dir);
  if (files.empty()) {
    err << "robosmc compare: no scenario files in "
        << (options.scenario_dir.empty() ? bundled_dir() : options.scenario_dir) << "\n";
    return 2;
  }
  // every output goes to a staging folder, moved into place when all is written
  std::optional<StagedFolder> staged;
  try {
    staged.emplace(options.out_dir);
  } catch (const ScenarioError& e) {
    err << "robosmc compare: " << e.what() << "\n";
    return 2;
  }
  const fs::path dir = staged->path();
  std::vector<CompareEntry> entries;
  std::vector<nlohmann::json> scenarios;
  std::vector<std::string> selected_files;
  for (const auto& file : files) {
    const std::string stem = fs::path(file).stem().string();
    if (!options.plants.empty() &&
        std::find(options.plants.begin(), options.plants.end(), stem) == options.plants.end())
      continue;
    selected_files.push_back(file);
    RunOptions run;
    run.scenario = file;
    run.out_dir = (dir / stem).string();
    run.quiet = true;
    run.overrides = options.overrides;
    ScenarioRuns runs;
    run.keep_logs = true;  // max |tau| is read from each run's log
    if (const int rc = run_scenario(registry(), run, out, err, &runs); rc != 0) return rc;
    scenarios.push_back({{"scenario", runs.scenario},
                         {"file", fs::path(file).filename().string()},
                         {"plant", runs.plant},
                         {"sample_time", runs.sample_time},
                         {"duration", runs.duration},
                         {"output", stem}});
    for (const auto& [controller, r, run_samples] : runs.runs) {
      CompareEntry e;
      e.scenario = runs.scenario;
      e.plant = runs.plant;
      e.controller = controller;
      e.status = std::string(to_string(r.status));
      e.rms_norm = std::isfinite(r.metrics.rms_norm) ? r.metrics.rms_norm : kNaN;
      e.mae_max = max_of(r.metrics.mae);
      e.chattering_max = max_of(r.metrics.chattering);
      e.max_abs_tau = max_abs_torque(r.log);
      const auto samples = static_cast<double>(run_samples);
      e.saturated_share =
          samples > 0 ? max_of(r.saturated_samples.cast<double>()) / samples : kNaN;
      entries.push_back(e);
    }
  }
  if (selected_files.empty()) {
    err << "robosmc compare: no scenario named";
    for (const auto& p : options.plants) err << " " << p;
    err << " (known:";
    for (const auto& f : files) err << " " << fs::path(f).stem().string();
    err << ")\n";
    return 2;
  }

  out << "robosmc compare: each plant's controllers share the reference, sample time, noise and\n"
         "disturbance; model-based laws use the plant's own model, ffotsmc_spo only a diagonal\n"
         "M_o, C_o read off it (scenarios/compare/*.yaml state the gains and the rule).\n";
  print_matrix(entries, out);
  try {
    write_file_atomic((dir / "compare.json").string(), to_json(entries, scenarios).dump(1) + "\n");
    write_file_atomic((dir / "compare.csv").string(), matrix_csv(entries));
  } catch (const std::exception& e) {
    err << "robosmc compare: " << e.what() << "\n";
    return 2;
  }
  bool report = false;
  if (options.report) {
    if (!gnuplot_available()) {
      out << "no report: gnuplot is not installed (the figures need it)\n";
    } else {
      try {
        (void)write_report(dir.string());
        report = true;
      } catch (const std::exception& e) {
        err << "robosmc compare: report: " << e.what() << "\n";
        return 1;
      }
    }
  }
  try {
    staged->commit();
  } catch (const std::exception& e) {
    err << "robosmc compare: " << e.what() << "\n";
    return 1;
  }
  out << "\nwrote " << (fs::path(options.out_dir) / "compare.json").string() << " and "
      << (fs::path(options.out_dir) / "compare.csv").string() << "\n";
  if (report) out << "report: " << (fs::path(options.out_dir) / "report.html").string() << "\n";
  const int status =
      options.tuned ? run_compare_tuned(options, entries, selected_files, out, err) : 0;
  if (result) *result = std::move(entries);
  return status;
}

}  // namespace robosmc::app
