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

// Found by fuzz/campaign_fuzz: a byte that is not UTF-8 reached summary.json's or a record's
// JSON writer, which threw its own exception (exit 1 after the runs, a raw library message).
TEST(CheckUtf8, AcceptsUtf8AndNamesTheFirstBadByte) {
  EXPECT_FALSE(check_utf8(""));
  EXPECT_FALSE(check_utf8("name: pd\n"));
  EXPECT_FALSE(
      check_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF"));  // é € 😀 U+10FFFF
  auto message = [](const std::string& text) {
    const MaybeError err = check_utf8(text);
    return err ? err->message : std::string();
  };
  EXPECT_EQ(message("a: 1\nname: pd\xFF\n"),
            "line 2, column 9: byte 0xFF is not UTF-8 (robosmc reads UTF-8 text)");
  EXPECT_EQ(message("\xC0\x80").substr(0, 33),
            "line 1, column 1: byte 0xC0 is no");  // overlong NUL
  EXPECT_NE(message("\xE0\x80\xAF"), "");          // overlong '/'
  EXPECT_NE(message("\xED\xA0\x80"), "");          // a surrogate, U+D800
  EXPECT_NE(message("\xF4\x90\x80\x80"), "");      // above U+10FFFF
  EXPECT_NE(message("\xF5\x80\x80\x80"), "");      // no such lead byte
  EXPECT_NE(message("ok \xE2\x82"), "");           // cut short at the end
  EXPECT_NE(message("\xE2\x28\xA1"), "");          // a bad continuation byte
  EXPECT_EQ(message("\xC3\xA9\xFF").substr(0, 17),
            "line 1, column 2:");  // columns count characters
  // YAML text (found by fuzz/campaign_fuzz: yaml-cpp read "\x1C\x00_" as "\x1C\xA0", not UTF-8)
  EXPECT_FALSE(check_utf8(std::string("a\x1C\0b", 4)));  // UTF-8, though not YAML
  EXPECT_FALSE(check_utf8("tab\tcr\r\nnel \xC2\x85 nbsp \xC2\xA0", true));
  const MaybeError control = check_utf8(std::string("k: a\n  b\x1C\0", 9), true);
  ASSERT_TRUE(control);
  EXPECT_EQ(control->message, "line 2, column 4: control character U+001C is not allowed in YAML text");
  EXPECT_TRUE(check_utf8(std::string("a\0", 2), true));
  EXPECT_TRUE(check_utf8("a\x7F", true));
  EXPECT_TRUE(check_utf8("a\xC2\x80", true));      // a C1 control
  EXPECT_TRUE(check_utf8("a\xEF\xBF\xBF", true));  // U+FFFF
}

}  // namespace
}  // namespace robosmc::app
