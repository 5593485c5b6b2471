// Figures and the HTML report of an output folder: the figure set follows the logged columns,
// the files are real PNG/SVG, the page is self-contained, and headless Chromium displays every
// figure without a console error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/papers/ensemble.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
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
  void SetUp() override {
    fs::create_directories(dir_ / "run");
    std::ofstream(dir_ / "s.yaml") << kScenario;
    RunOptions o;
    o.scenario = (dir_ / "s.yaml").string();
    o.out_dir = (dir_ / "run").string();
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

  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_SKIP() << "chromium not installed (Debian: chromium)";
  // the page plus a probe: errors caught from the start, figures counted after load
  std::string probed = html;
  probed.insert(probed.find("<head>") + 6,
                "<script>window.robosmcErrors=0;window.addEventListener('error',"
                "()=>{window.robosmcErrors++;});</script>");
  probed.insert(probed.rfind("</body>"),
                "<script>window.addEventListener('load',()=>{const all=[...document.images];"
                "const shown=all.filter(i=>i.complete&&i.naturalWidth>0&&"
                "i.getBoundingClientRect().height>0).length;const p=document.createElement('p');"
                "p.id='robosmc-check';p.textContent='figures '+shown+' of '+all.length+"
                "' errors '+window.robosmcErrors;document.body.appendChild(p);});</script>");
  std::ofstream(dir_ / "probe.html") << probed;
  const std::string command =
      std::string("timeout 90 ") + chromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --enable-logging=stderr --v=0 --virtual-time-budget=10000 --user-data-dir='" +
      (dir_ / "profile").string() + "' --dump-dom 'file://" + (dir_ / "probe.html").string() +
      "' >'" + (dir_ / "dom.html").string() + "' 2>'" + (dir_ / "chromium.log").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file(dir_ / "chromium.log");
  const std::string dom = read_file(dir_ / "dom.html");
  const std::string log = read_file(dir_ / "chromium.log");
  EXPECT_NE(dom.find("<p id=\"robosmc-check\">figures 7 of 7 errors 0</p>"), std::string::npos)
      << dom.substr(dom.find("robosmc-check") == std::string::npos ? 0 : dom.find("robosmc-check"),
                    200);
  EXPECT_EQ(log.find("CONSOLE"), std::string::npos) << log;
}

}  // namespace
}  // namespace robosmc::app
