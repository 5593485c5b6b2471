// The heaviest report page robosmc writes, measured: Wang 2020's Panda experiment (its Table 2
// group: five laws, 7 joints, 18,750 samples of chattering torque each) gives its largest page,
// twelve figures. Issue 13's targets: every page at most 5 MB, open in headless Chromium in at
// most 5 s; the bound on the load time here is three times that, for a loaded CI machine
// (measured on 2 idle cores: 4.8 MB, load event at 1.1 s; scripts/report_load.sh measures every
// page under out/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/output/run_scenario.hpp"
#include "app/papers/registry.hpp"
#include "app/report/figures.hpp"
#include "app/report/report.hpp"
#include "support/chromium.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

TEST(ReportLoad, TheWangTable2PageIsUnder5MBAndChromiumOpensItWellUnder15s) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed (Debian: gnuplot-nox)";
  test::ScratchDir scratch("report_load_test");
  const fs::path run = scratch.path() / "panda_7dof";
  RunOptions o;
  o.scenario = ROBOSMC_SOURCE_DIR "/scenarios/wang2020/panda_7dof.yaml";
  o.out_dir = run.string();
  o.controllers = {"FFOTSMCSPO", "FOTSMCSPO", "TSMCSPO", "FOSMCSPO", "SMCSPO"};
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_scenario(registry(), o, out, err), 0) << err.str();

  const std::string page = write_report(run.string());
  // table2 ran, and FFOTSMCSPO of the memory group: report.html holds table2's seven figures and
  // the five observers' estimates, report_memory.html the memory group's six
  EXPECT_EQ(planned_figures(run.string()).size(), 18u);
  long pages = 0;
  for (const auto& entry : fs::directory_iterator(run)) {
    if (entry.path().extension() != ".html") continue;
    ++pages;
    EXPECT_LE(fs::file_size(entry.path()), 5'000'000u) << entry.path();
  }
  EXPECT_EQ(pages, 2);
  const auto bytes = fs::file_size(page);
  EXPECT_GT(bytes, 1'000'000u);  // the figures are in it (7 panels x 5 lines x ~700 columns)

  if (!fs::exists(test::kChromium)) GTEST_SKIP() << "chromium not installed (Debian: chromium)";
  const test::ChromiumResult opened = test::open_in_chromium(test::read_file(page), scratch.path());
  ASSERT_EQ(opened.exit_status, 0) << opened.log;
  EXPECT_EQ(opened.images, 12);
  EXPECT_EQ(opened.shown, 12);
  EXPECT_EQ(opened.errors, 0);
  EXPECT_GE(opened.load_ms, 0.0);
  EXPECT_LE(opened.load_ms, 15'000.0);
  std::cout << "report_load: " << bytes << " bytes, load event at " << opened.load_ms << " ms\n";
}

}  // namespace
}  // namespace robosmc::app
