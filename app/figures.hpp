#pragma once
/// \file
/// Figures of an output folder (summary.json + one CSV per controller), drawn by gnuplot.
///
/// One figure per quantity, one panel per joint stacked top to bottom, one line per controller
/// in each panel (so controllers are compared on the same axes):
///   - `fig_error.{png,svg}`:  e_i [rad] against t [s], every controller;
///   - `fig_torque.{png,svg}`: tau_i [N·m] against t [s], every controller;
///   - `fig_sliding.{png,svg}`: s_i against t [s], the controllers that log s_i;
///   - `fig_estimate_<controller>.{png,svg}`: psi_hat_i against the true psi_i [rad/s²], one per
///     controller that logs both (the truth differs from run to run, so no overlay).
/// Each line plots every k-th sample, k chosen so a line has at most `max_points` points.
/// gnuplot runs on a generated script file; no Python.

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
  long max_points = 5000;           ///< points per line at most [-], >= 2
};

/// One figure of a folder; file names are relative to that folder.
struct Figure {
  std::string title;  ///< e.g. "tracking error per joint"
  std::string png;    ///< e.g. "fig_error.png"
  std::string svg;    ///< e.g. "fig_error.svg"
};

/// The output folders at or under `root` (a folder with a summary.json), sorted by path;
/// `root` itself first when it is one.
std::vector<std::string> output_folders(const std::string& root);

/// The figures one output folder would get, without drawing them (reads only CSV headers).
std::vector<Figure> planned_figures(const std::string& dir);

/// Draws the figures of one output folder next to its CSVs and returns them. Throws FigureError.
std::vector<Figure> write_figures(const std::string& dir, const FigureOptions& options = {});

/// True when `program` runs (`program --version` exits 0).
bool gnuplot_available(const std::string& program = "gnuplot");

}  // namespace robosmc::app
