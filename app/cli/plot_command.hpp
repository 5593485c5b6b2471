#pragma once
/// \file
/// `robosmc plot DIR`: draws the figures (app/figures.hpp) of every output folder at or under
/// DIR, next to its CSVs, and prints the files written. Exit 2 when DIR holds no output folder
/// or a summary.json that is not as robosmc writes it, 1 when gnuplot fails or is missing.

#include <iosfwd>
#include <string>

namespace robosmc::app {


/// Runs the command; returns the exit status.
int run_plot(const std::string& dir, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
