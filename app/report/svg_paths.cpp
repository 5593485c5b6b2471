#include "app/report/svg_paths.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace robosmc::app {
namespace {

struct Step {
  char command;  // 'M' or 'L'
  long x, y;     // [0.1 px]
};

// the path's steps when it is only M and L with x,y pairs; empty otherwise
std::vector<Step> parse(std::string_view d) {
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto skip = [&] {
    while (i < d.size() && (d[i] == ' ' || d[i] == '\t' || d[i] == '\n' || d[i] == '\r')) ++i;
  };
  const auto number = [&](double& v) {
    const std::size_t start = i;
    while (i < d.size() && (std::isdigit(static_cast<unsigned char>(d[i])) || d[i] == '.' ||
                            d[i] == '-' || d[i] == '+' || d[i] == 'e' || d[i] == 'E'))
      ++i;
    if (i == start) return false;
    const std::string text(d.substr(start, i - start));
    char* end = nullptr;
    v = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(v) && std::abs(v) < 1e8;
  };
  for (skip(); i < d.size(); skip()) {
    const char c = d[i++];
    if (c != 'M' && c != 'L') return {};
    double x = 0.0, y = 0.0;
    skip();
    if (!number(x)) return {};
    skip();
    if (i >= d.size() || d[i] != ',') return {};
    ++i;
    skip();
    if (!number(y)) return {};
    steps.push_back({c, std::lround(x * 10.0), std::lround(y * 10.0)});
  }
  if (steps.empty() || steps.front().command != 'M') return {};
  return steps;
}

// n tenths as the shortest decimal: 9 -> ".9", -11 -> "-1.1", 20 -> "2", -5 -> "-.5"
void append_tenths(std::string& out, long n) {
  if (n < 0) out += '-', n = -n;
  if (n >= 10) out += std::to_string(n / 10);
  if (n % 10) out += '.', out += static_cast<char>('0' + n % 10);
  else if (n < 10) out += '0';
}

// a number after another: a space unless its minus sign separates it
void append_after(std::string& out, long n) {
  if (n >= 0) out += ' ';
  append_tenths(out, n);
}

std::string rewrite(const std::vector<Step>& steps) {
  std::string out = "M";
  append_tenths(out, steps[0].x);
  out += ',';
  append_tenths(out, steps[0].y);
  char last = 'M';  // the command in force: after it, pairs need no letter
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const long dx = steps[k].x - steps[k - 1].x, dy = steps[k].y - steps[k - 1].y;
    const char command = steps[k].command == 'M' ? 'm' : 'l';
    if (command != last) {
      out += command;
      append_tenths(out, dx);
      last = command;
    } else {
      append_after(out, dx);
    }
    append_after(out, dy);
  }
  return out;
}

}  // namespace

std::string compact_svg_paths(const std::string& svg) {
  std::string out;
  out.reserve(svg.size());
  std::size_t at = 0;
  for (;;) {
    // a d attribute: " d='" (gnuplot's quotes), not the end of "id='"
    const std::size_t found = svg.find(" d='", at);
    if (found == std::string::npos) break;
    const std::size_t begin = found + 4, end = svg.find('\'', begin);
    if (end == std::string::npos) break;
    out.append(svg, at, begin - at);
    const std::vector<Step> steps = parse(std::string_view(svg).substr(begin, end - begin));
    if (steps.empty()) out.append(svg, begin, end - begin);
    else out += rewrite(steps);
    at = end;
  }
  out.append(svg, at, std::string::npos);
  return out;
}

}  // namespace robosmc::app
