// Figures and the HTML report of an output folder: the figure set follows the logged columns,
// the files are real PNG/SVG, the page is self-contained, and headless Chromium displays every
// figure without a console error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/papers/ensemble.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "support/chromium.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// a two-link arm: PD (no s_i) and Wang's FFOTSMCSPO with defaults (s_i, psi_hat_i, true psi_i)
const char* kScenario = R"(name: report_tiny
description: figures and report test
plant:
  type: planar_arm
  lengths: [1.0, 0.8]
  masses: [2.0, 1.5]
  torque_limit: [150, 60]
initial_state:
  q: [-0.2, 0.0]
trajectory:
  type: cubic
  q1: [0.0, 1.0]
  duration: 1.0
sample_time: 0.001
duration: 1.2
seed: 3
controllers:
  - name: pd
    type: pd
    kp: [400, 200]
    kd: 20
  - name: ffotsmc
    type: ffotsmc_spo
)";

using test::read_file;

class Report : public ::testing::Test {
 protected:
  void SetUp() override { run(kScenario, "run"); }
  // runs the scenario text into dir_/folder
  void run(const std::string& scenario, const std::string& folder) {
    std::ofstream(dir_ / (folder + ".yaml")) << scenario;
    RunOptions o;
    o.scenario = (dir_ / (folder + ".yaml")).string();
    o.out_dir = (dir_ / folder).string();
    o.quiet = true;
    std::ostringstream out, err;
    ASSERT_EQ(run_scenario(registry(), o, out, err), 0) << err.str();
  }
  test::ScratchDir scratch_{"report_test"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(Report, PlansOneFigurePerQuantityAndAnEstimatePerObserver) {
  std::vector<std::string> pngs;
  for (const auto& f : planned_figures((dir_ / "run").string())) pngs.push_back(f.png);
  // e, its norm, the end effector, tau and the metric bars for both; s only from ffotsmc; the
  // estimate only where psi_hat and psi are both logged
  EXPECT_EQ(pngs, (std::vector<std::string>{"fig_error.png", "fig_error_norm.png",
                                            "fig_ee_error.png", "fig_torque.png", "fig_sliding.png",
                                            "fig_metrics.png", "fig_estimate_ffotsmc.png"}));
  EXPECT_EQ(output_folders(dir_.string()), std::vector<std::string>{(dir_ / "run").string()});
}

TEST_F(Report, ShowsACompareMatrixFoundAtOrOneBelowTheFolder) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  fs::create_directories(dir_ / "compare");
  std::ofstream(dir_ / "compare" / "compare.json") << R"({"what": "the same reference for all",
    "matrix": [{"plant": "edda", "controller": "pd", "status": "ok", "rms_norm": 0.0373,
                "mae_max": 0.0284, "chattering_max": 44.3, "max_abs_tau": 45.2,
                "saturated_share": 0.25}]})";
  const std::string html = read_file(write_report(dir_.string()));
  EXPECT_NE(html.find("Controller × plant matrix"), std::string::npos);
  EXPECT_NE(html.find("<code>compare</code>. the same reference for all"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>edda</td><td>pd</td><td>ok</td><td>3.730e-02</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>25.0</td>"), std::string::npos);  // saturated share in percent
}

TEST_F(Report, ListsAReproductionsEnsembleClaims) {
  // what `robosmc reproduce` leaves in the single-run folder: its ensemble's verdicts (the
  // campaign's own folder gets a campaign section: campaign_report_test)
  const stats::Proportion share = stats::wilson(3, 30, 0.95);
  nlohmann::json ensemble = {
      {"campaign", "c.yaml"},
      {"draws", 30},
      {"varied", "noise seed per draw"},
      {"folder", "ensemble"},
      {"confidence_level", 0.95},
      {"claims", nlohmann::json::array({claim_json("pd < ffotsmc", share)})}};
  record_ensemble((dir_ / "run").string(), ensemble);
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  const std::string html = read_file(write_report(dir_.string()));
  EXPECT_NE(html.find("Claims over the ensemble"), std::string::npos);
  EXPECT_NE(html.find("<li>pd &lt; ffotsmc: " + holds_in(share) + "</li>"), std::string::npos);
}

// how many times `what` occurs in `text`
long count(const std::string& text, const std::string& what) {
  long n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(Report, AParentGetsAnIndexAndEachFolderItsPagesOnePerFigureGroup) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  // a second folder whose scenario draws its controllers in two groups
  std::string grouped = kScenario;
  grouped.replace(grouped.find("report_tiny"), 11, "report_grouped");
  grouped += R"(figures:
  - name: first
    title: "the PD"
    controllers: [pd]
  - name: second
    title: "the sliding mode"
    controllers: [ffotsmc]
)";
  run(grouped, "grouped");

  const std::string index = read_file(write_report(dir_.string()));
  EXPECT_EQ(count(index, "<img"), 0);  // the index holds the tables, not the figures
  EXPECT_EQ(count(index, "<table class=\"summary\">"), 2);
  for (const char* page : {"run/report.html", "grouped/report.html", "grouped/report_second.html"})
    EXPECT_EQ(count(index, std::string("href=\"") + page + "\""), 1) << page;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "report_.html"));  // one group: one page
  EXPECT_FALSE(fs::exists(dir_ / "grouped" / "report_first.html"));

  // every figure of a folder is on exactly one of its pages: its group's (an estimate with the
  // group that draws its controller)
  for (const char* folder : {"run", "grouped"}) {
    std::map<std::string, std::string> pages;
    for (const auto& entry : fs::directory_iterator(dir_ / folder))
      if (entry.path().extension() == ".html")
        pages[entry.path().filename().string()] = read_file(entry.path());
    long shown = 0;
    for (const auto& [name, html] : pages) shown += count(html, "<img");
    const std::vector<Figure> planned = planned_figures((dir_ / folder).string());
    EXPECT_EQ(shown, static_cast<long>(planned.size())) << folder;
    for (const Figure& f : planned) {
      const std::string page = f.group == "second" ? "report_second.html" : "report.html";
      EXPECT_EQ(count(pages[page], "<a href=\"" + f.svg + "\">"), 1) << folder << " " << f.svg;
    }
  }
  EXPECT_EQ(planned_figures((dir_ / "grouped").string()).back().svg, "fig_estimate_ffotsmc.svg");
  const std::string second = read_file(dir_ / "grouped" / "report_second.html");
  EXPECT_NE(second.find("second: the sliding mode"), std::string::npos);
  EXPECT_NE(read_file(dir_ / "grouped" / "report.html").find("href=\"report_second.html\""),
            std::string::npos);
}

TEST_F(Report, WritesPngSvgAndASelfContainedPageThatChromiumDisplays) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  const fs::path run = dir_ / "run";
  const std::string page = write_report(run.string());
  for (const auto& f : planned_figures(run.string())) {
    const std::string png = read_file(run / f.png);
    ASSERT_GT(png.size(), 8u) << f.png;
    EXPECT_EQ(png.substr(1, 3), "PNG") << f.png;
    EXPECT_NE(read_file(run / f.svg).find("<svg"), std::string::npos) << f.svg;
  }
  const std::string html = read_file(page);
  // self-contained: seven figures as SVG data: URIs, no other src; the links are to the PNG and
  // SVG files beside the page
  const std::regex data_uri("src=\"data:image/svg\\+xml;charset=utf-8,");
  EXPECT_EQ(std::distance(std::sregex_iterator(html.begin(), html.end(), data_uri),
                          std::sregex_iterator()),
            7);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  const std::regex link("href=\"([^\"]*)\"");
  long links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it, ++links)
    EXPECT_TRUE(fs::exists(fs::path(page).parent_path() / (*it)[1].str())) << (*it)[1];
  EXPECT_EQ(links, 14);
  // the embedded SVG is the file's, decoded
  const std::size_t at = html.find("charset=utf-8,") + 14;
  std::string decoded;
  for (std::size_t k = at; html[k] != '"'; ++k) {
    if (html[k] != '%') { decoded += html[k]; continue; }
    decoded += static_cast<char>(std::stoi(html.substr(k + 1, 2), nullptr, 16));
    k += 2;
  }
  EXPECT_EQ(decoded, read_file(run / planned_figures(run.string()).front().svg));
  EXPECT_NE(html.find("scenario_sha256"), std::string::npos);
  EXPECT_NE(html.find("<td>ffotsmc</td>"), std::string::npos);
  EXPECT_NE(html.find("name: report_tiny"), std::string::npos);  // the scenario file itself

  if (!fs::exists(test::kChromium)) GTEST_SKIP() << "chromium not installed (Debian: chromium)";
  const test::ChromiumResult shown = test::open_in_chromium(html, dir_);
  ASSERT_EQ(shown.exit_status, 0) << shown.log;
  EXPECT_EQ(shown.images, 7) << shown.log;
  EXPECT_EQ(shown.shown, 7);
  EXPECT_EQ(shown.errors, 0);
  EXPECT_EQ(shown.log.find("CONSOLE"), std::string::npos) << shown.log;
}

}  // namespace
}  // namespace robosmc::app
