#pragma once
/// \file
/// The reproductions' claims over an ensemble of runs instead of one run: a bundled campaign
/// (scenarios/campaigns/<paper>_*_ensemble.yaml: the paper's scenario run for many draws of its
/// noise seed or of a tiny initial-state perturbation) is run through the campaign room, and each
/// claim of the paper is decided draw by draw from the records; what is printed is the share of
/// draws in which it holds, with its Wilson interval ("holds in 83 % [75, 89] of 30 draws").
///
/// The verdict functions below are pure: a claim is evaluated per draw on the draw's metric
/// values (one vector per candidate, one entry per draw, in run order as
/// CampaignRecords::metric gives them), and the share is counted from those per-draw verdicts.
/// A draw where a value the claim needs is not finite (a failed run: the records' value is NaN,
/// and Ensemble::values makes every value of a run that did not end `ok` NaN) counts as a draw in
/// which the claim does NOT hold: a diverged controller is never "lower".

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/campaign/campaign_file.hpp"
#include "app/campaign/records.hpp"
#include "robosmc/stats/ensemble.hpp"

namespace robosmc::app {

/// `robosmc reproduce PAPER [--out DIR] [--jobs N] [--draws N]`.
struct ReproduceOptions {
  std::string out_dir;      ///< the paper's folder, e.g. out/reproduce/wang2020
  int jobs = 1;             ///< threads of the ensemble campaign
  std::uint64_t draws = 0;  ///< > 0: replaces the bundled campaign file's draws
  /// --log's scenario overrides (log_rate=full, log_format=csv): applied to every scenario whose
  /// runs go to an output folder
  std::vector<std::string> overrides;
  /// --tuned: the paper's fair-gains study instead of its reproduction (app/papers/fair_gains.hpp)
  bool tuned = false;
  std::uint64_t budget = 0;  ///< --budget with --tuned: > 0 replaces the study's
};

// ---- verdicts: pure functions of per-draw values ---------------------------------------------

/// One claim's verdict per draw: holds[d] is true when the claim holds in draw d.
using DrawVerdicts = std::vector<bool>;

/// values[c][d] = candidate c's metric in draw d, lower is better. The claim "values[0] <
/// values[1] < … < values[n−1]" (strictly) per draw; a draw with a non-finite value does not hold.
/// The draws are those of the shortest column.
DrawVerdicts ordered_in_draws(const std::vector<std::vector<double>>& values);

/// The claim "candidate 0 is strictly lowest": values[0][d] < values[c][d] for every c > 0.
DrawVerdicts lowest_in_draws(const std::vector<std::vector<double>>& values);

/// The claim "value <= bound" per draw, with one bound per draw (a NaN bound never holds).
DrawVerdicts at_most_in_draws(const std::vector<double>& values, const std::vector<double>& bounds);

/// The claim "every one of `claims` holds" per draw (the draws of the shortest).
DrawVerdicts all_in_draws(const std::vector<DrawVerdicts>& claims);

/// The share of draws in which the claim holds, with its Wilson interval at `level`.
stats::Proportion verdict_share(const DrawVerdicts& holds, double level = 0.95);

/// "holds in 83 % [75, 89] of 30 draws (25/30)" (stats::format_share: only the digits the CI
/// supports, so the count is given too: 1 of 200 prints as "0 % [0, 3]").
std::string holds_in(const stats::Proportion& share);

/// The mean of a few seeds' values as its bootstrap 95 % CI supports, then their spread:
/// "0.0100 [0.0087, 0.0114] sd 0.0023" (stats::format_estimate; the sd to two significant
/// digits). NaN values are left out; none finite → "—".
std::string mean_ci_sd(const std::vector<double>& values);

/// The mean alone, with the digits the same interval supports ("0.0100"); "—" as above.
std::string supported_mean(const std::vector<double>& values);

/// {claim, holds_in: successes, draws: trials, share, ci: [low, high], text: holds_in(share)}.
nlohmann::json claim_json(const std::string& claim, const stats::Proportion& share);

/// [low, high] of a confidence interval, a bound that is not finite as null.
nlohmann::json interval_json(const stats::Interval& interval);

// ---- running an ensemble ---------------------------------------------------------------------

struct EnsembleOptions {
  std::string campaign_file;  ///< a bundled campaign, or a copy (the tests shorten the runs)
  std::string out_dir;        ///< its campaign.sqlite and summary.json (an earlier one is replaced)
  int jobs = 1;
  std::uint64_t draws = 0;  ///< > 0: replaces the file's draws
  /// [s] wall time of one draw measured on this machine (the reproduction's own single run of
  /// the same scenario), for the printed estimate; NaN: no estimate
  double seconds_per_draw = std::numeric_limits<double>::quiet_NaN();
};

/// A finished ensemble: its campaign, its records and the bootstrap settings of the campaign file.
struct Ensemble {
  Campaign campaign;
  std::string folder;
  CampaignRecords records;
  stats::BootstrapOptions bootstrap;
  double seconds = 0.0;  ///< wall time of the campaign

  /// Draws recorded (runs of the campaign: one grid point).
  std::size_t draws() const;
  /// `metric`/`joint` of `controller` per run in run order, times `scale`; NaN where the run's
  /// result is not `ok` (diverged, non-finite, an error, an invalid draw).
  std::vector<double> values(const std::string& controller, const std::string& metric, int joint,
                             double scale = 1.0) const;
  /// The share of runs whose result for `controller` is `status` (e.g. "diverged").
  stats::Proportion status_share(const std::string& controller, const std::string& status) const;
  /// Run i's scenario value at the dotted `key` (e.g. "duration"), per run in run order: the
  /// base scenario with the campaign's edits of that run; NaN where it is not a number.
  std::vector<double> scenario_number(const std::string& key) const;
  /// The mean [CI] of `values` (stats::format_estimate over the finite ones, the campaign's
  /// bootstrap settings; "nan" when none is finite).
  std::string estimate(const std::vector<double>& values) const;
  /// The header of ensemble_json: campaign file, folder, draws, what is varied, records sha256.
  nlohmann::json json() const;
};

/// What a campaign varies, in words: "initial_state.q += normal(0, 1e-09) per element; seed per
/// draw" (the seed part says whether the noise seed changes from draw to draw).
std::string describe_draws(const Campaign& campaign);

/// Runs the campaign of `options` afresh (an earlier campaign.sqlite and summary.json in
/// out_dir are removed first, so the records are always this binary's), with its progress on
/// `err`; prints the expected time before and the wall time after on `out` (indented by
/// `indent`). Returns nullopt after printing the reason on `err`, with `status` set.
std::optional<Ensemble> run_ensemble(const EnsembleOptions& options, const std::string& indent,
                                     std::ostream& out, std::ostream& err, int& status);

/// Adds `ensemble` as the "ensemble" key of `output_folder`/summary.json (the reproduction's
/// single-run folder of the same scenario), so `robosmc report` lists the verdicts beside it; a
/// `further` ensemble (one the paper does not run: a variant, a study) is appended to its
/// "further_ensembles" list instead.
void record_ensemble(const std::string& output_folder, const nlohmann::json& ensemble,
                     bool further = false);

/// A paper's ensemble section (ensemble_wang2020 and the like): prints and returns the verdicts.
using EnsembleSection = int (*)(const EnsembleOptions&, std::ostream&, std::ostream&,
                                nlohmann::json*);

/// The ensemble step of `robosmc reproduce PAPER`: runs `section` on the bundled campaign
/// `campaign` (a path under the bundled data) into options.out_dir/ensemble with options' jobs and
/// draws, then records its verdicts in options.out_dir/`folder`/summary.json (the single run of
/// the same scenario). Errors go to `err` after "robosmc reproduce PAPER: ". Returns an exit status.
int reproduce_ensemble(const std::string& paper, const std::string& campaign,
                       const ReproduceOptions& options, double seconds_per_draw,
                       const std::string& folder, EnsembleSection section, std::ostream& out,
                       std::ostream& err);

/// The same for a further ensemble: into options.out_dir/`ensemble_dir`, its verdicts appended to
/// `folder`/summary.json's "further_ensembles".
int reproduce_further_ensemble(const std::string& paper, const std::string& campaign,
                               const ReproduceOptions& options, double seconds_per_draw,
                               const std::string& folder, const std::string& ensemble_dir,
                               EnsembleSection section, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
