// A campaign's failed runs link their replay files (docs/replay.md, "Campaigns"): with --record,
// each failed controller run leaves DIR/replays/run<i>_<controller>.replay, named in its
// record's message, which replays bit for bit; runs that pass leave none; --only i --record
// writes run i's replay files into its folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/campaign/run_campaign.hpp"
#include "app/output/replay.hpp"
#include "app/papers/registry.hpp"
#include "support/scratch_dir.hpp"
#include "tiny_campaign.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

class CampaignReplays : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "tiny.yaml") << test_campaign::scenario("0.03"); }
  // runs the campaign with `error_bound` [rad] (1e-9: every run fails its bound)
  int run(const std::string& error_bound, const std::string& out, bool record = true,
          std::optional<std::uint64_t> only = std::nullopt) {
    std::ofstream(dir_ / "c.yaml") << test_campaign::campaign("replays", 3, 1, error_bound);
    CampaignOptions o;
    o.file = (dir_ / "c.yaml").string();
    o.out_dir = (dir_ / out).string();
    o.quiet = true;
    o.record = record;
    o.only = only;
    std::ostringstream sink;
    return run_campaign(registry(), o, sink, err_);
  }
  test::ScratchDir scratch_{"campaign_replays"};
  const fs::path& dir_ = scratch_.path();
  std::ostringstream err_;
};

TEST_F(CampaignReplays, FailedRunsLeaveReplayFilesNamedInTheirRecords) {
  ASSERT_EQ(run("1e-9", "failing"), 0) << err_.str();
  const CampaignRecords records((dir_ / "failing" / "campaign.sqlite").string(),
                                CampaignRecords::Mode::read);
  int replays = 0;
  for (std::uint64_t i = 0; i < 2; ++i) {  // 1 draw x 2 noise levels
    const auto record = records.record(i);
    ASSERT_TRUE(record);
    for (const ControllerRecord& c : record->controllers) {
      SCOPED_TRACE(c.controller);
      EXPECT_EQ(c.status, "bound_exceeded");
      const std::string file = "replays/run" + std::to_string(i) + "_" + c.controller + ".replay";
      EXPECT_NE(c.message.find("; replay: " + file), std::string::npos) << c.message;
      const std::string path = (dir_ / "failing" / file).string();
      ASSERT_TRUE(fs::exists(path));
      const ReplayFile f = ReplayFile::read(path);
      EXPECT_EQ(f.samples(), 30u);
      EXPECT_EQ(replay_controller(registry(), f, {path, "", {}, ""}).differing, 0u);
      ++replays;
    }
  }
  EXPECT_EQ(replays, 4);
}

TEST_F(CampaignReplays, PassingRunsAndRunsWithoutRecordLeaveNone) {
  ASSERT_EQ(run("10", "passing"), 0) << err_.str();
  EXPECT_FALSE(fs::exists(dir_ / "passing" / "replays"));
  ASSERT_EQ(run("1e-9", "unrecorded", false), 0) << err_.str();
  EXPECT_FALSE(fs::exists(dir_ / "unrecorded" / "replays"));
  // --only i --record: run i's folder has a replay file per controller
  ASSERT_EQ(run("10", "passing", true, 1), 0) << err_.str();
  for (const char* c : {"pd", "ct"}) {
    const std::string path = (dir_ / "passing" / "runs" / "1" / (std::string(c) + ".replay")).string();
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_EQ(replay_controller(registry(), ReplayFile::read(path), {path, "", {}, ""}).differing,
              0u);
  }
}

}  // namespace
}  // namespace robosmc::app
