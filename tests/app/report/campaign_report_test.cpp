// robosmc report on a campaign folder: the statistics as tables and the campaign's figures
// (box plots, failures per grid value, rms against a drawn number), drawn from the records.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/campaign/run_campaign.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "app/scenario/exit_status.hpp"
#include "robosmc/stats/ensemble.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

const char* kScenario = R"(name: tiny
plant: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.8]}
trajectory: {type: quintic, q1: [0.5, 0.5], duration: 0.1}
sample_time: 0.001
duration: 0.3
sensors: {position_noise_std: 1.0e-4}
controllers:
  - {name: pd, type: pd, kp: 400.0, kd: 40.0}
  - {name: weak, type: pd, kp: 4.0, kd: 0.4}
)";

const char* kCampaign = R"(name: tiny_campaign
scenario: tiny.yaml
draws: 12
error_bound: 0.6
vary:
  - key: plant.masses
    scale: {uniform: [0.8, 1.2]}
  - key: sensors.position_noise_std
    set: [1.0e-5, 1.0e-3]
    labels: [quiet, loud]
)";

TEST(CampaignReport, TablesAndFiguresFromTheRecords) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  test::ScratchDir dir("campaign_report");
  std::ofstream(dir / "tiny.yaml") << kScenario;
  std::ofstream(dir / "c.yaml") << kCampaign;
  CampaignOptions o;
  o.file = (dir / "c.yaml").string();
  o.out_dir = (dir / "out").string();
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_campaign(registry(), o, out, err), kExitOk) << err.str();

  const std::string html = test::read_file(write_report(o.out_dir));
  for (const char* png :
       {"fig_campaign_boxes.png", "fig_campaign_vs_0.png", "fig_campaign_failures_1.png"}) {
    const std::string bytes = test::read_file(dir / "out" / png);
    ASSERT_GT(bytes.size(), 1000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
    EXPECT_NE(html.find(png), std::string::npos) << png;
  }
  EXPECT_NE(html.find("campaign tiny_campaign"), std::string::npos);
  EXPECT_NE(html.find("Failed runs per value of <code>sensors.position_noise_std</code>"),
            std::string::npos);
  // the table prints summary.json's estimate with only the digits its CI supports
  const auto s = nlohmann::json::parse(test::read_file(dir / "out" / "summary.json"));
  const auto& rms = s["controllers"]["pd"]["metrics"]["rms_norm"];
  ASSERT_EQ(rms["finite"], 24);
  const std::string pd_rms =
      stats::format_estimate(rms["mean"].get<double>(),
                             {rms["mean_ci"][0].get<double>(), rms["mean_ci"][1].get<double>()});
  EXPECT_NE(html.find("<td>" + pd_rms + "</td>"), std::string::npos) << pd_rms;
  // the weak PD (max |e| about 1 rad) exceeds the 0.6 rad bound in every run, the PD (about
  // 0.4 rad) in none: 24 of 24 failed, and pd wins every pair
  EXPECT_EQ(s["controllers"]["weak"]["failures"]["failed"], 24);
  EXPECT_EQ(s["controllers"]["weak"]["failures"]["bound_exceeded"], 24);
  EXPECT_EQ(s["controllers"]["pd"]["failures"]["failed"], 0);
  EXPECT_EQ(s["comparisons"][0]["a_better"], 24);
  EXPECT_NE(html.find("100 % [86, 100]"), std::string::npos);
}

}  // namespace
}  // namespace robosmc::app
