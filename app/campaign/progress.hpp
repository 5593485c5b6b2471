#pragma once
/// \file
/// A campaign's progress on stderr: a bar redrawn in place on a terminal (runs done, runs/s,
/// time left), a plain line every 10 % (and at most every 30 s) otherwise, nothing when quiet.

#include <chrono>
#include <cstdint>
#include <iosfwd>

namespace robosmc::app {

class Progress {
 public:
  enum class Style { none, bar, lines };
  Progress(std::uint64_t total, Style style, std::ostream& out);
  /// One more run done.
  void advance();
  /// The last line (ends the bar's line).
  void finish();

 private:
  void show(bool final);
  std::uint64_t total_, done_ = 0;
  Style style_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_, last_shown_;
  std::uint64_t last_decile_ = 0;
  std::uint64_t shown_done_ = ~std::uint64_t{0};
};

}  // namespace robosmc::app
