#pragma once
/// \file
/// Inside the report room (not for other rooms): the plan of an output folder's figures, which
/// figures.cpp turns into one gnuplot script. Reads summary.json and the CSV headers into runs,
/// the scenario's figure groups into groups of runs, and plans per figure its panels and lines
/// (axes fitted to the finite runs, reading the CSVs' numbers only then); also the gnuplot
/// quoting both halves use.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/report/figures.hpp"

namespace robosmc::app::figure_plan {

namespace fs = std::filesystem;

struct Run {
  std::string controller;
  fs::path csv;                       // its time series (.csv.zst or .csv)
  std::map<std::string, int> column;  // name -> 1-based column
  bool ok = true;        // status "ok": the run stayed finite and bounded
  nlohmann::json entry;  // its summary.json entry (metrics, over_seeds, paper), or null
};

// the controllers drawn together, from summary.json "figures" (default: all of them)
struct Group {
  std::string stem;   // "fig" or "fig_<name>"
  std::string title;  // "" for the default group
  std::vector<const Run*> runs;
  double zoom_begin = 0.0, zoom_end = 0.0;  // [s]; a magnified error view when end > begin
};

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  bool empty() const { return !(lo <= hi); }
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// the numbers of a run's time series, read once per file: columns 1-based, as Run::column
class Tables {
 public:
  const std::vector<std::vector<double>>& of(const Run& r);

 private:
  std::map<std::string, std::vector<std::vector<double>>> cache_;
};

// one line of a panel: a column, or the norm of columns
struct Series {
  const Run* run;
  std::vector<std::string> columns;  // one = that column, unless norm
  std::string title;
  std::size_t style;
  bool norm = false;  // sqrt of the columns' sum of squares (|x| of a single one)
};

/// The line's value at each row of its run's time series.
std::vector<double> series_values(const Series& s, Tables& tables);

// one panel of a multiplot
struct Panel {
  std::string ylabel;
  std::vector<Series> series;
  bool log_y = false;
  double x_begin = 0.0, x_end = 0.0;  // a fixed x range when x_end > x_begin
  Range y;                            // a fixed y range when not empty
  std::string bars;                   // instead of series: the plot command of a bar chart
  std::string xlabel = "t [s]";
  bool drop_if_zero = false;  // left out when every value is 0 (e_z of a planar arm)
};

struct Plan {
  Figure figure;      // its title is the caption: heading — subtitle
  std::string heading;   // first title line, after the scenario name
  std::string subtitle;  // second title line: the group's title
  std::string note;      // last title line
  std::vector<Panel> panels;
  std::vector<std::string> legend;  // titles of the lines, in order (for the key width)
  int panel_height = 230;           // [px]
  std::string datablocks;           // gnuplot data the bar charts read
};

/// `s` quoted for the shell.
std::string shell_quote(const std::string& s);
/// `s` as a gnuplot single-quoted string, and double-quoted (escapes interpreted).
std::string gp_quote(const std::string& s);
std::string gp_dquote(const std::string& s);
/// A number as gnuplot reads it back exactly.
std::string gp_number(double v);
/// The k-th line colour (eight, then again).
std::string colour(std::size_t k);

/// The folder's summary.json (throws FigureError when missing or unreadable).
nlohmann::json read_summary(const fs::path& dir);
/// Whether `file` is a time series by its name: <name>.csv or <name>.csv.zst.
bool is_timeseries_file(const fs::path& file);
/// Its runs: one per summary entry (or per time series file when there is no summary), with
/// their columns' numbers.
std::vector<Run> read_runs(const fs::path& dir, const nlohmann::json& summary);
/// The groups summary.json names (default: one group of every run).
std::vector<Group> read_groups(const nlohmann::json& summary, const std::vector<Run>& runs);
/// True when the run's CSV has `column`.
bool logs(const Run& r, const std::string& column);

/// Every figure of the folder: per group its figures and its metric bars, then one estimate
/// figure per controller that logs estimates beside their truth. `tables` reads the CSVs for the
/// fitted axes; null plans the figures' names only.
std::vector<Plan> plan(const std::vector<Run>& runs, const std::vector<Group>& groups,
                       Tables* tables);

}  // namespace robosmc::app::figure_plan
