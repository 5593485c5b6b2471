// What robosmc accepts as input (app/scenario/limits.hpp): the size of a file it reads and the
// names that become file or folder names.
#include "app/scenario/limits.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "app/scenario/yaml_node.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

std::string message_of(const std::string& path) {
  try {
    (void)read_input_file(path, "scenario file");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadInputFile, ReadsAFileUpToTheLimitAndNotOneByteMore) {
  test::ScratchDir dir("limits");
  const std::string at_limit((dir / "at_limit").string());
  std::ofstream(at_limit, std::ios::binary) << std::string(kMaxInputBytes, 'x');
  EXPECT_EQ(read_input_file(at_limit, "scenario file").size(), kMaxInputBytes);
  const std::string over((dir / "over").string());
  std::ofstream(over, std::ios::binary) << std::string(kMaxInputBytes + 1, 'x');
  EXPECT_EQ(message_of(over), over + ": the scenario file is larger than the limit of 4 MiB on "
                                     "files robosmc reads (kMaxInputBytes, app/scenario/limits.hpp)");
  EXPECT_EQ(message_of((dir / "absent").string()),
            (dir / "absent").string() + ": cannot open the scenario file");
}

TEST(ReadInputFile, StopsOnAStreamThatNeverEnds) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(message_of("/dev/zero").find("/dev/zero: the scenario file is larger than the limit"),
            std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(CheckFileName, RefusesWhatIsNotOneFileName) {
  EXPECT_FALSE(check_file_name("pd_gravity", "a file"));
  EXPECT_FALSE(check_file_name(".hidden..ok", "a file"));  // no separator: stays in its folder
  EXPECT_FALSE(check_file_name(std::string(kMaxNameLength, 'a'), "a file"));
  auto message = [](const std::string& name) {
    const MaybeError err = check_file_name(name, "a folder");
    return err ? err->message : std::string();
  };
  EXPECT_EQ(message(""), "must not be empty (it names a folder)");
  EXPECT_EQ(message("."), "'.' is not a name (it names a folder)");
  EXPECT_EQ(message(".."), "'..' is not a name (it names a folder)");
  EXPECT_EQ(message("../x"), "'../x' must not contain '/' (it names a folder)");
  EXPECT_EQ(message("a\\b"), "'a\\b' must not contain '\\' (it names a folder)");
  EXPECT_EQ(message("a\nb"), "the name must not contain control characters (it names a folder)");
  EXPECT_EQ(message(std::string(kMaxNameLength + 1, 'a')),
            "'aaaaaaaaaaaaaaaaaaaa…' is 101 characters long, more than the limit of 100 (it names a "
            "folder)");
}

}  // namespace
}  // namespace robosmc::app
