#include "app/output/signal_csv.hpp"
#include "robosmc/core/error.hpp"  // format_number

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <optional>

namespace robosmc::app {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// splits "a,b" into exactly two fields
bool split2(std::string_view line, std::string_view& a, std::string_view& b) {
  const auto comma = line.find(',');
  if (comma == std::string_view::npos || line.find(',', comma + 1) != std::string_view::npos)
    return false;
  a = trim(line.substr(0, comma));
  b = trim(line.substr(comma + 1));
  return true;
}

}  // namespace

bool read_samples(std::istream& in, double& step, std::string_view step_name,
                  std::vector<CsvSample>& rows, std::string& message) {
  const bool given = step > 0.0;
  std::string line;
  long line_no = 0;
  bool header = false;
  auto fail = [&](const std::string& what) {
    message = "line " + std::to_string(line_no) + ": " + what;
    return false;
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    std::string_view a, b;
    if (!split2(text, a, b))
      return fail("expected two comma-separated columns 't,value', got '" + std::string(text) +
                  "'");
    if (!header) {
      if (parse_number(a)) return fail("expected a header row (e.g. 't,value') before the numbers");
      header = true;
      continue;
    }
    const auto t = parse_number(a);
    const auto v = parse_number(b);
    if (!t || !v)
      return fail("'" + std::string(!t ? a : b) + "' is not a number (expected 't,value')");
    if (!std::isfinite(*t) || !std::isfinite(*v))
      return fail(std::string(!std::isfinite(*t) ? "t" : "value") + " must be finite");
    if (!rows.empty()) {
      const double dt = *t - rows.back().t;
      if (!given && rows.size() == 1) {
        if (!(dt > 0.0))
          return fail("t = " + format_number(*t) +
                      " does not increase (previous t = " + format_number(rows.back().t) + ")");
        step = dt;
      }
      const double slack = 1e-6 * step + 8.0 * std::numeric_limits<double>::epsilon() *
                                             std::max(std::abs(*t), std::abs(rows.back().t));
      if (std::abs(dt - step) > slack)
        return fail("time step " + format_number(dt) + " (t = " + format_number(rows.back().t) +
                    " to " + format_number(*t) + ") disagrees with " +
                    (given ? std::string(step_name) + " " + format_number(step)
                           : "the step " + format_number(step) + " of the first two samples") +
                    "; the samples must be uniform");
    }
    rows.push_back({std::string(a), *t, *v});
  }
  if (!header) {
    message = "empty input: expected a header row 't,value' and samples";
    return false;
  }
  return true;
}

}  // namespace robosmc::app
