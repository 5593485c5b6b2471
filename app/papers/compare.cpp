#include "app/papers/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/papers/catalog.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "app/scenario/bundled_data.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string bundled_dir() { return bundled_path("scenarios/compare"); }

// max over joints; NaN if any is NaN or null (a diverged run's metrics are null)
double max_of(const nlohmann::json& values) {
  if (values.is_number()) return values.get<double>();
  if (!values.is_array() || values.empty()) return kNaN;
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& v : values) {
    if (!v.is_number()) return kNaN;
    m = std::max(m, v.get<double>());
  }
  return m;
}

// max |tau_j| over the rows of a run's CSV (the logged torque)
double max_abs_torque(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) return kNaN;
  std::vector<std::size_t> columns;
  {
    std::stringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i)
      if (name.rfind("tau_", 0) == 0) columns.push_back(i);
  }
  double m = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::size_t next = 0;
    for (std::size_t i = 0; std::getline(row, cell, ',') && next < columns.size(); ++i) {
      if (i != columns[next]) continue;
      ++next;
      const double v = std::strtod(cell.c_str(), nullptr);
      if (!std::isfinite(v)) return kNaN;
      m = std::max(m, std::abs(v));
    }
  }
  return m;
}

std::string cell(double v, bool diverged) {
  if (diverged) return "DIVERGED";
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3e", v);
  return buf;
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

void print_matrix(const std::vector<CompareEntry>& entries, std::ostream& out) {
  std::size_t wc = 10;
  for (const auto& e : entries) wc = std::max(wc, e.controller.size() + 1);
  std::string last;
  for (const auto& e : entries) {
    if (e.scenario != last) {
      last = e.scenario;
      out << "\n" << e.scenario << " (plant " << e.plant << ")\n"
          << pad("controller", wc) << pad("|e|_RMS", 11) << pad("MAE max", 11)
          << pad("chatter max", 12) << pad("max|tau|", 11) << "sat.\n";
    }
    const bool diverged = e.status == "diverged";
    char sat[16];
    std::snprintf(sat, sizeof(sat), "%.0f%%", 100.0 * e.saturated_share);
    out << pad(e.controller, wc) << pad(cell(e.rms_norm, diverged), 11)
        << pad(cell(e.mae_max, diverged), 11) << pad(cell(e.chattering_max, diverged), 12)
        << pad(cell(e.max_abs_tau, diverged), 11) << (diverged ? "-" : sat);
    if (!diverged && e.status != "ok") out << "  (" << e.status << ")";
    out << "\n";
  }
}

std::string to_csv(const std::vector<CompareEntry>& entries) {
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
  const auto files = compare_scenarios(options.scenario_dir);
  if (files.empty()) {
    err << "robosmc compare: no scenario files in "
        << (options.scenario_dir.empty() ? bundled_dir() : options.scenario_dir) << "\n";
    return 2;
  }
  std::vector<CompareEntry> entries;
  std::vector<nlohmann::json> scenarios;
  std::size_t selected = 0;
  for (const auto& file : files) {
    const std::string stem = fs::path(file).stem().string();
    if (!options.plants.empty() &&
        std::find(options.plants.begin(), options.plants.end(), stem) == options.plants.end())
      continue;
    ++selected;
    RunOptions run;
    run.scenario = file;
    run.out_dir = (fs::path(options.out_dir) / stem).string();
    run.quiet = true;
    nlohmann::json summary;
    if (const int rc = run_scenario(registry(), run, out, err, &summary); rc != 0) return rc;
    scenarios.push_back({{"scenario", summary.value("scenario", stem)},
                         {"file", fs::path(file).filename().string()},
                         {"plant", summary.value("plant", "")},
                         {"sample_time", summary.value("sample_time", 0.0)},
                         {"duration", summary.value("duration", 0.0)},
                         {"output", stem}});
    for (const auto& r : summary.at("runs")) {
      CompareEntry e;
      e.scenario = summary.value("scenario", stem);
      e.plant = summary.value("plant", "");
      e.controller = r.at("controller").get<std::string>();
      e.status = r.value("status", "");
      const auto& m = r.at("metrics");
      e.rms_norm = m.at("rms_norm").is_number() ? m.at("rms_norm").get<double>() : kNaN;
      e.mae_max = max_of(m.at("mae"));
      e.chattering_max = max_of(m.at("chattering"));
      e.max_abs_tau = max_abs_torque(fs::path(run.out_dir) / r.value("timeseries", ""));
      const double samples = r.value("samples", 0.0);
      e.saturated_share =
          samples > 0 ? max_of(r.at("saturated_samples")) / samples : kNaN;
      entries.push_back(e);
    }
  }
  if (selected == 0) {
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
    write_file_atomic((fs::path(options.out_dir) / "compare.json").string(),
                      to_json(entries, scenarios).dump(1) + "\n");
    write_file_atomic((fs::path(options.out_dir) / "compare.csv").string(), to_csv(entries));
  } catch (const std::exception& e) {
    err << "robosmc compare: " << e.what() << "\n";
    return 2;
  }
  out << "\nwrote " << (fs::path(options.out_dir) / "compare.json").string() << " and "
      << (fs::path(options.out_dir) / "compare.csv").string() << "\n";
  if (options.report) {
    if (!gnuplot_available()) {
      out << "no report: gnuplot is not installed (the figures need it)\n";
    } else {
      try {
        out << "report: " << write_report(options.out_dir) << "\n";
      } catch (const std::exception& e) {
        err << "robosmc compare: report: " << e.what() << "\n";
        return 1;
      }
    }
  }
  if (result) *result = std::move(entries);
  return 0;
}

}  // namespace robosmc::app
