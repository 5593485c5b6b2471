// Figure groups (the scenario's `figures:` key), axes fitted to the runs that stayed finite, the
// metric bars with statistics over seeds and the paper's value, and the scenario copy of an
// output folder.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/output/timeseries.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/scenario/scenario.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// a two-link arm under gravity: PD tracks; zero torque falls past the 0.5 rad runaway bound
const char* kScenario = R"(name: figures_tiny
description: figure groups test
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  torque_limit: [150, 60]
initial_state:
  q: [0.0, 0.0]
trajectory:
  type: cubic
  q1: [0.2, 0.1]
  duration: 1.0
sample_time: 0.001
duration: 1.2
seed: 3
divergence:
  position: 0.5
controllers:
  - name: pd
    type: pd
    kp: [400, 200]
    kd: 20
  - name: pd_soft
    type: pd
    kp: [100, 50]
    kd: 10
  - name: zero
    type: zero_torque
)";

using test::read_file;

class Figures : public ::testing::Test {
 protected:
  // runs kScenario plus `extra` into dir_/run; returns the exit status
  int run(const std::string& extra, std::string* error = nullptr) {
    std::ofstream(dir_ / "s.yaml") << kScenario << extra;
    RunOptions o;
    o.scenario = (dir_ / "s.yaml").string();
    o.out_dir = (dir_ / "run").string();
    o.quiet = true;
    std::ostringstream out, err;
    const int status = run_scenario(registry(), o, out, err);
    if (error) *error = err.str();
    return status;
  }
  test::ScratchDir scratch_{"figures_test"};
  const fs::path& dir_ = scratch_.path();
};

std::vector<std::string> pngs(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& f : planned_figures(dir)) names.push_back(f.png);
  return names;
}

TEST_F(Figures, GroupsNameTheirFilesAndOnlyAZoomedGroupGetsTheMagnifiedView) {
  ASSERT_EQ(run(R"(figures:
  - name: stiff
    title: the stiff PD alone
    controllers: [pd]
    zoom: [0.8, 1.2]
  - name: both
    controllers: [pd_soft, pd]
)"), 0);
  EXPECT_EQ(pngs((dir_ / "run").string()),
            (std::vector<std::string>{
                "fig_stiff_error.png", "fig_stiff_error_zoom.png", "fig_stiff_error_norm.png",
                "fig_stiff_ee_error.png", "fig_stiff_torque.png", "fig_stiff_metrics.png",
                "fig_both_error.png", "fig_both_error_norm.png", "fig_both_ee_error.png",
                "fig_both_torque.png", "fig_both_metrics.png"}));
  // the group's order is the drawing order; the zoom fixes the x range
  const std::string script = figure_script((dir_ / "run").string());
  EXPECT_NE(script.find("set xrange [0.8:1.2]"), std::string::npos);
  const auto both = script.find("fig_both");
  EXPECT_LT(script.find("title 'pd_soft'", both), script.find("title 'pd'", both));
}

TEST_F(Figures, AZoomWindowIsCutToTheRunsDuration) {
  // duration 1.2 s: [0.5, 9] keeps [0.5, 1.2]; [2, 3] lies past the end and is dropped
  ASSERT_EQ(run("figures:\n  - name: a\n    zoom: [0.5, 9.0]\n  - name: b\n    zoom: [2.0, 3.0]\n"),
            0);
  const std::vector<std::string> names = pngs((dir_ / "run").string());
  EXPECT_NE(std::find(names.begin(), names.end(), "fig_a_error_zoom.png"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "fig_b_error_zoom.png"), names.end());
  EXPECT_NE(figure_script((dir_ / "run").string()).find("set xrange [0.5:1.2]"), std::string::npos);
}

TEST_F(Figures, WithoutGroupsEveryControllerIsDrawnTogether) {
  ASSERT_EQ(run(""), 0);
  EXPECT_EQ(pngs((dir_ / "run").string()),
            (std::vector<std::string>{"fig_error.png", "fig_error_norm.png", "fig_ee_error.png",
                                      "fig_torque.png", "fig_metrics.png"}));
}

TEST_F(Figures, BadGroupsAreRejectedWithTheKeyAndTheReason) {
  // the figures: key, and what the one-line message must say
  const std::pair<const char*, const char*> cases[] = {
      {"  - name: a\n    controllers: [pd, nobody]\n", "figures[0].controllers"},
      {"  - name: a\n    controllers: [pd, nobody]\n", "no controller named 'nobody'"},
      {"  - name: a\n    zoom: [1.0, 0.5]\n", "0 <= begin < end"},
      {"  - name: a\n    zoom: [-1.0, 0.5]\n", "0 <= begin < end"},
      {"  - name: Bad-Name\n", "lower-case"},
      {"  - name: a\n  - name: a\n", "duplicate figure group"},
      {"  - name: a\n    colour: red\n", "colour"}};
  for (const auto& [yaml, expected] : cases) {
    std::string err;
    EXPECT_EQ(run(std::string("figures:\n") + yaml, &err), 2) << yaml;
    EXPECT_NE(err.find(expected), std::string::npos) << yaml << " -> " << err;
  }
}

// a time series' columns by name, rows from t > t_from
std::map<std::string, std::vector<double>> columns_after(const fs::path& file, double t_from) {
  const Timeseries ts = read_timeseries(file.string());
  std::map<std::string, std::vector<double>> out;
  for (std::size_t k = 0; k < ts.rows(); ++k) {
    if (ts.values[0][k] <= t_from) continue;
    for (std::size_t j = 0; j < ts.columns.size(); ++j) out[ts.columns[j]].push_back(ts.values[j][k]);
  }
  return out;
}

double rms(const std::vector<double>& a, const std::vector<double>& b, std::size_t lag = 0) {
  double sum = 0.0;
  for (std::size_t k = 0; k + lag < a.size(); ++k) sum += (a[k + lag] - b[k]) * (a[k + lag] - b[k]);
  return std::sqrt(sum / static_cast<double>(a.size() - lag));
}

// the y range of every time-series panel, in script order
std::vector<std::pair<double, double>> y_ranges(const std::string& script) {
  std::vector<std::pair<double, double>> ranges;
  const std::regex range(R"(set yrange \[([-0-9.eE+]+):([-0-9.eE+]+)\])");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), range);
       it != std::sregex_iterator(); ++it)
    ranges.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return ranges;
}

TEST_F(Figures, AxesAreFittedToTheRunsThatStayedFinite) {
  ASSERT_EQ(run("figures:\n  - name: a\n    controllers: [pd, zero]\n"), 0);
  nlohmann::json summary;
  std::ifstream(dir_ / "run" / "summary.json") >> summary;
  ASSERT_EQ(summary["runs"][0]["status"], "ok");
  ASSERT_EQ(summary["runs"][2]["status"], "diverged");
  double pd_max = 0.0;
  for (const auto& v : summary["runs"][0]["metrics"]["max_abs"]) pd_max = std::max(pd_max, v.get<double>());
  // the falling arm's error per joint up to its divergence (its metrics are null)
  const auto zero = columns_after(dir_ / "run" / "zero.csv.zst", -1.0);

  const std::string script = figure_script((dir_ / "run").string());
  EXPECT_NE(script.find("off scale: zero"), std::string::npos);
  EXPECT_NE(script.find("zero (diverged)"), std::string::npos);
  const auto ranges = y_ranges(script);
  ASSERT_GE(ranges.size(), 2u);
  // the joint error panels come first: both bounds within PD's error plus the 5 % margin, and
  // well inside what the diverged run reached on that joint
  for (std::size_t k = 0; k < 2; ++k) {
    const double extent = std::max(std::abs(ranges[k].first), std::abs(ranges[k].second));
    EXPECT_LE(extent, 1.1 * pd_max + 1e-9) << k;
    double zero_max = 0.0;
    for (double e : zero.at("e_" + std::to_string(k + 1))) zero_max = std::max(zero_max, std::abs(e));
    EXPECT_LT(2.0 * extent, zero_max) << k;
  }
}

TEST_F(Figures, TheMetricBarsCarryTheSeedStatisticsAndThePapersValue) {
  ASSERT_EQ(run("figures:\n  - name: a\n    controllers: [pd, pd_soft]\n"), 0);
  // what `robosmc reproduce ferrara2015` adds to a run's entry
  nlohmann::json summary;
  std::ifstream(dir_ / "run" / "summary.json") >> summary;
  summary["runs"][0]["over_seeds"] = {{"seeds", 10}, {"rms_norm_mean", 0.0125}, {"rms_norm_sd", 0.0025}};
  summary["runs"][0]["paper"] = {{"rms_norm", 0.0056}, {"source", "Table III"}};
  std::ofstream(dir_ / "run" / "summary.json") << summary.dump(2);

  const std::string script = figure_script((dir_ / "run").string());
  EXPECT_NE(script.find("\"pd\" 0.0125 0.0025 0.0056\n"), std::string::npos) << script.substr(0, 400);
  EXPECT_NE(script.find("\"pd_soft\" "), std::string::npos);
  EXPECT_NE(script.find("mean ± sd over 10 seeds"), std::string::npos);
  EXPECT_NE(script.find("title 'paper'"), std::string::npos);
}

TEST_F(Figures, TheOutputFolderKeepsACopyOfTheScenarioAndWhereItCameFrom) {
  ASSERT_EQ(run(""), 0);
  const std::string copy = read_file(dir_ / "run" / "scenario.yaml");
  EXPECT_NE(copy.find("# copy of " + fs::absolute(dir_ / "s.yaml").string()), std::string::npos);
  EXPECT_NE(copy.find("# --set overrides: none"), std::string::npos);
  EXPECT_NE(copy.find(kScenario), std::string::npos);
}

TEST_F(Figures, AReportKeepsFiguresNewerThanTheirDataAndRedrawsStaleOnes) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  ASSERT_EQ(run(""), 0);
  const fs::path run_dir = dir_ / "run";
  FigureOptions keep;
  keep.keep_current = true;
  ASSERT_EQ(write_figures(run_dir.string(), keep).size(), 5u);  // none yet: drawn
  const auto drawn = fs::last_write_time(run_dir / "fig_error.png");
  // pretend the figure is an hour old but still newer than its data: kept
  const auto hour = std::chrono::hours(1);
  for (const auto& e : fs::directory_iterator(run_dir))
    fs::last_write_time(e.path(), drawn - (e.path().extension() == ".zst" ||
                                                   e.path().filename() == "summary.json"
                                               ? 2 * hour
                                               : hour));
  const auto kept = fs::last_write_time(run_dir / "fig_error.png");
  EXPECT_EQ(write_figures(run_dir.string(), keep).size(), 5u);
  EXPECT_EQ(fs::last_write_time(run_dir / "fig_error.png"), kept);
  // one CSV newer than the figures: everything is drawn again
  fs::last_write_time(run_dir / "pd.csv.zst", drawn);
  write_figures(run_dir.string(), keep);
  EXPECT_GT(fs::last_write_time(run_dir / "fig_error.png"), kept);
  // without keep_current (robosmc plot) a current figure is drawn again too
  const auto redrawn = fs::last_write_time(run_dir / "fig_error.png");
  fs::last_write_time(run_dir / "fig_error.png", redrawn + hour);
  write_figures(run_dir.string());
  EXPECT_NE(fs::last_write_time(run_dir / "fig_error.png"), redrawn + hour);
}

TEST_F(Figures, DifferentiatorEstimatesAreLoggedBesideTheTruth) {
  std::ofstream(dir_ / "est.yaml") << R"(name: estimates
description: differentiator estimates against the truth, noise-free
plant: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.5], torque_limit: [500, 500]}
initial_state: {q: [0.0, 0.0]}
trajectory: {type: sinusoid, amplitude: [0.3, 0.2], omega: [2.0, 3.0]}
sample_time: 0.001
duration: 2.0
controllers:
  - {name: ssosm, type: ssosm}
  - {name: galicki_diff, type: galicki_tsm, derivatives: differentiator}
)";
  RunOptions o;
  o.scenario = (dir_ / "est.yaml").string();
  o.out_dir = (dir_ / "est").string();
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_scenario(registry(), o, out, err), 0) << err.str();
  const auto ss = columns_after(dir_ / "est" / "ssosm.csv.zst", 1.0);
  const auto zero = std::vector<double>(ss.at("sdot_1").size(), 0.0);
  // the truth is ṡ just after the sample's command; under SSOSM's switching ṡ jumps every sample
  // and the differentiator, which has seen s only up to this sample, is one sample behind it
  EXPECT_LT(rms(ss.at("sdot_hat_1"), ss.at("sdot_1"), 1), 0.05 * rms(ss.at("sdot_1"), zero));
  EXPECT_GT(rms(ss.at("sdot_hat_1"), ss.at("sdot_1"), 0), 0.5 * rms(ss.at("sdot_1"), zero));
  // Galicki's second-order differentiator: q̇ within 1e-3 of its size once converged
  const auto g = columns_after(dir_ / "est" / "galicki_diff.csv.zst", 1.0);
  const auto g_zero = std::vector<double>(g.at("qdot_1").size(), 0.0);
  for (const char* j : {"1", "2"})
    EXPECT_LT(rms(g.at(std::string("qdot_hat_") + j), g.at(std::string("qdot_") + j)),
              1e-3 * rms(g.at(std::string("qdot_") + j), g_zero))
        << j;
  const std::vector<std::string> names = pngs((dir_ / "est").string());
  for (const char* f : {"fig_estimate_ssosm.png", "fig_estimate_galicki_diff.png"})
    EXPECT_NE(std::find(names.begin(), names.end(), f), names.end()) << f;
}

}  // namespace
}  // namespace robosmc::app
