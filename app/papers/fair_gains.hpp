#pragma once
/// \file
/// `robosmc reproduce PAPER --tuned`: a paper's comparison re-asked at fair gains. A study file
/// (scenarios/tuning/<paper>_fair_gains.yaml, docs/tuning.md) names the paper's scenario, the
/// controllers compared, one objective file and one budget; each controller is tuned by
/// `robosmc tune` under that budget on that objective's training draws, then every controller at
/// the paper's gains and at its tuned gains runs on the objective's held-out draws (one campaign,
/// so the draws are paired), and each of the study's claims is decided draw by draw at both sets
/// of gains, side by side.
///
/// What it writes, under the paper's reproduction folder:
///   fair_gains/tune/<controller>/    tune.json and tune.sqlite of each search (a rerun resumes it)
///   fair_gains/scenario.yaml         the paper's scenario with every controller twice: at the
///                                    paper's gains and as <controller>_tuned
///   fair_gains/campaign.yaml         the held-out draws of that scenario
///   fair_gains/ensemble/             the campaign's records and statistics
///   fair_gains/fair_gains.json       gains, scores, held-out metrics and the verdicts

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/papers/ensemble.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// One claim of a study, decided per held-out draw on `metric` (lower is better).
struct FairGainsClaim {
  enum class Kind {
    ordered,  ///< candidates[0] < candidates[1] < … (two candidates: "A lower than B")
    lowest,   ///< candidates[0] below every other candidate
  };
  std::string text;  ///< what the paper says, in words
  Kind kind = Kind::ordered;
  std::vector<std::string> candidates;  ///< controller names of the scenario
  std::string metric = "rms_norm";      ///< a campaign record metric (docs/campaigns.md)
  int joint = 0;                        ///< 0: the run's aggregate
};

struct FairGainsStudy {
  std::string file;       ///< the study file
  std::string name, description;
  std::string scenario;   ///< resolved against the study file
  std::string objective;  ///< resolved against the study file
  std::uint64_t budget = 0;  ///< closed-loop runs per controller
  std::uint64_t seed = 1;    ///< the optimizer's
  std::vector<std::string> controllers;
  std::vector<std::string> metrics;  ///< printed per controller (the claims' metrics first)
  std::vector<FairGainsClaim> claims;
};

/// Reads and checks a study file: its scenario loads with each controller, each controller's type
/// declares tunable gains, the objective loads, every claim names controllers of the study and a
/// known metric. Throws ScenarioError naming the file, the key and the rule.
FairGainsStudy load_fair_gains_study(const std::string& path, const Registry& registry);

/// The metrics a claim or a table may name (those of every campaign record).
const std::vector<std::string>& fair_gains_metrics();

/// Runs the study `study_file` (a path under the bundled data) into options.out_dir/fair_gains:
/// tunes, runs the held-out campaign, prints the table and the verdicts. options.budget > 0
/// replaces the study's budget; options.draws > 0 the held-out draws of the verdicts (the tune's
/// own held-out judgement keeps the objective's). Returns an exit status.
int reproduce_fair_gains(const std::string& paper, const std::string& study_file,
                         const ReproduceOptions& options, std::ostream& out, std::ostream& err);

/// The same for a study already loaded (or built: `robosmc compare --tuned`), into `folder`;
/// `command` names the caller in messages and files. `result` receives fair_gains.json's content.
int run_fair_gains(const FairGainsStudy& study, const std::string& folder,
                   const ReproduceOptions& options, const std::string& command, std::ostream& out,
                   std::ostream& err, nlohmann::json* result = nullptr);

/// Whether `type` is a controller type of `registry` that declares tunable gains.
bool declares_tunable_gains(const Registry& registry, const std::string& type);

}  // namespace robosmc::app
