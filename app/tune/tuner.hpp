#pragma once
/// \file
/// `robosmc tune`: a controller's gains chosen by a derivative-free optimizer (NLopt) to minimise
/// one objective averaged over a training set of draws, then judged on held-out draws it never saw
/// (docs/tuning.md). Fair by construction: every controller gets the same budget (closed-loop
/// runs), the same objective and the same training draws.
///
/// The search space. Each gain a controller type declares tunable (TunableGain, beside its keys
/// in the registry) is one dimension per number the scenario gives it: a scalar is one dimension
/// (shared by every joint, as the scenario shares it), a list one per element. Its range is the
/// declared one — factors of the scenario's value, or absolute — or the objective file's; log-scale
/// dimensions are searched in log(x). The optimizer sees the unit cube.
///
/// The objective of one run, with the weights w of the objective file and m̄⁰ its scales (by
/// default the means of the starting gains over the training draws: the terms are then
/// dimensionless and 1 at the start):
/// \f[ J = w_e \frac{\|e\|_{RMS}}{\bar m^0_e} + w_c \frac{\text{chattering}}{\bar m^0_c}
///       + w_E \frac{\text{energy}}{\bar m^0_E} + w_s\,\text{saturated share} \f]
/// and w_f for a run that did not end `ok`. The score of a set of gains is the mean of J over the
/// draws.
///
/// The optimizer: NLopt's CRS2 with local mutation (global, bounded; its population sized to the
/// stage by crs2_population) on 60 % of the evaluations, then BOBYQA (local, bounded) from the best point on the rest; seeded, so the same seed gives
/// the same evaluations. An evaluation is one closed-loop run per training draw, its draws on
/// `jobs` threads. Every evaluation is recorded in DIR/tune.sqlite; --resume replays those
/// already done (the same seed asks for the same points) and runs the rest.

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/campaign/campaign_file.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// The objective file (docs/tuning.md): weights, the training and the held-out draws.
struct TuneObjective {
  double w_rms = 1.0, w_chattering = 0.0, w_energy = 0.0, w_saturation = 1.0, w_failure = 10.0;
  /// what each term is divided by ([rad], [N·m/s], [N²·m²·s]); NaN: the start's mean over the
  /// training draws. Give them to compare controllers: then every controller's score is on one
  /// scale (with the start's means, each is relative to its own start).
  double scale_rms = std::numeric_limits<double>::quiet_NaN();
  double scale_chattering = std::numeric_limits<double>::quiet_NaN();
  double scale_energy = std::numeric_limits<double>::quiet_NaN();
  /// [rad] a run whose max |e| exceeds it fails (the campaign's error_bound); 0 = no bound
  double error_bound = 0.0;
  std::uint64_t training_draws = 4, held_out_draws = 8;
  std::uint64_t training_seed = 1, held_out_seed = 1001;
  YAML::Node vary;  ///< campaign dimensions applied to both sets (docs/campaigns.md); may be null
  /// absolute ranges replacing the declared ones: key → {low, high, log}
  struct Range {
    std::string key;
    double low = 0.0, high = 0.0;
    bool log = true;
  };
  std::vector<Range> ranges;
  /// How a gain the scenario gives as a list (one value per joint) is searched: one dimension
  /// per element, or one factor multiplying the whole list (the scenario's ratios between joints
  /// kept: 5 dimensions instead of 35 for a 7-joint law with five list gains)
  enum class ListGains { per_element, one_factor };
  ListGains list_gains = ListGains::per_element;
};

/// Reads an objective file; throws ScenarioError naming file, key and rule (a weight negative or
/// not finite, draws 0 or over the limit, a range with low > high or a log range with low <= 0).
TuneObjective load_tune_objective(const std::string& path);

/// The largest budget `robosmc tune` takes (closed-loop runs), checked before anything runs.
inline constexpr std::uint64_t kMaxTuneBudget = 1'000'000;

struct TuneOptions {
  std::string scenario;     ///< the scenario file
  std::string controller;   ///< the name of one of its controllers
  std::uint64_t budget = 0; ///< closed-loop runs for the search (the held-out runs are extra)
  std::string objective;    ///< an objective file; empty: the defaults of TuneObjective
  std::string out_dir;
  int jobs = 1;
  std::uint64_t seed = 1;   ///< the optimizer's
  bool resume = false;
  bool quiet = false;
};

/// One dimension of the search.
struct TuneDimension {
  static constexpr int kScalar = -1;     ///< `element` of a scalar gain
  static constexpr int kWholeList = -2;  ///< `element` of a factor on the whole list
  std::string key;    ///< the controller's key
  int element = kScalar;  ///< its list index, or kScalar, or kWholeList
  double start = 0.0, low = 0.0, high = 0.0;  ///< the gain's, or the factor's (start 1)
  bool log = true;
  std::vector<double> list;  ///< kWholeList: the scenario's list the factor multiplies
  std::string label() const;  ///< "kp[1]", "K" or "eta (factor)"
  /// The gain's value(s) at x as the scenario would give them: "0.3" or "[2.1, 1.4]".
  std::string value_text(double x) const;
};

/// Writes the gains `x` (in dims' order) into a scenario's controller node `c`.
void set_gains(YAML::Node c, const std::vector<TuneDimension>& dims, const std::vector<double>& x);

/// CRS2's population for n dimensions and a global stage of `evaluations`: NLopt's default
/// 10 (n + 1) when the stage is long enough for it to evolve, else a third of the stage (at least
/// n + 2, CRS2's minimum n + 1 plus one), so that two thirds of a short stage are CRS2 steps
/// rather than its random initial population.
unsigned crs2_population(unsigned n, std::uint64_t evaluations);

/// Means over a set of draws of the metrics the objective reads (the ok runs'), and the failed.
struct TuneMetrics {
  double rms = 0.0, chattering = 0.0, energy = 0.0, saturation = 0.0;
  int failed = 0, runs = 0;
  std::vector<double> rms_per_draw;  ///< NaN where the run failed
};

/// The result of a search: `DIR/tune.json` holds it all.
struct TuneResult {
  std::vector<TuneDimension> dimensions;
  std::vector<double> start, tuned;  ///< gains, in the dimensions' order
  double start_training = 0.0, tuned_training = 0.0;
  double start_held_out = 0.0, tuned_held_out = 0.0;
  TuneMetrics start_held_out_metrics, tuned_held_out_metrics;
  std::vector<double> best_so_far;  ///< the best training score after each evaluation
  std::uint64_t evaluations = 0, runs = 0;
  nlohmann::json json;
};

/// The whole search (no output written): for the command and the tests. Throws ScenarioError on
/// bad input (exit 2), std::runtime_error on a failure while running.
TuneResult tune(const Registry& registry, const TuneOptions& options, std::ostream& err);

/// `robosmc tune`: tune(), DIR/tune.json, the table on `out`; returns the exit status.
int run_tune(const Registry& registry, const TuneOptions& options, std::ostream& out,
             std::ostream& err);

}  // namespace robosmc::app
