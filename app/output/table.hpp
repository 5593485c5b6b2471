#pragma once
/// \file
/// One table printer for the command line's text tables (`robosmc run`, `robosmc compare`, the
/// reproductions) and the number formats their cells use.
///
/// A Table is a list of columns; each column pads its cells to a width in bytes, as std::setw and
/// printf's "%-10s" do (a longer cell is never cut), aligned left or right, then prints the
/// column's `after` text (a separator such as " " or " | "). A line is the table's indent and its
/// cells. Cells arrive formatted, e.g. by the helpers below:
/// \code
///   const Table t({{"controller", 14}, {"MAE [rad]", 12, Align::right}}, "  ");
///   t.header(out);                                  // "  controller       MAE [rad]\n"
///   t.row(out, {"pd", format_scientific(6.1e-5, 4)});  // "  pd               6.100e-05\n"
/// \endcode
/// Table::markdown() makes a Markdown table instead: "| a | b |", then the "|---|---|" rule.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace robosmc::app {

enum class Align { left, right };

struct Column {
  // not explicit: {"header", width, align, after} with the trailing ones left out
  Column(std::string header_ = "", std::size_t width_ = 0, Align align_ = Align::left,
         std::string after_ = "")
      : header(std::move(header_)), width(width_), align(align_), after(std::move(after_)) {}

  std::string header;
  std::size_t width;  ///< cells shorter than this many bytes are padded with spaces
  Align align;
  std::string after;  ///< printed after each of the column's cells, header included
};

class Table {
 public:
  explicit Table(std::vector<Column> columns, std::string indent = "");
  /// "| h1 | h2 |" and the "|---|---|" rule: columns of width 0 separated by " | ".
  static Table markdown(const std::vector<std::string>& headers);

  /// The header line (the column headers as a row); for a Markdown table also the rule.
  void header(std::ostream& out) const;
  /// One line of `cells`, one per column (throws std::invalid_argument otherwise), and '\n'.
  void row(std::ostream& out, const std::vector<std::string>& cells) const;
  /// The same line without its '\n'.
  std::string line(const std::vector<std::string>& cells) const;

  const std::vector<Column>& columns() const noexcept { return columns_; }

 private:
  std::vector<Column> columns_;
  std::string indent_;
  bool markdown_ = false;
};

/// v in scientific notation with `significant` digits, as printf "%.{significant−1}e":
/// format_scientific(6.1234e-5, 4) = "6.123e-05"; NaN is "nan", as printf writes it.
std::string format_scientific(double v, int significant);
/// v with `decimals` digits after the point, as printf "%.{decimals}f": format_fixed(2.5, 3) =
/// "2.500".
std::string format_fixed(double v, int decimals);
/// v with at most `significant` digits, as printf "%.{significant}g" and an ostream's default
/// format: format_general(0.0123456, 3) = "0.0123", format_general(1600, 3) = "1.6e+03".
std::string format_general(double v, int significant);

}  // namespace robosmc::app
