// `robosmc compare` on bad input: a bad scenario after a good one exits 2 and leaves no folder,
// the good one's included (its outputs are staged, app/output/staged_folder.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/papers/compare.hpp"
#include "app/scenario/exit_status.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

TEST(CompareBadInput, ABadScenarioAfterAGoodOneLeavesNothing) {
  test::ScratchDir dir("compare_bad");
  std::string good =
      test::read_file(ROBOSMC_SOURCE_DIR "/scenarios/basics/planar2_pd_vs_computed_torque.yaml");
  good.replace(good.find("duration: 4.0 "), 14, "duration: 0.2 ");
  std::string bad = good;
  bad.replace(bad.find("kd: [40.0, 20.0]"), 16, "kd: fast");
  fs::create_directory(dir / "scenarios");
  std::ofstream(dir / "scenarios" / "a_good.yaml") << good;  // runs first (sorted)
  std::ofstream(dir / "scenarios" / "b_bad.yaml") << bad;
  CompareOptions o;
  o.out_dir = (dir / "out").string();
  o.scenario_dir = (dir / "scenarios").string();
  o.report = false;
  std::ostringstream out, err;
  EXPECT_EQ(run_compare(o, out, err), kExitBadInput);
  const std::string message = err.str();
  EXPECT_NE(message.find("b_bad.yaml: line 28: controllers[0].kd: expected a number"),
            std::string::npos)
      << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path())) left.push_back(e.path().string());
  EXPECT_EQ(left, std::vector<std::string>{(dir / "scenarios").string()});

  // with the bad file gone, the good one's folder is there, staged into place
  fs::remove(dir / "scenarios" / "b_bad.yaml");
  std::ostringstream out2, err2;
  ASSERT_EQ(run_compare(o, out2, err2), kExitOk) << err2.str();
  EXPECT_TRUE(fs::exists(dir / "out" / "a_good" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "compare.json"));
  EXPECT_NE(out2.str().find("wrote " + (dir / "out" / "compare.json").string()), std::string::npos)
      << out2.str();
}

}  // namespace
}  // namespace robosmc::app
