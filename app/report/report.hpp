#pragma once
/// \file
/// The HTML report (`robosmc report DIR`): draws the figures of every output folder at or under DIR
/// (figures.hpp) and writes, per output folder, self-contained pages: `report.html` with the
/// summary table of summary.json, the ensemble's verdicts, the manifest (version, commit, scenario
/// sha256, seed, overrides, compiler, build type, MuJoCo), the scenario file and the figures of the
/// first figure group as SVG data: URIs, and `report_<group>.html` with the figures of each further
/// group. When DIR is not an output folder itself, `DIR/report.html` is the index: robosmc
/// compare's matrix, and per folder its tables and links to its pages (no figures). Every page is
/// written atomically and names the robosmc that wrote it.

#include <iosfwd>
#include <string>

namespace robosmc::app {

/// Draws the figures and writes the pages; returns the path of `dir`/report.html. Throws std::exception
/// (FigureError, std::runtime_error) on failure, std::invalid_argument when `dir` holds no
/// output folder.
std::string write_report(const std::string& dir);

}  // namespace robosmc::app
