// `robosmc compare --tuned`: the controller x plant matrix re-asked at fair gains, one
// fair-gains study per plant (app/papers/fair_gains.hpp) built from the compare scenario.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "app/output/staged_folder.hpp"
#include "app/output/table.hpp"
#include "app/papers/compare.hpp"
#include "app/papers/fair_gains.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/limits.hpp"
#include "app/tune/search_space.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// the plant's objective: one scale for every controller, the lowest ||e||_RMS at the scenario's
// gains (so the best untuned controller scores 1 in ||e||), plus the saturated share; a failed
// run scores 100 times the worst start's score, so that no search prefers failing
std::string objective_text(double scale, const std::string& from, double failure) {
  return "# written by robosmc compare --tuned: ||e||_RMS on one scale for every controller on\n"
         "# this plant, the lowest at the scenario's gains (" +
         from + "), plus the saturated share; a failed run scores 100 x the worst start's\n" +
         "# score (||e||_RMS / scale + 1); noise seeds as draws\n" +
         "weights: {rms: 1.0, chattering: 0.0, energy: 0.0, saturation: 1.0, failure: " +
         format_general(failure, 4) + "}\n" +
         "scales: {rms: " + format_general(scale, 17) + "}\n" +
         "training: {draws: 4, seed: 1}\nheld_out: {draws: 10, seed: 1001}\n" +
         "list_gains: one_factor\n";
}

}  // namespace

int run_compare_tuned(const CompareOptions& options, const std::vector<CompareEntry>& entries,
                      const std::vector<std::string>& files, std::ostream& out,
                      std::ostream& err) {
  ReproduceOptions ro;
  ro.jobs = options.jobs;
  ro.budget = options.budget;
  nlohmann::json plants = nlohmann::json::array();
  out << "\nrobosmc compare --tuned: on each plant every controller that declares tunable gains, "
         "tuned with "
      << options.budget << " closed-loop runs (docs/tuning.md)\n";
  for (const auto& file : files) {
    const std::string stem = fs::path(file).stem().string();
    const YAML::Node scenario = YAML::LoadFile(file);
    const std::string name = scenario["name"].as<std::string>();
    FairGainsStudy study;
    study.name = name + "_fair_gains";
    study.scenario = file;
    study.budget = options.budget;
    study.metrics = {"rms_norm", "saturation"};
    std::vector<std::string> left_out, diverged, unsearchable;
    double best = INFINITY, worst = 0.0;
    std::string best_name;
    for (const YAML::Node& c : scenario["controllers"]) {
      const std::string controller = c["name"].as<std::string>();
      if (!declares_tunable_gains(registry(), c["type"].as<std::string>(""))) {
        left_out.push_back(controller);
        continue;
      }
      // a gain whose relative range is empty (a start of 0: the siso axis's PD has kd = 0)
      // cannot be searched without an absolute range: left out, with the tuner's reason
      try {
        TuneOptions probe;
        probe.scenario = file;
        probe.controller = controller;
        TuneObjective one_factor;
        one_factor.list_gains = TuneObjective::ListGains::one_factor;
        (void)search_space(registry(), probe, one_factor, YAML::Clone(scenario));
      } catch (const ScenarioError& e) {
        unsearchable.push_back(controller + " (" + e.what() + ")");
        continue;
      }
      const auto e = std::find_if(entries.begin(), entries.end(), [&](const CompareEntry& x) {
        return x.scenario == name && x.controller == controller;
      });
      // a search starts from gains that run: one that diverged at the scenario's is left out
      if (e == entries.end() || e->status != "ok" || !std::isfinite(e->rms_norm)) {
        diverged.push_back(controller);
        continue;
      }
      study.controllers.push_back(controller);
      worst = std::max(worst, e->rms_norm);
      if (e->rms_norm < best) {
        best = e->rms_norm;
        best_name = controller;
      }
    }
    if (study.controllers.size() < 2 || !std::isfinite(best)) {
      out << "  " << stem << ": fewer than two tunable controllers that run; skipped\n";
      continue;
    }
    // one claim per controller: it is the lowest of them all
    for (const auto& c : study.controllers) {
      FairGainsClaim claim;
      claim.text = c + " has the lowest ||e||_RMS on " + stem;
      claim.kind = FairGainsClaim::Kind::lowest;
      claim.candidates = {c};
      for (const auto& other : study.controllers)
        if (other != c) claim.candidates.push_back(other);
      study.claims.push_back(claim);
    }
    const fs::path dir = fs::path(options.out_dir) / "tuned" / stem;
    nlohmann::json result;
    try {
      check_output_target(dir.string());
      fs::create_directories(dir);
      std::ofstream(dir / kOutputMarker) << "robosmc compare --tuned\n";
      study.objective = (dir / "objective.yaml").string();
      write_file_atomic(study.objective,
                        objective_text(best, best_name + ": " + format_general(best, 4) + " rad",
                                       std::ceil(100.0 * (worst / best + 1.0))));
    } catch (const std::exception& e) {
      err << "robosmc compare --tuned: " << e.what() << '\n';
      return kExitBadInput;
    }
    out << "\n== " << stem << " (" << study.controllers.size() << " tunable controllers";
    if (!left_out.empty()) {
      out << "; not tunable, left out:";
      for (const auto& c : left_out) out << ' ' << c;
    }
    if (!diverged.empty()) {
      out << "; not ok at the scenario's gains, left out:";
      for (const auto& c : diverged) out << ' ' << c;
    }
    for (const auto& c : unsearchable) out << "; no search space, left out: " << c;
    out << ")\n";
    if (const int status =
            run_fair_gains(study, dir.string(), ro, "robosmc compare --tuned", out, err, &result))
      return status;
    result["plant"] = stem;
    result["not_tunable"] = left_out;
    result["not_ok_at_scenario_gains"] = diverged;
    result["no_search_space"] = unsearchable;
    plants.push_back(result);
  }
  try {
    write_file_atomic((fs::path(options.out_dir) / "compare_tuned.json").string(),
                      nlohmann::json{{"budget", options.budget}, {"plants", plants}}.dump(1) +
                          "\n");
  } catch (const std::exception& e) {
    err << "robosmc compare --tuned: " << e.what() << '\n';
    return kExitFailure;
  }
  out << "\nwrote " << (fs::path(options.out_dir) / "compare_tuned.json").string() << "\n";
  return kExitOk;
}

}  // namespace robosmc::app
