// summary.json read back (read_summary_file): checked like a scenario, one message naming the
// file, the key and what was expected; `robosmc report` and `plot` exit 2 on it, not with a raw
// JSON library exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/plot_command.hpp"
#include "app/cli/report_command.hpp"
#include "app/output/output_folder.hpp"
#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

class SummaryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string s =
        test::read_file(ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml");
    s.replace(s.find("duration: 4.0 "), 14, "duration: 0.6 ");  // moving from t0 = 0.5 s
    std::ofstream(dir_ / "s.yaml") << s;
    RunOptions o;
    o.scenario = (dir_ / "s.yaml").string();
    o.out_dir = folder_.string();
    o.quiet = true;
    std::ostringstream out, err;
    ASSERT_EQ(run_scenario(registry(), o, out, err), kExitOk) << err.str();
    good_ = nlohmann::json::parse(test::read_file(folder_ / "summary.json"));
  }

  /// The message of reading `summary` back ("" when it is accepted).
  std::string message(const nlohmann::json& summary) { return message(summary.dump()); }
  std::string message(const std::string& text) {
    std::ofstream(folder_ / "summary.json", std::ios::trunc) << text;
    try {
      (void)read_summary_file(path());
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  std::string path() const { return (folder_ / "summary.json").string(); }

  test::ScratchDir scratch_{"summary_file"};
  const fs::path& dir_ = scratch_.path();
  const fs::path folder_ = dir_ / "run";
  nlohmann::json good_;
};

TEST_F(SummaryFile, WhatRobosmcWritesReadsBack) {
  EXPECT_EQ(message(good_), "");
  EXPECT_EQ(read_summary_file(path())["runs"].size(), 3u);
}

TEST_F(SummaryFile, AFieldOfTheWrongTypeNamesFileAndKey) {
  nlohmann::json s = good_;
  s["runs"] = "oops";
  EXPECT_EQ(message(s), path() + ": runs: expected a list, got string");
  s = good_;
  s["runs"][1]["samples"] = -3;
  EXPECT_EQ(message(s), path() + ": runs[1].samples: expected a whole number >= 0");
  s = good_;
  s["runs"][0]["metrics"]["mae"] = {1.0, "x"};
  EXPECT_EQ(message(s), path() + ": runs[0].metrics.mae: expected a number or null, got string");
  s = good_;
  s["figures"] = {{{"name", "all"}, {"zoom", {1}}}};
  EXPECT_EQ(message(s), path() + ": figures[0].zoom: expected [begin, end] in seconds");
  s = good_;
  s["scenario"] = 7;
  EXPECT_EQ(message(s), path() + ": scenario: expected a string, got number");
  EXPECT_EQ(message(std::string("[1, 2]")), path() + ": (top level): expected an object, got array");
}

TEST_F(SummaryFile, ATimeSeriesMustBeAFileOfTheFolder) {
  nlohmann::json s = good_;
  s["runs"][0]["timeseries"] = "../../../etc/passwd";
  EXPECT_EQ(message(s), path() + ": runs[0].timeseries: '../../../etc/passwd' must not contain "
                                 "'/' (it names a file)");
}

TEST_F(SummaryFile, NotJsonOrTooLarge) {
  EXPECT_EQ(message(std::string("{\"runs\": [")), path() + ": not valid JSON at byte 11");
  const std::string spaces((std::size_t{4} << 20) + 1, ' ');
  EXPECT_NE(message(spaces).find("larger than the limit of 4 MiB"), std::string::npos);
}

TEST_F(SummaryFile, ReportAndPlotExitTwoWithTheMessage) {
  nlohmann::json s = good_;
  s["runs"] = "oops";
  std::ofstream(folder_ / "summary.json", std::ios::trunc) << s.dump();
  for (auto* command : {&run_report, &run_plot}) {
    std::ostringstream out, err;
    EXPECT_EQ(command(folder_.string(), out, err), kExitBadInput);
    EXPECT_NE(err.str().find(path() + ": runs: expected a list, got string"), std::string::npos)
        << err.str();
    EXPECT_EQ(err.str().find("json.exception"), std::string::npos) << err.str();
  }
}

TEST_F(SummaryFile, AFieldTheCheckLeavesToTheReportStillExitsTwoNamingTheFile) {
  nlohmann::json s = good_;
  s["ensemble"] = {{"claims", "not a list"}};  // read by the report's ensemble section only
  std::ofstream(folder_ / "summary.json", std::ios::trunc) << s.dump();
  std::ostringstream out, err;
  EXPECT_EQ(run_report(folder_.string(), out, err), kExitBadInput);
  EXPECT_NE(err.str().find(folder_.string() + "/summary.json: not as robosmc writes it ("),
            std::string::npos)
      << err.str();
}

TEST_F(SummaryFile, ReportChecksACompareMatrixToo) {
  std::ofstream(dir_ / "compare.json") << R"({"matrix": [{"plant": "edda", "rms_norm": "low"}]})";
  std::ostringstream out, err;
  EXPECT_EQ(run_report(dir_.string(), out, err), kExitBadInput);
  EXPECT_NE(err.str().find((dir_ / "compare.json").string() +
                           ": matrix[0].rms_norm: expected a number or null"),
            std::string::npos)
      << err.str();
}

}  // namespace
}  // namespace robosmc::app
