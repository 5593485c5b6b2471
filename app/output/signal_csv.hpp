#pragma once
/// \file
/// The two-column `t,value` CSV that the signal commands (`fracdiff`, `differentiate`) read:
/// a header row, then one `t,value` row per sample, uniformly spaced; blank lines skipped.

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace robosmc::app {

/// One sample row: t as written (echoed in the output), t and the value.
struct CsvSample {
  std::string t_text;
  double t = 0.0;
  double value = 0.0;
};

/// Reads the samples. `step` > 0: every step between consecutive rows must agree with it
/// (`step_name` names it in the message, e.g. "--step"); `step` = 0: the step of the first two
/// rows is used (it must be > 0) and written back into `step`. On error returns false with one
/// message naming the line ("line 4: time step 0.2 (t = 0.1 to 0.3) disagrees with …").
bool read_samples(std::istream& in, double& step, std::string_view step_name,
                  std::vector<CsvSample>& rows, std::string& message);


}  // namespace robosmc::app
