// A run's time series on disk (app/output/timeseries.hpp): written as .csv.zst or .csv at a
// stride, read back bit for bit; a file that is cut short, corrupt or malformed is an error that
// names the file and the line, never a silently shorter series.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "app/output/timeseries.hpp"
#include "support/scratch_dir.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// rows with values that need all 17 digits, tiny and huge magnitudes, and the non-finite ones
RunLog sample_log(Eigen::Index rows) {
  RunLog log;
  log.columns = {"t", "q_1", "tau_1"};
  log.data.resize(rows, 3);
  for (Eigen::Index k = 0; k < rows; ++k) {
    log.data(k, 0) = 1e-3 * static_cast<double>(k);
    log.data(k, 1) = std::sin(0.1 * static_cast<double>(k)) / 3.0;
    log.data(k, 2) = k % 7 == 0 ? 5e-324 : std::pow(-1.0, k) * 1e300 / static_cast<double>(k + 1);
  }
  if (rows > 3) {
    log.data(1, 1) = std::numeric_limits<double>::quiet_NaN();
    log.data(2, 1) = std::numeric_limits<double>::infinity();
    log.data(3, 1) = -std::numeric_limits<double>::infinity();
  }
  return log;
}

// bit-equal, NaN equal to NaN
void expect_same_bits(double a, double b, const std::string& where) {
  if (std::isnan(a)) EXPECT_TRUE(std::isnan(b)) << where;
  else EXPECT_EQ(a, b) << where;
}

class TimeseriesFile : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string message_of(const std::string& file) {
    try {
      (void)read_timeseries(file);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  test::ScratchDir scratch_{"timeseries"};
  const fs::path& dir_ = scratch_.path();
};

TEST(LogStride, TheSmallestStrideAtOrBelowTheRate) {
  EXPECT_EQ(log_stride(1e-4, 2000.0), 5);   // 10 kHz logged at 2 kHz
  EXPECT_EQ(log_stride(1e-3, 2000.0), 1);   // 1 kHz: every sample
  EXPECT_EQ(log_stride(1e-4, 3000.0), 4);   // 2.5 kHz <= 3 kHz; 3 would be 3.3 kHz
  EXPECT_EQ(log_stride(2e-3, 500.0), 1);    // exactly the sample rate
  EXPECT_EQ(log_stride(1e-4, 1000.0), 10);  // 1e-4 is not exact in binary: still 10, not 11
  EXPECT_EQ(log_stride(1e-4, INFINITY), 1);  // log_rate: full
  EXPECT_EQ(log_stride(1e-4, 1e-12), 1'000'000'000'000'000L);  // capped, not overflowed
  EXPECT_EQ(log_stride(1e-4, 1e-9), 10'000'000'000'000L);
}

TEST_F(TimeseriesFile, BothFormatsReadBackBitForBit) {
  const RunLog log = sample_log(5000);
  for (const LogFormat format : {LogFormat::csv_zst, LogFormat::csv}) {
    const std::string file = path(timeseries_file_name("pd", format));
    write_timeseries_file(file, log, 1, format);
    const Timeseries ts = read_timeseries(file);
    ASSERT_EQ(ts.columns, log.columns);
    ASSERT_EQ(ts.rows(), 5000u);
    for (Eigen::Index k = 0; k < log.data.rows(); ++k)
      for (Eigen::Index j = 0; j < 3; ++j)
        expect_same_bits(ts.values[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)],
                         log.data(k, j), file + " row " + std::to_string(k));
    EXPECT_EQ(read_timeseries_columns(file), log.columns);
  }
  EXPECT_EQ(timeseries_file_name("pd", LogFormat::csv_zst), "pd.csv.zst");
  // the compressed file is a fraction of the text
  EXPECT_LT(fs::file_size(path("pd.csv.zst")), fs::file_size(path("pd.csv")) / 2);
}

TEST_F(TimeseriesFile, AStrideKeepsEveryKthRowAndTheLast) {
  const RunLog log = sample_log(23);
  write_timeseries_file(path("s.csv"), log, 5, LogFormat::csv);
  const Timeseries ts = read_timeseries(path("s.csv"));
  const std::vector<double>& t = *ts.column("t");
  ASSERT_EQ(t.size(), 6u);  // rows 0, 5, 10, 15, 20 and the last, 22
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(t[i], log.data(static_cast<Eigen::Index>(5 * i), 0));
  EXPECT_EQ(t.back(), log.data(22, 0));
  // a run whose last row falls on the stride is not logged twice
  write_timeseries_file(path("s.csv"), sample_log(21), 5, LogFormat::csv);
  EXPECT_EQ(read_timeseries(path("s.csv")).rows(), 5u);
  EXPECT_EQ(ts.column("nope"), nullptr);
}

TEST_F(TimeseriesFile, ACutShortOrCorruptFileIsAnError) {
  write_timeseries_file(path("pd.csv.zst"), sample_log(20000), 1, LogFormat::csv_zst);
  std::ifstream in(path("pd.csv.zst"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(path("cut.csv.zst"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string cut = message_of(path("cut.csv.zst"));
  EXPECT_NE(cut.find("cut.csv.zst: truncated zstd frame"), std::string::npos) << cut;
  std::string flipped = bytes;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x5A);
  std::ofstream(path("flip.csv.zst"), std::ios::binary) << flipped;
  const std::string corrupt = message_of(path("flip.csv.zst"));
  // a flipped byte is caught by the block's own checks or the frame's checksum
  EXPECT_NE(corrupt.find("flip.csv.zst: "), std::string::npos) << corrupt;
  EXPECT_FALSE(corrupt.empty());
  EXPECT_NE(message_of(path("missing.csv.zst")).find("missing.csv.zst: cannot open"),
            std::string::npos);
}

TEST_F(TimeseriesFile, MalformedTextNamesTheLineAndTheColumn) {
  const auto with = [&](const std::string& text) {
    std::ofstream(path("bad.csv"), std::ios::trunc) << text;
    return message_of(path("bad.csv"));
  };
  EXPECT_NE(with("").find("bad.csv: no header row"), std::string::npos);
  EXPECT_NE(with("t,q_1\n0,1\n0.1\n").find("bad.csv: line 3: expected 2 fields"),
            std::string::npos);
  EXPECT_NE(with("t,q_1\n0,1,2\n").find("line 2: expected 2 fields"), std::string::npos);
  EXPECT_NE(with("t,q_1\n0,abc\n").find("line 2: 'abc' (column q_1) is not a number"),
            std::string::npos);
  EXPECT_NE(with("t,q_1\n0,\n").find("line 2: '' (column q_1) is not a number"),
            std::string::npos);
  // CRLF line ends, blank lines, nan/inf spellings and out-of-range numbers read as C would
  EXPECT_EQ(with("t,q_1\r\n0,nan\r\n\r\n1,-inf\n2,1e400\n3,1e-400\n"), "");
  const Timeseries ts = read_timeseries(path("bad.csv"));
  EXPECT_TRUE(std::isnan(ts.values[1][0]));
  EXPECT_EQ(ts.values[1][1], -INFINITY);
  EXPECT_EQ(ts.values[1][2], INFINITY);
  EXPECT_EQ(ts.values[1][3], 0.0);
}

TEST_F(TimeseriesFile, MoreValuesThanTheLimitAreRefusedAsTheyAreRead) {
  write_timeseries_file(path("big.csv.zst"), sample_log(1000), 1, LogFormat::csv_zst);
  EXPECT_EQ(read_timeseries(path("big.csv.zst"), 3000).rows(), 1000u);  // exactly the limit
  try {
    (void)read_timeseries(path("big.csv.zst"), 2999);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("big.csv.zst: more than 2999 values"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace robosmc::app
