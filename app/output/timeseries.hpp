#pragma once
/// \file
/// A run's time series on disk (the command-line contract, docs/scenarios.md "Time series"): a CSV
/// with a header row (t, q_1, qd_1, e_1, tau_1, …, the controller's signals) and one row per
/// logged sample, each number in the shortest form that reads back as the same double. Written
/// zstd-compressed as `<controller>.csv.zst` (the default; `zstd -dc` gives the CSV) or plain as
/// `<controller>.csv`, one row every `stride` samples (the scenario's `log_rate`). The metrics
/// are computed at every sample whatever is logged.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario/scenario.hpp"  // LogFormat, LogSettings
#include "robosmc/sim/simulator.hpp"

namespace robosmc::app {

/// Samples between two logged rows: the smallest k >= 1 with 1 / (k h) <= rate.
long log_stride(double sample_time, double rate);

/// "<controller>.csv.zst" or "<controller>.csv".
std::string timeseries_file_name(std::string_view controller, LogFormat format);

/// The CSV text of rows 0, stride, 2·stride, … of `log` (the last row too when the run ended
/// between two of them, so a diverged run's end is logged).
void write_timeseries_csv(std::ostream& out, const RunLog& log, long stride = 1);

/// `log` written to `path` (through a temporary file and a rename), compressed when `format` is
/// csv_zst. Throws std::runtime_error when it cannot be written.
void write_timeseries_file(const std::string& path, const RunLog& log, long stride,
                           LogFormat format);

/// A time series read back: its column names and, per column, its values.
struct Timeseries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  ///< values[j][k]: column j, row k

  /// The values of the column named `name`, or null.
  const std::vector<double>* column(std::string_view name) const;
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

/// The most values read_timeseries accepts from one file (rows × columns; 8 bytes each in
/// memory): the default limits.max_log_values, the most a run may log.
inline constexpr std::size_t kMaxTimeseriesValues = 50'000'000;

/// Reads a time series written by write_timeseries_file: `.zst` files are decompressed as they
/// are read (a corrupt or cut-short frame is an error), others read as CSV (nan, inf and -inf
/// are numbers: a diverged run's). Throws std::runtime_error naming the file and, where it
/// applies, the line: it cannot be opened, it has no header, a row has the wrong number of
/// fields or a field that is not a number, or it holds more than `max_values` values.
Timeseries read_timeseries(const std::string& path,
                           std::size_t max_values = kMaxTimeseriesValues);

/// Only the header row's column names (decompresses only as far as the first line).
std::vector<std::string> read_timeseries_columns(const std::string& path);

}  // namespace robosmc::app
