#include "app/campaign/progress.hpp"

#include <cstdio>
#include <ostream>
#include <string>

namespace robosmc::app {
namespace {

std::string duration_text(double seconds) {
  char buf[32];
  if (seconds < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200)
    std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  return buf;
}

}  // namespace

Progress::Progress(std::uint64_t total, Style style, std::ostream& out)
    : total_(total),
      style_(style),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_shown_(start_) {
  if (style_ == Style::lines && total_ > 0) out_ << "campaign: " << total_ << " runs to do\n";
}

void Progress::advance() {
  ++done_;
  show(false);
}

void Progress::finish() {
  show(true);
}

void Progress::show(bool final) {
  if (style_ == Style::none) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_shown_).count();
  const std::uint64_t decile = total_ ? 10 * done_ / total_ : 10;
  if (final && style_ == Style::lines && shown_done_ == done_) return;  // said already
  if (!final && style_ == Style::bar && since < 0.2 && done_ < total_) return;
  if (!final && style_ == Style::lines && decile == last_decile_ && since < 30.0) return;
  last_shown_ = now;
  last_decile_ = decile;
  shown_done_ = done_;
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  const std::string when =
      done_ < total_ ? duration_text(left) + " left" : duration_text(elapsed) + " in all";
  char stats[160];
  std::snprintf(stats, sizeof stats, "%llu/%llu runs, %.2f runs/s, %s",
                static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_),
                rate, when.c_str());
  if (style_ == Style::bar) {
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << stats << "   ";
    if (final) out_ << '\n';
    out_.flush();
  } else {
    out_ << "campaign: " << stats << '\n';
  }
}

}  // namespace robosmc::app
