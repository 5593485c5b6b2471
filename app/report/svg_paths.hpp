#pragma once
/// \file
/// gnuplot's SVG made smaller without a visible change: every path made only of absolute moves
/// and lines (`M x,y L x,y …`, gnuplot's lines and grid) is rewritten with relative coordinates
/// rounded to a tenth of a pixel ("M110.9,413.1l.9 1.1 .2-.3"), about half the bytes. The
/// rounding is of the absolute positions, and the steps are differences of rounded positions,
/// so no error accumulates along a line: every point stays within 0.05 px of gnuplot's. Any
/// other path (markers, curves) is left as it is.

#include <string>

namespace robosmc::app {

std::string compact_svg_paths(const std::string& svg);

}  // namespace robosmc::app
