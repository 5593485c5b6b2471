#include "app/output/timeseries.hpp"

#include <zstd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <streambuf>

#include "app/output/output_folder.hpp"  // write_file_atomic

namespace robosmc::app {

long log_stride(double sample_time, double rate) {
  if (!(rate > 0.0) || std::isinf(rate) || !(sample_time > 0.0)) return 1;
  // 1e-9: a rate that divides the sample rate (1000 Hz of 10 kHz) is not pushed to the next k
  const double k = std::ceil(1.0 / (sample_time * rate) - 1e-9);
  return k < 1.0 ? 1 : k > 1e15 ? 1'000'000'000'000'000L : static_cast<long>(k);
}

std::string timeseries_file_name(std::string_view controller, LogFormat format) {
  return std::string(controller) + (format == LogFormat::csv_zst ? ".csv.zst" : ".csv");
}

namespace {

// one row's text: the shortest spelling of each number that reads back as the same double
void append_row(std::string& text, const Matrix& data, Eigen::Index row) {
  char buffer[32];
  for (Eigen::Index j = 0; j < data.cols(); ++j) {
    if (j) text += ',';
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, data(row, j)).ptr;
    text.append(buffer, end);
  }
  text += '\n';
}

std::string header_of(const RunLog& log) {
  std::string text;
  for (std::size_t j = 0; j < log.columns.size(); ++j) text += (j ? "," : "") + log.columns[j];
  return text + '\n';
}

// calls `emit` with the CSV text in pieces of about 1 MB
template <typename Emit>
void csv_pieces(const RunLog& log, long stride, Emit&& emit) {
  constexpr std::size_t kPiece = std::size_t{1} << 20;
  std::string text = header_of(log);
  const Eigen::Index rows = log.data.rows();
  const Eigen::Index step = std::max<long>(1, stride);
  for (Eigen::Index k = 0; k < rows; k += step) {
    append_row(text, log.data, k);
    if (text.size() >= kPiece) emit(text), text.clear();
  }
  if (rows > 0 && (rows - 1) % step != 0) append_row(text, log.data, rows - 1);
  emit(text);
}

// compresses what it is given into `out` as one zstd frame
class ZstdWriter {
 public:
  explicit ZstdWriter(std::ostream& out) : out_(out), context_(ZSTD_createCCtx()) {
    if (!context_) throw std::runtime_error("zstd: cannot create a compression context");
    // level 3, zstd's default: the Panda runs' 17-digit CSVs shrink 2.1x, the bundled job's 3.3x
    // with the 2 kHz thinning (803 MB of CSV -> 245 MB); the format gives no more than that
    ZSTD_CCtx_setParameter(context_, ZSTD_c_compressionLevel, 3);
    ZSTD_CCtx_setParameter(context_, ZSTD_c_checksumFlag, 1);  // a corrupt file is detected
    buffer_.resize(ZSTD_CStreamOutSize());
  }
  ~ZstdWriter() { ZSTD_freeCCtx(context_); }
  ZstdWriter(const ZstdWriter&) = delete;
  ZstdWriter& operator=(const ZstdWriter&) = delete;

  void add(std::string_view text) { run(text, ZSTD_e_continue); }
  void finish() { run({}, ZSTD_e_end); }

 private:
  void run(std::string_view text, ZSTD_EndDirective mode) {
    ZSTD_inBuffer in{text.data(), text.size(), 0};
    for (;;) {
      ZSTD_outBuffer o{buffer_.data(), buffer_.size(), 0};
      const std::size_t left = ZSTD_compressStream2(context_, &o, &in, mode);
      if (ZSTD_isError(left)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(left));
      out_.write(buffer_.data(), static_cast<std::streamsize>(o.pos));
      if (mode == ZSTD_e_end ? left == 0 : in.pos == in.size) return;
    }
  }

  std::ostream& out_;
  ZSTD_CCtx* context_;
  std::string buffer_;
};

}  // namespace

void write_timeseries_csv(std::ostream& out, const RunLog& log, long stride) {
  csv_pieces(log, stride, [&out](const std::string& text) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

void write_timeseries_file(const std::string& path, const RunLog& log, long stride,
                           LogFormat format) {
  write_file_atomic(path, [&](std::ostream& out) {
    if (format == LogFormat::csv) return write_timeseries_csv(out, log, stride);
    ZstdWriter zstd(out);
    csv_pieces(log, stride, [&zstd](const std::string& text) { zstd.add(text); });
    zstd.finish();
  });
}

// ---- reading -----------------------------------------------------------------------------------

namespace {

// the file's bytes, decompressed when they begin with zstd's magic number; a corrupt or cut-short
// frame ends the stream early, and error() says why
class DecompressingBuffer : public std::streambuf {
 public:
  explicit DecompressingBuffer(const std::string& path) : file_(path, std::ios::binary) {
    if (!file_) throw std::runtime_error(path + ": cannot open the time series");
    char magic[4] = {};
    file_.read(magic, 4);
    const std::size_t got = static_cast<std::size_t>(file_.gcount());
    static constexpr unsigned char kMagic[4] = {0x28, 0xB5, 0x2F, 0xFD};
    zstd_ = got == 4 && std::memcmp(magic, kMagic, 4) == 0;
    input_.assign(magic, got);
    if (zstd_) {
      context_ = ZSTD_createDCtx();
      if (!context_) throw std::runtime_error(path + ": zstd: cannot create a context");
      output_.resize(ZSTD_DStreamOutSize());
    }
    input_.reserve(zstd_ ? ZSTD_DStreamInSize() : kPlainChunk);
  }
  ~DecompressingBuffer() override { ZSTD_freeDCtx(context_); }
  DecompressingBuffer(const DecompressingBuffer&) = delete;
  DecompressingBuffer& operator=(const DecompressingBuffer&) = delete;

  const std::string& error() const { return error_; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    return fill() ? traits_type::to_int_type(*gptr()) : traits_type::eof();
  }

 private:
  static constexpr std::size_t kPlainChunk = 1 << 16;

  // more raw bytes into input_ (after what is left of it); false at the end of the file
  bool read_more(std::size_t size) {
    input_.erase(0, consumed_);
    consumed_ = 0;
    const std::size_t old = input_.size();
    input_.resize(old + size);
    file_.read(input_.data() + old, static_cast<std::streamsize>(size));
    input_.resize(old + static_cast<std::size_t>(file_.gcount()));
    return input_.size() > old;
  }

  bool fill() {
    if (!error_.empty()) return false;
    if (!zstd_) {
      if (consumed_ >= input_.size() && !read_more(kPlainChunk)) return false;
      char* begin = input_.data() + consumed_;
      setg(begin, begin, input_.data() + input_.size());
      consumed_ = input_.size();
      return true;
    }
    for (;;) {
      if (consumed_ >= input_.size() && !read_more(ZSTD_DStreamInSize())) {
        if (frame_left_ != 0) error_ = "truncated zstd frame (the file was cut short)";
        return false;
      }
      ZSTD_inBuffer in{input_.data(), input_.size(), consumed_};
      ZSTD_outBuffer out{output_.data(), output_.size(), 0};
      frame_left_ = ZSTD_decompressStream(context_, &out, &in);
      consumed_ = in.pos;
      if (ZSTD_isError(frame_left_)) {
        error_ = std::string("not a valid zstd stream: ") + ZSTD_getErrorName(frame_left_);
        return false;
      }
      if (out.pos > 0) {
        setg(output_.data(), output_.data(), output_.data() + out.pos);
        return true;
      }
    }
  }

  std::ifstream file_;
  bool zstd_ = false;
  ZSTD_DCtx* context_ = nullptr;
  std::string input_, output_;
  std::size_t consumed_ = 0;
  std::size_t frame_left_ = 0;  // 0 between frames
  std::string error_;
};


// the longest line read: a row of 10^5 columns of 25 characters, far beyond any robosmc writes
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 24;

// the next line of `buf` into `line` (without '\n'); false at the end
bool next_line(std::streambuf& buf, std::string& line, const std::string& path, long line_no) {
  line.clear();
  for (;;) {
    const auto c = buf.sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty();
    if (c == '\n') return true;
    if (line.size() == kMaxLineBytes)
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + " is longer than " +
                               std::to_string(kMaxLineBytes) + " bytes");
    line += static_cast<char>(c);
  }
}

std::vector<std::string> split(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string> fields;
  for (;;) {
    const auto comma = line.find(',');
    fields.emplace_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

void check_stream(const DecompressingBuffer& reader, const std::string& path) {
  if (!reader.error().empty()) throw std::runtime_error(path + ": " + reader.error());
}

}  // namespace

std::vector<std::string> read_timeseries_columns(const std::string& path) {
  DecompressingBuffer reader(path);
  std::string line;
  const bool got = next_line(reader, line, path, 1);
  check_stream(reader, path);
  if (!got || line.empty()) throw std::runtime_error(path + ": no header row");
  return split(line);
}

Timeseries read_timeseries(const std::string& path, std::size_t max_values) {
  DecompressingBuffer reader(path);
  Timeseries ts;
  std::string line;
  long line_no = 1;
  if (!next_line(reader, line, path, line_no) || line.empty()) {
    check_stream(reader, path);
    throw std::runtime_error(path + ": no header row");
  }
  ts.columns = split(line);
  ts.values.resize(ts.columns.size());
  const std::size_t n = ts.columns.size();
  std::size_t values = 0;
  while (next_line(reader, line, path, ++line_no)) {
    std::string_view rest = line;
    if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
    if (rest.empty()) continue;
    if (values + n > max_values)
      throw std::runtime_error(path + ": more than " + std::to_string(max_values) +
                               " values (rows × columns), the most a time series may hold");
    for (std::size_t j = 0; j < n; ++j) {
      const auto comma = rest.find(',');
      const std::string_view field = rest.substr(0, comma);
      if ((comma == std::string_view::npos) != (j + 1 == n))
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": expected " +
                                 std::to_string(n) + " fields, as in the header");
      const char* end = field.data() + field.size();
      const char* first = field.data() + (field.size() > 1 && field[0] == '+');
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(first, end, v);
      if ((ec != std::errc() && ec != std::errc::result_out_of_range) || ptr != end ||
          field.empty())
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": '" +
                                 std::string(field.substr(0, 40)) + "' (column " +
                                 ts.columns[j] + ") is not a number");
      // beyond the double range (1e400, 1e-400): strtod's ±HUGE_VAL or 0, as a C reader gets
      if (ec == std::errc::result_out_of_range) v = std::strtod(std::string(field).c_str(), nullptr);
      ts.values[j].push_back(v);
      rest.remove_prefix(comma == std::string_view::npos ? rest.size() : comma + 1);
    }
    values += n;
  }
  check_stream(reader, path);
  return ts;
}

const std::vector<double>* Timeseries::column(std::string_view name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return &values[j];
  return nullptr;
}

}  // namespace robosmc::app
