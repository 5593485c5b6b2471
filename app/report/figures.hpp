#pragma once
/// \file
/// Figures of an output folder (summary.json + one CSV per controller), drawn by gnuplot.
///
/// The controllers are drawn in groups: summary.json's "figures" (the scenario's `figures:` key:
/// name, title, controllers, zoom), or one group of every controller. Per group, with files
/// `fig_<group>_<what>` (`fig_<what>` for the default group):
///   - `error`: e_i [rad] against t [s], one panel per joint, one line per controller;
///   - `error_zoom`: the same and the end-effector error over the group's zoom window;
///   - `error_norm`: ‖e‖ [rad] on a log axis (controllers decades apart stay visible);
///   - `ee_error`: the end-effector position error [m] (a panel that is 0 throughout is left out);
///   - `torque`, `sliding`: tau_i [N·m], s_i (controllers that log them);
///   - `metrics`: bars of ‖e‖_RMS per controller (mean ± sd when the run entry has "over_seeds",
///     the paper's value beside it when it has "paper") and of the MAE of each joint.
/// When some runs of a group diverged, every y axis is fitted to the runs that stayed finite and
/// the figure says which are off scale. Once per controller that logs an estimate <x>_hat_i
/// beside its truth <x>_i (x = psi, qdot, qddot, sdot): `fig_estimate_<controller>`.
/// Each line is drawn from its smallest and largest value per pixel column (decimate.hpp), so a
/// chattering envelope and a single spike stay visible; the points are in the script (gnuplot
/// datablocks), read from the `.csv.zst` or `.csv` time series by robosmc. gnuplot runs on the
/// generated script file; no Python.

#include <stdexcept>
#include <string>
#include <vector>

namespace robosmc::app {

/// A figure could not be drawn (no gnuplot, unreadable CSV, gnuplot error).
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FigureOptions {
  std::string gnuplot = "gnuplot";  ///< the program (looked up on PATH)
  long max_points = 5000;           ///< points per line at most [-] (2 per column), >= 2
  bool keep_current = false;        ///< keep the figures when none is older than its data
};

/// One figure of a folder; file names are relative to that folder.
struct Figure {
  std::string title;  ///< e.g. "tracking error per joint"
  std::string png;    ///< e.g. "fig_error.png"
  std::string svg;    ///< e.g. "fig_error.svg"
  /// The figure group it belongs to (summary.json "figures" name; "" for the default group); a
  /// controller's estimate figure belongs to the first group that draws the controller.
  std::string group;
};

/// The output folders at or under `root` (a folder with a summary.json), sorted by path;
/// `root` itself first when it is one. A campaign's folder (its summary.json is the campaign's
/// statistics, beside campaign.sqlite) is one too; its figures are campaign_report.hpp's.
std::vector<std::string> output_folders(const std::string& root);

/// The figures one output folder would get, without drawing them (reads only CSV headers).
std::vector<Figure> planned_figures(const std::string& dir);

/// The gnuplot script write_figures runs for a folder (its outputs named "." + file + ".tmp"):
/// for tests and for a user who wants to restyle a figure.
std::string figure_script(const std::string& dir, const FigureOptions& options = {});

/// Draws the figures of one output folder next to its CSVs and returns them. Throws FigureError.
std::vector<Figure> write_figures(const std::string& dir, const FigureOptions& options = {});

/// True when `program` runs (`program --version` exits 0).
bool gnuplot_available(const std::string& program = "gnuplot");

}  // namespace robosmc::app
