#include "app/output/run_scenario.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/output/output_folder.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"

namespace robosmc::app {
namespace {

std::string fixed(const nlohmann::json& v, int precision = 4, bool scientific = true) {
  if (!v.is_number()) return "-";
  std::ostringstream os;
  const double x = v.get<double>();
  if (scientific) {
    os << std::scientific << std::setprecision(precision - 1) << x;
  } else {
    os << std::fixed << std::setprecision(precision) << x;
  }
  return os.str();
}

double max_of(const nlohmann::json& a) {
  double m = 0.0;
  for (const auto& v : a)
    if (v.is_number()) m = std::max(m, v.get<double>());
  return m;
}

}  // namespace

void print_summary_table(const nlohmann::json& s, std::ostream& out) {
  out << "scenario " << s["scenario"].get<std::string>() << ": plant " << s["plant"].get<std::string>()
      << ", " << s["dof"].get<int>() << " dof, h = " << s["sample_time"].get<double>()
      << " s, duration " << s["duration"].get<double>() << " s\n";
  out << std::left << std::setw(22) << "controller" << std::setw(10) << "status" << std::right
      << std::setw(13) << "rms|e| rad" << std::setw(13) << "max MAE rad" << std::setw(13)
      << "max|e| rad" << std::setw(13) << "final|e|" << std::setw(14) << "chatter Nm/s"
      << std::setw(13) << "energy" << std::setw(10) << "sat %" << '\n';
  for (const auto& run : s["runs"]) {
    const auto& m = run["metrics"];
    long saturated = 0;
    for (const auto& v : run["saturated_samples"]) saturated = std::max(saturated, v.get<long>());
    const double samples = std::max<double>(1.0, run["samples"].get<double>());
    out << std::left << std::setw(22) << run["controller"].get<std::string>() << std::setw(10)
        << run["status"].get<std::string>() << std::right << std::setw(13) << fixed(m["rms_norm"])
        << std::setw(13) << fixed(max_of(m["mae"])) << std::setw(13) << fixed(max_of(m["max_abs"]))
        << std::setw(13) << fixed(max_of(m["final_abs"])) << std::setw(14)
        << fixed(max_of(m["chattering"])) << std::setw(13) << fixed(m["control_energy"])
        << std::setw(10) << fixed(100.0 * static_cast<double>(saturated) / samples, 1, false) << '\n';
    if (run.contains("message")) out << "    " << run["message"].get<std::string>() << '\n';
  }
}

int run_scenario(const Registry& registry, const RunOptions& options, std::ostream& out,
                 std::ostream& err, nlohmann::json* summary_out) {
  Scenario sc;
  try {
    sc = load_scenario(options.scenario, registry, {options.overrides, options.controllers});
  } catch (const ScenarioError& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  const std::string dir = options.out_dir.empty() ? "out/" + sc.name : options.out_dir;
  std::optional<OutputFolder> folder;
  try {
    folder.emplace(dir, sc);
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitBadInput;
  }
  nlohmann::json summary;
  try {
    for (auto& [name, controller] : sc.controllers) folder->add(name, sc.simulator.run(*controller));
    folder->finish();
    summary = folder->summary();
  } catch (const std::exception& e) {
    err << "robosmc: " << e.what() << '\n';
    return kExitFailure;
  }
  if (!options.quiet) {
    print_summary_table(summary, out);
    out << "outputs in " << dir << "/\n";
  }
  if (summary_out) *summary_out = summary;
  return kExitOk;
}

}  // namespace robosmc::app
