#pragma once
/// \file
/// The HTML report (`robosmc report DIR`): draws the figures of every output folder at or under DIR
/// (figures.hpp) and writes DIR/report.html, one self-contained page: per output folder the
/// summary table of summary.json, the figures as PNG data: URIs, and the manifest (version,
/// commit, scenario sha256, seed, overrides, compiler, build type, MuJoCo), plus the version of
/// the robosmc that wrote the page. Written atomically.

#include <iosfwd>
#include <string>

namespace robosmc::app {

/// Draws the figures and writes `dir`/report.html; returns its path. Throws std::exception
/// (FigureError, std::runtime_error) on failure, std::invalid_argument when `dir` holds no
/// output folder.
std::string write_report(const std::string& dir);

}  // namespace robosmc::app
