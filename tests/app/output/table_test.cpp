// The text table printer and its number formats, against literal expected strings.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "app/output/table.hpp"

namespace robosmc::app {
namespace {

TEST(Table, PadsLeftAndRightAlignedCellsToTheirWidths) {
  const Table t({{"name", 6}, {"value", 8, Align::right}, {"unit"}}, "  ");
  std::ostringstream out;
  t.header(out);
  t.row(out, {"pd", "1.5", "rad"});
  t.row(out, {"smc", "-20.25", ""});
  EXPECT_EQ(out.str(),
            "  name     valueunit\n"
            "  pd         1.5rad\n"
            "  smc     -20.25\n");
}

TEST(Table, NeverCutsALongCellAndPrintsEachColumnsAfterText) {
  // width 3 plus " " after: at least one space between cells, as "%-3s " would give
  const Table t(
      {{"a", 3, Align::left, " "}, {"b", 4, Align::right, "%/"}, {"c", 0, Align::left, "|"}});
  EXPECT_EQ(t.line({"abcdef", "1", "x"}), "abcdef    1%/x|");
  EXPECT_EQ(t.line({"ab", "12345", ""}), "ab  12345%/|");
}

TEST(Table, RejectsARowWithTheWrongNumberOfCells) {
  const Table t({{"a"}, {"b"}});
  EXPECT_THROW(t.line({"only one"}), std::invalid_argument);
  EXPECT_THROW(t.line({"1", "2", "3"}), std::invalid_argument);
}

TEST(Table, MarkdownHasTheRuleAfterItsHeader) {
  const Table t = Table::markdown({"controller", "steady ‖e‖ [rad]"});
  std::ostringstream out;
  t.header(out);
  t.row(out, {"pd", "1.00e-04"});
  EXPECT_EQ(out.str(),
            "| controller | steady ‖e‖ [rad] |\n"
            "|---|---|\n"
            "| pd | 1.00e-04 |\n");
}

TEST(Table, WidthsCountBytesAsSetwDoes) {
  const Table t({{"", 8}, {"", 0}});
  EXPECT_EQ(t.line({"±1", "|"}), "±1     |");  // "±" is two bytes
}

TEST(TableFormat, Scientific) {
  EXPECT_EQ(format_scientific(6.12345e-5, 4), "6.123e-05");
  EXPECT_EQ(format_scientific(2.0, 3), "2.00e+00");
  EXPECT_EQ(format_scientific(-1234.5, 2), "-1.2e+03");
  EXPECT_EQ(format_scientific(5e-4, 1), "5e-04");
  EXPECT_EQ(format_scientific(std::nan(""), 4), "nan");
}

TEST(TableFormat, Fixed) {
  EXPECT_EQ(format_fixed(2.5, 3), "2.500");
  EXPECT_EQ(format_fixed(12.345678, 4), "12.3457");
  EXPECT_EQ(format_fixed(99.6, 0), "100");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 1), "inf");
}

TEST(TableFormat, GeneralAsAnOstreamsDefault) {
  EXPECT_EQ(format_general(0.0123456, 3), "0.0123");
  EXPECT_EQ(format_general(1600.0, 3), "1.6e+03");
  EXPECT_EQ(format_general(40.0, 3), "40");
  EXPECT_EQ(format_general(1e-5, 6), "1e-05");
  EXPECT_EQ(format_general(0.1 + 0.2, 17), "0.30000000000000004");
  std::ostringstream os;
  os.precision(4);
  os << 0.000123456;
  EXPECT_EQ(format_general(0.000123456, 4), os.str());
}

}  // namespace
}  // namespace robosmc::app
