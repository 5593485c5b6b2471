#pragma once
/// \file
/// `robosmc report DIR`: figures and DIR/report.html (app/report/report.hpp). Exit 2 when DIR
/// holds no output folder or a file read back is not as robosmc writes it (read_summary_file), 1
/// when gnuplot fails or is missing.

#include <iosfwd>
#include <string>

namespace robosmc::app {

/// Runs the command; returns the exit status.
int run_report(const std::string& dir, std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
