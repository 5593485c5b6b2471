// Output folders written whole or not at all (app/output/staged_folder.hpp): which targets are
// accepted, that an earlier robosmc folder is replaced whole, that nothing stays on failure.
#include "app/output/staged_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "app/scenario/yaml_node.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string refusal(const std::string& target) {
  try {
    StagedFolder staged(target);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

class Staged : public ::testing::Test {
 protected:
  test::ScratchDir scratch_{"staged"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(Staged, ANewFolderAppearsWholeOnCommitOnly) {
  const fs::path target = dir_ / "deep" / "out";
  {
    StagedFolder staged(target.string());
    std::ofstream(fs::path(staged.path()) / "a.csv") << "t\n";
    EXPECT_FALSE(fs::exists(target));  // nothing at the target before commit
    EXPECT_EQ(fs::path(staged.path()).parent_path(), target.parent_path());
    staged.commit();
    EXPECT_EQ(staged.path(), target.string());
  }
  EXPECT_EQ(names_in(target), (std::vector<std::string>{".robosmc", "a.csv"}));
  EXPECT_EQ(names_in(dir_ / "deep"), (std::vector<std::string>{"out"}));  // no staging left
}

TEST_F(Staged, WithoutCommitNothingStays) {
  {
    StagedFolder staged((dir_ / "out").string());
    std::ofstream(fs::path(staged.path()) / "a.csv") << "t\n";
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  // an earlier folder is left as it was
  fs::create_directory(dir_ / "out");
  std::ofstream(dir_ / "out" / kOutputMarker) << "";
  std::ofstream(dir_ / "out" / "old.csv") << "old\n";
  { StagedFolder staged((dir_ / "out").string()); }
  EXPECT_EQ(names_in(dir_ / "out"), (std::vector<std::string>{".robosmc", "old.csv"}));
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"out"}));
}

TEST_F(Staged, AnEarlierRobosmcFolderIsReplacedWholeAndAnEmptyOneIsUsed) {
  fs::create_directory(dir_ / "out");
  std::ofstream(dir_ / "out" / kOutputMarker) << "";
  std::ofstream(dir_ / "out" / "stale.csv") << "from an earlier run\n";
  StagedFolder staged((dir_ / "out/").string());  // a trailing '/' names the same folder
  std::ofstream(fs::path(staged.path()) / "new.csv") << "t\n";
  staged.commit();
  EXPECT_EQ(names_in(dir_ / "out"), (std::vector<std::string>{".robosmc", "new.csv"}));
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"out"}));

  fs::create_directory(dir_ / "empty");
  StagedFolder into_empty((dir_ / "empty").string());
  into_empty.commit();
  EXPECT_EQ(names_in(dir_ / "empty"), (std::vector<std::string>{".robosmc"}));
}

TEST_F(Staged, RefusesAForeignFolderAFileTheRootAndAnUnwritablePlace) {
  fs::create_directory(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "keep me\n";
  const std::string mine = (dir_ / "mine").string();
  EXPECT_EQ(refusal(mine), "output folder " + mine +
                               ": is not empty and was not written by robosmc (no .robosmc file "
                               "in it); name a new or an empty folder (one written by a robosmc "
                               "older than the marker: remove it once)");
  EXPECT_EQ(names_in(dir_ / "mine"), (std::vector<std::string>{"notes.txt"}));
  EXPECT_THROW(check_output_target(mine), ScenarioError);

  const std::string file = (dir_ / "mine" / "notes.txt").string();
  EXPECT_EQ(refusal(file), "output folder " + file + ": exists and is not a folder");
  EXPECT_EQ(refusal("/"), "output folder /: is the root folder; name a new or an empty folder");
  EXPECT_NE(refusal((dir_ / "mine" / ".." / "..").string()).find("output folder"),
            std::string::npos);  // the scratch folder's parent, the temp folder: not empty
  const std::string under_file = file + "/sub";
  EXPECT_EQ(refusal(under_file).rfind("output folder " + under_file + ": cannot create ", 0), 0u)
      << refusal(under_file);
  EXPECT_EQ(refusal(""), "output folder: expected a folder name, got \"\"");
  // nothing was created by any refusal
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"mine"}));
}

TEST_F(Staged, CommitChecksTheTargetAgain) {
  const fs::path target = dir_ / "out";
  StagedFolder staged(target.string());
  fs::create_directory(target);  // someone else's files appear while the runs run
  std::ofstream(target / "theirs.txt") << "\n";
  EXPECT_THROW(staged.commit(), ScenarioError);
  EXPECT_EQ(names_in(target), (std::vector<std::string>{"theirs.txt"}));
}

}  // namespace
}  // namespace robosmc::app
