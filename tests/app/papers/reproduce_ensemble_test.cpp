// The reproductions' claims over an ensemble: the per-draw verdict functions on constructed
// vectors; the bundled campaign files; and each paper's ensemble section on a shortened copy of
// its campaign (3 draws, a short duration), whose "holds in x % of draws" lines must equal the
// shares recomputed here directly from the records.
#include "app/papers/ensemble.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/campaign/records.hpp"
#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/papers/registry.hpp"
#include "app/papers/wang2020/wang2020.hpp"
#include "app/scenario/exit_status.hpp"
#include "robosmc/stats/ensemble.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;
namespace st = robosmc::stats;
const double nan = std::nan("");

// ---- the verdict functions -------------------------------------------------------------------

TEST(DrawVerdicts, OrderingIsStrictPerDrawAndANonFiniteValueNeverHolds) {
  // draws:                 0    1    2    3     4    5
  const std::vector<double> a = {1.0, 1.0, 3.0, 1.0, nan, 1.0};
  const std::vector<double> b = {2.0, 2.0, 2.0, 1.0, 2.0, 2.0};
  const std::vector<double> c = {3.0, 1.5, 4.0, 2.0, 3.0, INFINITY};
  // 0: 1<2<3 holds; 1: 2 > 1.5; 2: 3 > 2; 3: a tie is not "<"; 4: NaN; 5: inf is not finite
  EXPECT_EQ(ordered_in_draws({a, b, c}), (DrawVerdicts{true, false, false, false, false, false}));
  // lowest: a below b and c
  EXPECT_EQ(lowest_in_draws({a, b, c}), (DrawVerdicts{true, true, false, false, false, false}));
  // two candidates: the pair claim a < b
  EXPECT_EQ(ordered_in_draws({a, b}), (DrawVerdicts{true, true, false, false, false, true}));
  // the draws are those of the shortest column
  EXPECT_EQ(ordered_in_draws({a, {5.0, 5.0}}), (DrawVerdicts{true, true}));
  EXPECT_TRUE(ordered_in_draws({}).empty());
  // one candidate: ordered and lowest hold wherever its value is finite
  EXPECT_EQ(ordered_in_draws({a}), (DrawVerdicts{true, true, true, true, false, true}));
}

TEST(DrawVerdicts, BoundAndConjunction) {
  EXPECT_EQ(
      at_most_in_draws({1.0, 2.0, nan, 3.0, 0.5}, {2.0, 2.0, 2.0, 2.0, nan}),
      (DrawVerdicts{true, true, false, false, false}));  // equal holds; NaN value or bound not
  EXPECT_EQ(all_in_draws({{true, true, false, true}, {true, false, false}, {true, true, true}}),
            (DrawVerdicts{true, false, false}));
  EXPECT_TRUE(all_in_draws({}).empty());
}

TEST(DrawVerdicts, ShareIsTheCountOfDrawsWithItsWilsonInterval) {
  const DrawVerdicts holds = {true, false, true, true, false};
  const st::Proportion p = verdict_share(holds);
  EXPECT_EQ(p.successes, 3u);
  EXPECT_EQ(p.trials, 5u);
  EXPECT_DOUBLE_EQ(p.share, 0.6);
  const st::Proportion w = st::wilson(3, 5, 0.95);
  EXPECT_EQ(p.ci.low, w.ci.low);
  EXPECT_EQ(p.ci.high, w.ci.high);
  EXPECT_EQ(holds_in(p), "holds in " + st::format_share(w) + " of 5 draws (3/5)");
  EXPECT_EQ(holds_in(verdict_share(DrawVerdicts(30, false))),
            "holds in 0 % [0, 11] of 30 draws (0/30)");
  EXPECT_EQ(holds_in(verdict_share(DrawVerdicts(30, true))),
            "holds in 100 % [89, 100] of 30 draws (30/30)");
  // 1 of 200: the share prints as whole percents, the count says it is not none
  DrawVerdicts one(200, false);
  one[17] = true;
  EXPECT_EQ(holds_in(verdict_share(one)), "holds in 0 % [0, 3] of 200 draws (1/200)");
  const st::Proportion none = verdict_share({});
  EXPECT_EQ(none.trials, 0u);
  EXPECT_TRUE(std::isnan(none.share));
  const nlohmann::json j = claim_json("a < b", p);
  EXPECT_EQ(j["claim"], "a < b");
  EXPECT_EQ(j["holds_in"], 3);
  EXPECT_EQ(j["draws"], 5);
  EXPECT_DOUBLE_EQ(j["share"].get<double>(), 0.6);
  EXPECT_EQ(j["text"], holds_in(p));
}

// ---- the bundled campaign files ---------------------------------------------------------------

std::string campaign_path(const std::string& name) {
  return std::string(ROBOSMC_SOURCE_DIR) + "/scenarios/campaigns/" + name;
}

TEST(BundledCampaigns, LoadWithTheDrawsAndPerturbationsTheReproductionsState) {
  const Campaign wang = load_campaign(campaign_path("wang2020_table2_ensemble.yaml"), registry());
  EXPECT_GE(wang.draws, 30u);
  EXPECT_FALSE(wang.seed_per_run);  // the chaos alone: the Panda scenario has no noise
  ASSERT_EQ(wang.dimensions.size(), 1u);
  EXPECT_EQ(wang.dimensions[0].key, "initial_state.q");
  EXPECT_EQ(wang.dimensions[0].edit, EditKind::add);
  ASSERT_TRUE(wang.dimensions[0].distribution);
  EXPECT_EQ(wang.dimensions[0].distribution->kind, Distribution::Kind::normal);
  EXPECT_EQ(wang.dimensions[0].distribution->b, 1e-9);
  EXPECT_TRUE(wang.dimensions[0].per_element);
  EXPECT_EQ(wang.controllers.size(), 5u);
  // a draw moves every joint by a tiny amount, no more
  const YAML::Node base = YAML::Load(wang.scenario_text)["initial_state"]["q"];
  const YAML::Node drawn = YAML::Load(plan_run(wang, 3).scenario)["initial_state"]["q"];
  ASSERT_EQ(drawn.size(), 7u);
  for (std::size_t j = 0; j < 7; ++j) {
    const double d = drawn[j].as<double>() - base[j].as<double>();
    EXPECT_NE(d, 0.0) << j;
    EXPECT_LT(std::abs(d), 1e-8) << j;
  }

  const Campaign ferrara =
      load_campaign(campaign_path("ferrara2015_table3_ensemble.yaml"), registry());
  EXPECT_GE(ferrara.draws, 100u);
  EXPECT_TRUE(ferrara.seed_per_run);
  EXPECT_TRUE(ferrara.dimensions.empty());
  EXPECT_NE(ferrara.scenario_file.find("comau_table2_held_noise.yaml"), std::string::npos);

  const Campaign galicki =
      load_campaign(campaign_path("galicki2015_experiment3_ensemble.yaml"), registry());
  EXPECT_GE(galicki.draws, 30u);
  EXPECT_TRUE(galicki.seed_per_run);
  EXPECT_NE(galicki.scenario_file.find("experiment3.yaml"), std::string::npos);
}

TEST(FewSeeds, TheMeanHasOnlyTheDigitsItsIntervalSupports) {
  // ten seeds about 0.01 with sd ~0.0023: the mean's CI is ~±0.0014, so four decimals, not the
  // 0.009977 a fixed four significant digits printed
  const std::vector<double> v = {0.0121, 0.0083, 0.0074, 0.0131, 0.0102,
                                 0.0065, 0.0118, 0.0096, 0.0089, 0.0119};
  const std::string line = mean_ci_sd(v);
  const st::Interval ci = st::bootstrap_mean_ci(v);
  double mean = 0.0;
  for (double x : v) mean += x / 10.0;
  EXPECT_EQ(line.substr(0, line.find(" sd ")), st::format_estimate(mean, ci)) << line;
  EXPECT_EQ(line.substr(0, 7), "0.0100 ") << line;
  EXPECT_NE(line.find(" sd 0.0022"), std::string::npos) << line;  // sd to two digits
  EXPECT_EQ(supported_mean(v), "0.0100");
  // NaN values (runs that never reached the value) are left out; none finite prints a dash
  std::vector<double> with_nan = v;
  with_nan.push_back(nan);
  EXPECT_EQ(mean_ci_sd(with_nan), line);
  EXPECT_EQ(mean_ci_sd({nan, nan}), "—");
  EXPECT_EQ(supported_mean({}), "—");
  // equal values: a zero-width interval prints the mean alone
  EXPECT_EQ(mean_ci_sd({4.5709, 4.5709, 4.5709}), "4.5709 sd 0");
}

// ---- each paper's ensemble section on a shortened copy ----------------------------------------

class PaperEnsembles : public ::testing::Test {
 protected:
  test::ScratchDir dir{"paper_ensemble"};
  std::ostringstream out_, err_;
  nlohmann::json record_;

  // the bundled campaign with its base scenario named absolutely and every run cut to
  // `duration` seconds by a one-value grid dimension (the bundled file is not touched)
  EnsembleOptions shortened(const std::string& name, double duration) {
    YAML::Node c = YAML::LoadFile(campaign_path(name));
    c["scenario"] = (fs::path(campaign_path(name)).parent_path() / c["scenario"].as<std::string>())
                        .lexically_normal()
                        .string();
    YAML::Node cut;
    cut["key"] = "duration";
    cut["set"].push_back(duration);
    c["vary"].push_back(cut);
    YAML::Emitter e;
    e << c;
    const fs::path file = dir / name;
    std::ofstream(file) << e.c_str() << '\n';
    EnsembleOptions o;
    o.campaign_file = file.string();
    o.out_dir = (dir / "ensemble").string();
    o.jobs = 2;
    o.draws = 3;
    return o;
  }
  CampaignRecords records() const {
    return CampaignRecords((dir / "ensemble" / "campaign.sqlite").string(),
                           CampaignRecords::Mode::read);
  }
  // value per run, NaN where the run is not ok: recomputed here from the records directly
  static std::vector<double> ok_values(const CampaignRecords& r, const std::string& controller,
                                       const std::string& metric, int joint) {
    std::vector<double> v = r.metric(controller, metric, joint);
    const std::vector<std::string> s = r.statuses(controller);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (s[i] != "ok") v[i] = std::nan("");
    return v;
  }
  static std::string expected(std::size_t holds, std::size_t draws) {
    return "holds in " + st::format_share(st::wilson(holds, draws, 0.95)) + " of " +
           std::to_string(draws) + " draws (" + std::to_string(holds) + "/" +
           std::to_string(draws) + ")";
  }
  // the line of the output that starts with `prefix` (after leading blanks) and follows `after`
  std::string line_after(const std::string& after, const std::string& prefix) const {
    const std::string text = out_.str();
    std::size_t at = text.find(after);
    EXPECT_NE(at, std::string::npos) << after;
    std::istringstream lines(text.substr(at == std::string::npos ? 0 : at));
    for (std::string line; std::getline(lines, line);) {
      const std::size_t first = line.find_first_not_of(' ');
      if (first != std::string::npos && line.compare(first, prefix.size(), prefix) == 0)
        return line;
    }
    return "";
  }
  st::BootstrapOptions bootstrap() const { return {2000, 0.95, 1}; }
};

TEST_F(PaperEnsembles, FerraraSharesEqualTheRecordsAndTheVerdictsAreRecorded) {
  const EnsembleOptions o = shortened("ferrara2015_table3_ensemble.yaml", 0.5);
  ASSERT_EQ(ensemble_ferrara2015(o, out_, err_, &record_), kExitOk) << err_.str();
  const std::string text = out_.str();
  const CampaignRecords r = records();
  ASSERT_EQ(r.run_indices().size(), 3u);
  const auto pd = ok_values(r, "pd", "rms_norm", 0), ss = ok_values(r, "ssosm", "rms_norm", 0),
             is = ok_values(r, "issosm_zero", "rms_norm", 0);
  std::size_t ss_below_pd = 0, ordering = 0;
  for (std::size_t d = 0; d < 3; ++d) {
    ss_below_pd += ss[d] < pd[d];
    ordering += is[d] < ss[d] && ss[d] < pd[d];
  }
  EXPECT_NE(text.find("SSOSM < PD: " + expected(ss_below_pd, 3)), std::string::npos) << text;
  EXPECT_NE(text.find("Table III's ordering issosm_zero < SSOSM < PD: " + expected(ordering, 3)),
            std::string::npos)
      << text;
  // the table's cells: mean [CI] of the records' values, beside Table III
  const st::Summary s = st::summarize(pd, bootstrap());
  const std::string pd_row = line_after("controller", "pd ");
  EXPECT_NE(pd_row.find(st::format_estimate(s.mean, s.mean_ci)), std::string::npos) << pd_row;
  EXPECT_NE(pd_row.find("0.016"), std::string::npos) << pd_row;
  EXPECT_NE(text.find("fewer than 10 draws"), std::string::npos);
  // the record: the claims with their counts
  ASSERT_TRUE(record_.contains("claims"));
  EXPECT_EQ(record_["draws"], 3);
  EXPECT_EQ(record_["claims"][0]["claim"], "SSOSM < PD (||e||_RMS)");
  EXPECT_EQ(record_["claims"][0]["holds_in"], ss_below_pd);
  EXPECT_EQ(record_["records_sha256"], r.digest());
  // record_ensemble adds it to a single-run folder's summary.json
  const fs::path folder = dir / "one";
  fs::create_directories(folder);
  std::ofstream(folder / "summary.json") << R"({"runs": []})";
  record_ensemble(folder.string(), record_);
  std::ifstream in(folder / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary["runs"].is_array());
  EXPECT_EQ(summary["ensemble"]["claims"][0]["text"], record_["claims"][0]["text"]);
  // a second run into the same folder starts afresh (no "exists already")
  out_.str("");
  ASSERT_EQ(ensemble_ferrara2015(o, out_, err_, nullptr), kExitOk) << err_.str();
  EXPECT_EQ(records().digest(), r.digest());  // and the same records: the draws are seeded
}

TEST_F(PaperEnsembles, WangTableHasCIsAndEveryRowsShareEqualsTheRecords) {
  const EnsembleOptions o = shortened("wang2020_table2_ensemble.yaml", 1.0);
  ASSERT_EQ(ensemble_wang2020(o, out_, err_, &record_), kExitOk) << err_.str();
  const CampaignRecords r = records();
  ASSERT_EQ(r.run_indices().size(), 3u);
  const std::vector<std::string> order = {"FFOTSMCSPO", "FOTSMCSPO", "TSMCSPO", "FOSMCSPO",
                                          "SMCSPO"};
  const char* rows[10] = {"1", "2", "3", "4", "5", "6", "7", "X-axis", "Y-axis", "Z-axis"};
  std::vector<bool> every_row(3, true);
  for (int row = 0; row < 10; ++row) {
    std::vector<std::vector<double>> v;
    for (const auto& c : order)
      v.push_back(row < 7 ? ok_values(r, c, "mae", row + 1) : ok_values(r, c, "mae_task", row - 6));
    std::size_t holds = 0;
    for (std::size_t d = 0; d < 3; ++d) {
      bool ok = true;
      for (std::size_t c = 1; c < v.size(); ++c) ok = ok && v[c - 1][d] < v[c][d];
      holds += ok;
      every_row[d] = every_row[d] && ok;
    }
    SCOPED_TRACE(rows[row]);
    // the claims table's row: its first cell is the ordering's share
    const std::string line =
        line_after("ordering FFOT<FOT<TSMC<FOSMC<SMC", std::string(rows[row]) + " ");
    const std::string share = "holds in " + st::format_share(st::wilson(holds, 3, 0.95)) + " (" +
                              std::to_string(holds) + "/3)";
    EXPECT_NE(line.find(share), std::string::npos) << line;
    EXPECT_EQ(record_["claims"][2 * row]["holds_in"], holds);
    // the means table's row: FFOTSMCSPO's mean [CI] in deg or mm, the paper's number beside it
    std::vector<double> scaled = v[0];
    for (double& x : scaled) x *= row < 7 ? 180.0 / 3.14159265358979323846 : 1e3;
    const st::Summary s = st::summarize(scaled, bootstrap());
    const std::string mean_line = line_after("ours", std::string(rows[row]) + " ");
    EXPECT_NE(mean_line.find(st::format_estimate(s.mean, s.mean_ci)), std::string::npos)
        << mean_line;
  }
  std::size_t all = 0;
  for (bool b : every_row) all += b;
  EXPECT_NE(out_.str().find("ordering claim on all 10 rows: " + expected(all, 3)),
            std::string::npos)
      << out_.str();
  EXPECT_EQ(record_["table2"].size(), 10u);
}

TEST_F(PaperEnsembles, GalickiClaimsEqualTheRecords) {
  const EnsembleOptions o = shortened("galicki2015_experiment3_ensemble.yaml", 1.0);
  ASSERT_EQ(ensemble_galicki2015(o, out_, err_, &record_), kExitOk) << err_.str();
  const std::string text = out_.str();
  const CampaignRecords r = records();
  ASSERT_EQ(r.run_indices().size(), 3u);
  // the literal u_r diverges; the steady window (the last 2 s) of a 1 s run starts before 0, so
  // the noise claim cannot hold in any draw
  std::size_t diverged = 0;
  for (const std::string& s : r.statuses("tsm_literal_diff")) diverged += s == "diverged";
  EXPECT_NE(text.find("(tsm_literal_diff): " + expected(diverged, 3)), std::string::npos) << text;
  const auto settle = ok_values(r, "tsm_implicit_diff", "settling_time", 0);
  std::size_t steady = 0;
  for (double t : settle) steady += std::isfinite(t) && t <= 1.0 - 2.0;
  EXPECT_NE(text.find("(tsm_implicit_diff: every joint within 0.001 rad over the last 2 s): " +
                      expected(steady, 3)),
            std::string::npos)
      << text;
  const auto a = ok_values(r, "tsm_implicit_diff", "final_abs", 0),
             b = ok_values(r, "first_order_smc", "final_abs", 0);
  std::size_t lower = 0;
  for (std::size_t d = 0; d < 3; ++d) lower += a[d] < b[d];
  EXPECT_NE(text.find("tsm_implicit_diff has a lower final |e| (max joint) than first_order_smc: " +
                      expected(lower, 3)),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace robosmc::app
