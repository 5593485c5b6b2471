// robosmc tune: the optimizer finds a known optimum (a PD on a one-link arm with no gravity, the
// optimum located independently by a dense grid over the same objective computed from the
// simulator's own metrics), the same seed gives the same search, and bad input is refused naming
// the key and the rule with nothing written.
#include "app/tune/tuner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "app/papers/registry.hpp"
#include "app/campaign/campaign_file.hpp"
#include "app/scenario/exit_status.hpp"
#include "app/scenario/scenario.hpp"
#include "support/one_link.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

// the one-link arm (support/one_link.hpp): the optimum is inside the ranges (near kp 300-400,
// kd 4-5)
const std::string kScenario =
    test::one_link_scenario("tune_one_link", "  - {name: pd, type: pd, kp: 100.0, kd: 10.0}\n");

// ||e||_RMS and the chattering index weighted 1 : 1 (each relative to the start's), one draw
const char* kObjective = R"(weights: {rms: 1.0, chattering: 1.0, saturation: 0.0, failure: 10.0}
training: {draws: 1, seed: 1}
held_out: {draws: 1, seed: 2}
)";

struct Files {
  test::ScratchDir dir;
  std::string scenario, objective;
  explicit Files(const std::string& tag, const std::string& objective_text = kObjective)
      : dir(tag), scenario((dir / "one_link.yaml").string()),
        objective((dir / "objective.yaml").string()) {
    std::ofstream(scenario) << kScenario;
    std::ofstream(objective) << objective_text;
  }
};

TuneOptions options(const Files& f, const std::string& out, std::uint64_t budget) {
  TuneOptions o;
  o.scenario = f.scenario;
  o.controller = "pd";
  o.budget = budget;
  o.objective = f.objective;
  o.out_dir = (f.dir / out).string();
  o.quiet = true;
  return o;
}

// the noise seed of the training draw, as the campaign room derives it (master seed 1, draw 0)
std::uint64_t training_seed(const std::string& scenario) {
  const Campaign c = load_campaign_text(
      "name: t\nscenario: " + scenario + "\ncontrollers: [pd]\nseed: 1\ndraws: 1\n",
      scenario, registry());
  return plan_run(c, 0).seed;
}

// ||e||_RMS and the chattering index of the PD at (kp, kd) in the training draw, straight from
// the simulator
std::pair<double, double> metrics_at(const std::string& scenario, double kp, double kd) {
  static const std::uint64_t seed = training_seed(scenario);  // one scenario per test binary
  char gains[96];
  std::snprintf(gains, sizeof gains, "%.17g", kp);
  const std::string set_kp = std::string("controllers.pd.kp=") + gains;
  std::snprintf(gains, sizeof gains, "%.17g", kd);
  const std::string set_kd = std::string("controllers.pd.kd=") + gains;
  Scenario sc = load_scenario(
      scenario, registry(),
      {{set_kp, set_kd, "seed=" + std::to_string(seed)}, {"pd"}});
  const RunResult r = sc.simulator.run(*sc.controllers.at(0).controller);
  return {r.metrics.rms_norm, r.metrics.chattering[0]};
}

TEST(Tune, FindsTheOptimumADenseGridFinds) {
  const Files f("tune_optimum");
  // the grid: the declared ranges (kp, kd times 0.1 … 10 of 100 and 10), 25 × 25 log-spaced
  // (a step of 21 % in each gain; 625 runs, 9 s under AddressSanitizer)
  const auto [rms0, chattering0] = metrics_at(f.scenario, 100.0, 10.0);
  double grid_best = std::numeric_limits<double>::infinity(), best_kp = 0.0, best_kd = 0.0;
  const int n = 25;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double kp = 10.0 * std::pow(100.0, i / double(n - 1));
      const double kd = 1.0 * std::pow(100.0, j / double(n - 1));
      const auto [rms, chattering] = metrics_at(f.scenario, kp, kd);
      const double score = rms / rms0 + chattering / chattering0;
      if (score < grid_best) {
        grid_best = score;
        best_kp = kp;
        best_kd = kd;
      }
    }
  // an interior optimum, so the test is about finding it and not about a bound
  ASSERT_GT(best_kp, 10.5);
  ASSERT_LT(best_kp, 950.0);
  ASSERT_GT(best_kd, 1.05);
  ASSERT_LT(best_kd, 95.0);

  std::ostringstream err;
  const TuneResult r = tune(registry(), options(f, "out", 120), err);
  ASSERT_EQ(r.dimensions.size(), 2u);
  EXPECT_EQ(r.evaluations, 120u);
  EXPECT_DOUBLE_EQ(r.start_training, 2.0);  // each term is 1 at the start
  // at least as good as the grid, and within two of its steps of the grid's point
  EXPECT_LE(r.tuned_training, grid_best * (1.0 + 1e-3))
      << "tuned " << r.tuned[0] << ", " << r.tuned[1] << " at " << r.tuned_training << "; grid "
      << best_kp << ", " << best_kd << " at " << grid_best;
  EXPECT_LT(std::abs(std::log(r.tuned[0] / best_kp)), 2 * std::log(100.0) / (n - 1));
  EXPECT_LT(std::abs(std::log(r.tuned[1] / best_kd)), 2 * std::log(100.0) / (n - 1));
  // the tuned score recomputed from the simulator's metrics
  const auto [rms, chattering] = metrics_at(f.scenario, r.tuned[0], r.tuned[1]);
  EXPECT_NEAR(rms / rms0 + chattering / chattering0, r.tuned_training, 1e-9);
  // the held-out draw's noise is another: close to the training score, not equal
  EXPECT_NE(r.tuned_held_out, r.tuned_training);
  EXPECT_NEAR(r.tuned_held_out, r.tuned_training, 0.2 * r.tuned_training);
  // the convergence curve never goes up and ends at the tuned score
  for (std::size_t i = 1; i < r.best_so_far.size(); ++i)
    EXPECT_LE(r.best_so_far[i], r.best_so_far[i - 1]);
  EXPECT_EQ(r.best_so_far.back(), r.tuned_training);
}

TEST(Tune, TheSameSeedGivesTheSameSearchAndAResumeReplaysIt) {
  const Files f("tune_seed");
  std::ostringstream err;
  TuneOptions a = options(f, "a", 40), b = options(f, "b", 40);
  a.jobs = 2;
  const TuneResult ra = tune(registry(), a, err), rb = tune(registry(), b, err);
  EXPECT_EQ(ra.tuned, rb.tuned);
  EXPECT_EQ(ra.best_so_far, rb.best_so_far);
  // the command's files, then a resume of the finished search: the same answer from its records
  std::ostringstream out;
  ASSERT_EQ(run_tune(registry(), a, out, err), kExitOk) << err.str();
  EXPECT_TRUE(std::filesystem::exists(a.out_dir + "/tune.json"));
  EXPECT_TRUE(std::filesystem::exists(a.out_dir + "/tune.sqlite"));
  a.resume = true;
  const TuneResult again = tune(registry(), a, err);
  EXPECT_EQ(again.tuned, ra.tuned);
  // a resume against another search's records is refused
  TuneOptions other = a;
  other.seed = 2;
  EXPECT_EQ(run_tune(registry(), other, out, err), kExitBadInput);
  EXPECT_NE(err.str().find("--resume: this database is of another search"), std::string::npos);
}

// the message of a bad input, and that it left nothing behind
std::string refused(const TuneOptions& o) {
  std::ostringstream out, err;
  EXPECT_EQ(run_tune(registry(), o, out, err), kExitBadInput) << err.str();
  EXPECT_FALSE(std::filesystem::exists(o.out_dir)) << o.out_dir;
  return err.str();
}

TEST(Tune, BadInputIsRefusedNamingTheRuleAndNothingIsWritten) {
  const Files f("tune_bad");
  TuneOptions o = options(f, "out", 0);
  EXPECT_NE(refused(o).find("--budget 0: must be in [1, 1000000]"), std::string::npos);
  o.budget = 1;
  EXPECT_NE(refused(o).find("leave 1 evaluations; at least 2"), std::string::npos);
  o.budget = 40;
  o.controller = "nobody";
  EXPECT_NE(refused(o).find("nobody"), std::string::npos);
  o.controller = "pd";

  auto with_objective = [&](const std::string& tag, const std::string& text) {
    const Files g(tag, text);
    TuneOptions p = options(g, "out", 40);
    return refused(p);
  };
  // the start scores 2 (each term 1): a failure weight of 1.5 would make failing the goal
  EXPECT_NE(with_objective("tune_bad_failure",
                           "weights: {rms: 1.0, chattering: 1.0, saturation: 0.0, failure: 1.5}\n"
                           "training: {draws: 1, seed: 1}\nheld_out: {draws: 1, seed: 2}\n")
                .find("weights.failure 1.5 is not above the starting gains' training score 2"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_w", "weights: {rms: -1}\n")
                .find("weights.rms: weight -1: must be finite and >= 0"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_nan", "weights: {energy: .nan}\n")
                .find("weights.energy: expected a number"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_range", "ranges: {kp: {low: 50, high: 20}}\n")
                .find("[50, 20]: expected finite low < high"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_log", "ranges: {kp: {low: 0, high: 20}}\n")
                .find("a log-scale range needs low > 0"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_scale", "scales: {rms: 0}\n")
                .find("scales.rms: scale 0: must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_bound", "error_bound: -1\n")
                .find("error_bound: -1 rad: must be finite and >= 0"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_seed", "held_out: {seed: 1}\n")
                .find("held-out draws must differ"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_key", "ranges: {kq: {low: 1, high: 20}}\n")
                .find("ranges.kq: pd has no tunable gain of that name"),
            std::string::npos);
  // a range the controller's own rules reject at one end (kd >= 0)
  EXPECT_NE(with_objective("tune_bad_end", "ranges: {kd: {low: -5, high: 20, log: false}}\n")
                .find("controllers.pd.kd: range [-5, 20]: at -5 the controller is rejected"),
            std::string::npos);
  EXPECT_NE(with_objective("tune_bad_start", "ranges: {kp: {low: 200, high: 300}}\n")
                .find("the scenario's 100 is outside the range [200, 300]"),
            std::string::npos);
}

// list_gains: one_factor searches a list gain as one factor on the scenario's list: a 2-joint PD
// with per-joint kp, kd has 2 dimensions (not 4), each tuned list is the factor times the
// scenario's, and the reported score is the simulator's at those lists
TEST(Tune, AListGainAsOneFactorKeepsTheScenariosRatios) {
  test::ScratchDir dir("tune_factor");
  const std::string scenario = (dir / "two_link.yaml").string();
  const std::string objective = (dir / "objective.yaml").string();
  std::ofstream(scenario) << R"(name: tune_two_link
plant: {type: planar_arm, lengths: [1.0, 1.0], masses: [1.0, 1.0], gravity: 0.0}
initial_state: {q: [0.0, 0.0]}
trajectory: {type: cubic, q1: [1.0, -0.5], duration: 1.0}
sensors: {position_noise_std: 1.0e-4, velocity: backward_difference}
sample_time: 0.01
duration: 2.0
seed: 1
controllers:
  - {name: pd, type: pd, kp: [100.0, 40.0], kd: [10.0, 4.0]}
)";
  std::ofstream(objective) << std::string(kObjective) << "list_gains: one_factor\n";
  TuneOptions o;
  o.scenario = scenario;
  o.controller = "pd";
  o.budget = 12;
  o.objective = objective;
  o.out_dir = (dir / "out").string();
  o.quiet = true;
  std::ostringstream err;
  const TuneResult r = tune(registry(), o, err);
  ASSERT_EQ(r.dimensions.size(), 2u);
  EXPECT_EQ(r.dimensions[0].label(), "kp (factor)");
  EXPECT_EQ(r.start, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(r.dimensions[0].low, 0.1);
  EXPECT_EQ(r.dimensions[0].high, 10.0);
  const nlohmann::json& kp = r.json["gains"][0];
  ASSERT_EQ(kp["tuned_list"].size(), 2u);
  EXPECT_DOUBLE_EQ(kp["tuned_list"][0].get<double>(), 100.0 * r.tuned[0]);
  EXPECT_DOUBLE_EQ(kp["tuned_list"][1].get<double>(), 40.0 * r.tuned[0]);
  // the tuned score is the simulator's at the tuned lists (each term relative to the start's)
  const Campaign c = load_campaign_text(
      "name: t\nscenario: " + scenario + "\ncontrollers: [pd]\nseed: 1\ndraws: 1\n", scenario,
      registry());
  const std::uint64_t seed = plan_run(c, 0).seed;
  auto run_at = [&](double fp, double fd) {
    char set[256];
    std::snprintf(set, sizeof set, "controllers.pd.kp=[%.17g, %.17g]", 100.0 * fp, 40.0 * fp);
    const std::string set_kp = set;
    std::snprintf(set, sizeof set, "controllers.pd.kd=[%.17g, %.17g]", 10.0 * fd, 4.0 * fd);
    Scenario sc = load_scenario(scenario, registry(),
                                {{set_kp, set, "seed=" + std::to_string(seed)}, {"pd"}});
    const RunResult run = sc.simulator.run(*sc.controllers.at(0).controller);
    return std::pair{run.metrics.rms_norm, run.metrics.chattering.sum()};
  };
  const auto [rms0, ch0] = run_at(1.0, 1.0);
  const auto [rms, ch] = run_at(r.tuned[0], r.tuned[1]);
  EXPECT_NEAR(rms / rms0 + ch / ch0, r.tuned_training, 1e-9);
  EXPECT_LT(r.tuned_training, r.start_training);
  // an absolute range cannot apply to a factor
  std::ofstream(objective, std::ios::app) << "ranges: {kp: {low: 10, high: 500}}\n";
  EXPECT_THROW(
      {
        try {
          (void)tune(registry(), o, err);
        } catch (const ScenarioError& e) {
          EXPECT_NE(std::string(e.what()).find("searched as one factor"), std::string::npos)
              << e.what();
          throw;
        }
      },
      ScenarioError);
}

// CRS2's population: NLopt's 10 (n + 1) for a long stage, a third of a short one, never below
// n + 2
TEST(Tune, Crs2PopulationFitsTheStage) {
  EXPECT_EQ(crs2_population(2, 90), 30u);    // 3 x 30: NLopt's default
  EXPECT_EQ(crs2_population(5, 1000), 60u);
  EXPECT_EQ(crs2_population(2, 71), 23u);    // the known-optimum test's stage
  EXPECT_EQ(crs2_population(5, 59), 19u);    // Ferrara's SSOSM at budget 4000 / 40 draws
  EXPECT_EQ(crs2_population(5, 10), 7u);     // n + 2
}

TEST(Tune, EveryBundledObjectiveFileLoads) {
  int count = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(ROBOSMC_SOURCE_DIR "/scenarios/tuning")) {
    // the *_fair_gains.yaml files are studies (app/papers/fair_gains.hpp), which name these
    if (e.path().extension() != ".yaml" ||
        e.path().filename().string().find("_fair_gains") != std::string::npos)
      continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_tune_objective(e.path().string()));
    ++count;
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace robosmc::app
